#include "csv_output.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <ostream>
#include <string>
#include <string_view>
#include <initializer_list>

namespace element_test {
namespace {

struct Invariants {
  double p, q;
};

Invariants invariants(const double* s) {
  const double p = -(s[0] + s[1] + s[2]) / 3.0;
  const double a = s[0] + p, b = s[1] + p, c = s[2] + p;  // deviator
  return {p, std::sqrt(1.5 * (a * a + b * b + c * c + 2.0 * s[3] * s[3]))};
}

const StateVariable* effective_stress(const Result& result) {
  for (const StateVariable& v : result.state_variables) {
    if (v.name == "effective_stress" && v.components == 4) return &v;
  }
  return nullptr;
}

double ratio(double q, double p) { return p != 0.0 ? q / p : std::nan(""); }

}  // namespace

std::vector<std::string> column_names(const Result& result) {
  std::vector<std::string> names{"stage",    "increment", "time",     "eps_xx",   "eps_yy", "eps_zz",
                                 "gamma_xy", "eps_v",     "sigma_xx", "sigma_yy", "sigma_zz", "sigma_xy",
                                 "p",        "q",         "q_over_p"};
  if (effective_stress(result) != nullptr) {
    for (const char* n : {"p_effective", "q_effective", "q_over_p_effective"}) names.emplace_back(n);
  }
  for (const StateVariable& v : result.state_variables) {
    if (v.components == 1) {
      names.push_back(v.name);
    } else {
      for (const char* c : {"_xx", "_yy", "_zz", "_xy"}) names.push_back(v.name + c);
    }
  }
  return names;
}

void write_csv(const Result& result, std::ostream& out) {
  const std::vector<std::string> names = column_names(result);
  for (std::size_t i = 0; i < names.size(); ++i) out << (i ? "," : "") << names[i];
  out << '\n';
  out.precision(12);
  const StateVariable* effective = effective_stress(result);
  for (const Record& r : result.records) {
    const Invariants total = invariants(r.stress.data());
    out << r.stage << ',' << r.increment << ',' << r.time;
    for (double e : r.strain) out << ',' << e;
    out << ',' << r.strain[0] + r.strain[1] + r.strain[2];
    for (double s : r.stress) out << ',' << s;
    out << ',' << total.p << ',' << total.q << ',' << ratio(total.q, total.p);
    if (effective != nullptr) {
      const Invariants e = invariants(r.state.data() + effective->offset);
      out << ',' << e.p << ',' << e.q << ',' << ratio(e.q, e.p);
    }
    for (double x : r.state) out << ',' << x;
    out << '\n';
  }
}

namespace {

// One PNG: the curve `curve` (a gnuplot "using" specification over the CSV
// columns), labelled axes, and optionally a reference line y = f(x).
struct Panel {
  std::string file;  ///< <stem>_<file>.png
  std::string x_label, y_label;
  std::string curve;
  std::string reference, reference_title;  ///< gnuplot function of x, or ""
  bool log_x = false;
};

// Concatenation by appending (GCC 12 warns, -Wrestrict, on some chains of
// literal + std::string).
std::string cat(std::initializer_list<std::string_view> parts) {
  std::string out;
  for (const std::string_view part : parts) out.append(part);
  return out;
}

std::string column(const std::string& name) { return cat({"column('", name, "')"}); }

bool has_column(const Result& result, const std::string& name) {
  const std::vector<std::string> names = column_names(result);
  return std::find(names.begin(), names.end(), name) != names.end();
}

// The void ratio column of a hypoplastic skeleton, "" if none.
std::string void_ratio_column(const Result& result) {
  for (const char* name : {"void_ratio", "skeleton.void_ratio"}) {
    if (has_column(result, name)) return name;
  }
  return "";
}

// The critical state friction angle phi_c [deg] of the material, NaN if it
// has none.
double critical_state_angle(const Result& result) {
  for (const auto& [name, value] : result.parameters) {
    if (name == "phi_c" || name == "skeleton.phi_c") return value;
  }
  return std::nan("");
}

// The standard plots of soil mechanics: yy is the axial direction,
// compression positive, strains in %, stresses in kPa. Triaxial: q - eps_a,
// eps_v - eps_a (drained), excess pore pressure - eps_a (with an effective
// stress: undrained), and the stress path p' - q with the critical state
// line q = M p', M = 6 sin phi_c / (3 - sin phi_c) (triaxial compression).
// Compression: e - p' on a logarithmic p' axis.
std::vector<Panel> standard_panels(const TestDescription& test, const Result& result) {
  const std::string axial = cat({"(-100*", column("eps_yy"), ")"});
  const std::string axial_label = "axial strain eps_a [%] (compression +)";
  const StateVariable* effective = effective_stress(result);
  const std::string p = effective != nullptr ? "p_effective" : "p";
  const std::string p_label = "mean effective stress p' [kPa]";
  std::vector<Panel> panels;
  if (test.plot_set == PlotSet::triaxial) {
    panels.push_back({"q_vs_axial_strain", axial_label, "deviator stress q [kPa]",
                      cat({axial, ":(", column("q"), "/1000)"}), "", "", false});
    if (effective == nullptr) {
      panels.push_back({"volumetric_strain_vs_axial_strain", axial_label,
                        "volumetric strain eps_v [%] (contraction +)", cat({axial, ":(-100*", column("eps_v"), ")"}), "",
                        "", false});
    } else {
      double u0 = 0.0;
      for (const StateVariable& v : result.state_variables) {
        if (v.name == "pore_pressure") u0 = result.records.front().state[static_cast<std::size_t>(v.offset)];
      }
      panels.push_back({"excess_pore_pressure_vs_axial_strain", axial_label, "excess pore pressure du [kPa]",
                        cat({axial, ":((", column("pore_pressure"), " - ", std::to_string(u0), ")/1000)"}), "", "",
                        false});
    }
    Panel path{"stress_path", p_label, "deviator stress q [kPa]",
               cat({"(", column(p), "/1000):(", column("q"), "/1000)"}), "", "", false};
    const double phi_c = critical_state_angle(result);
    if (std::isfinite(phi_c)) {
      const double sin_phi = std::sin(phi_c * std::acos(-1.0) / 180.0);
      const double m = 6.0 * sin_phi / (3.0 - sin_phi);
      char title[96];
      std::snprintf(title, sizeof title, "critical state line q = M p', M = %.3f (phi_c = %.1f deg)", m, phi_c);
      path.reference = cat({std::to_string(m), "*x"});
      path.reference_title = title;
    }
    panels.push_back(path);
  } else if (test.plot_set == PlotSet::compression) {
    panels.push_back({"void_ratio_vs_mean_stress", cat({p_label, " (log scale)"}), "void ratio e",
                      cat({"(", column(p), "/1000):(", column(void_ratio_column(result)), ")"}), "", "", true});
  }
  return panels;
}

}  // namespace

void check_plot_columns(const TestDescription& test, const Result& result, const std::string& file) {
  const std::vector<std::string> names = column_names(result);
  for (const Plot& plot : test.plots) {
    for (const std::string& column : {plot.x, plot.y}) {
      if (std::find(names.begin(), names.end(), column) == names.end()) {
        throw FormatError(file + ":" + std::to_string(plot.line) + ": plot: no column '" + column + "'");
      }
    }
  }
  if (test.plot_set == PlotSet::compression && void_ratio_column(result).empty()) {
    throw FormatError(file + ": plots = compression needs a void ratio (a hypoplastic skeleton); model '" +
                      test.model + "' has none");
  }
}

bool gnuplot_available() { return std::system("gnuplot --version > /dev/null 2>&1") == 0; }

std::vector<std::string> draw_plots(const TestDescription& test, const Result& result, const std::string& csv_path,
                                    const std::string& stem) {
  std::vector<Panel> panels;
  for (const Plot& plot : test.plots) {
    panels.push_back({cat({plot.y, "_vs_", plot.x}), plot.x, plot.y, cat({"'", plot.x, "':'", plot.y, "'"}), "", "", false});
  }
  for (Panel& panel : standard_panels(test, result)) panels.push_back(std::move(panel));
  const std::string script_path = stem + ".gp";
  std::vector<std::string> pngs;
  {
    std::ofstream script(script_path);
    script << "set datafile separator ','\nset terminal pngcairo size 900,650\nset grid\n";
    for (const Panel& panel : panels) {
      const std::string png = stem + "_" + panel.file + ".png";
      pngs.push_back(png);
      script << "set output '" << png << "'\n"
             << "set title \"" << (test.title.empty() ? test.model : test.title) << "\" noenhanced\n"
             << "set xlabel \"" << panel.x_label << "\" noenhanced\nset ylabel \"" << panel.y_label
             << "\" noenhanced\n"
             << (panel.log_x ? "set logscale x\n" : "unset logscale x\n")
             << (panel.reference.empty() ? "set key off\n" : "set key top left noenhanced\n")
             << "plot '" << csv_path << "' using " << panel.curve << " with lines lw 2 title 'test'";
      if (!panel.reference.empty()) {
        script << ", " << panel.reference << " with lines dt 2 lw 1.5 title \"" << panel.reference_title << "\"";
      }
      script << "\n";
    }
    script << "unset output\n";
    if (!script) throw RunError("cannot write " + script_path);
  }
  if (std::system(("gnuplot '" + script_path + "'").c_str()) != 0) {
    throw RunError("gnuplot failed on " + script_path);
  }
  return pngs;
}

}  // namespace element_test
