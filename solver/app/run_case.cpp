#include "app/run_case.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "app/headline.hpp"
#include "app/interruption.hpp"
#include "app/result_files.hpp"
#include "app/time_loop.hpp"
#include "output/history_plot.hpp"
#include "fem/simulation.hpp"

namespace mmale {
namespace {

std::vector<DataField> to_data_fields(const std::vector<Field>& fields) {
  std::vector<DataField> result;
  for (const Field& f : fields) result.push_back({f.name, f.n_components, f.values});
  return result;
}

std::vector<double> history_row(const Simulation& simulation, const std::vector<HistorySpec>& columns) {
  std::vector<double> row;
  for (const HistorySpec& spec : columns) row.push_back(simulation.history_value(spec));
  return row;
}

// One log line per Newton iteration ([newton] log_iterations).
void log_iterations(RunLog& log, const StepReport& report) {
  for (std::size_t i = 0; i < report.iterations.size(); ++i) {
    const NewtonIteration& it = report.iterations[i];
    char text[160];
    std::snprintf(text, sizeof text, "  Newton %zu: |R_v| %.3e  |R_p| %.3e  |dv| %.3e  |dp| %.3e  alpha %g", i + 1,
                  it.momentum, it.pressure, it.velocity_increment, it.pressure_increment, it.step_length);
    log.info(text);
  }
}

// Numbers in log lines: 6 significant digits.
std::string number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// The unit of a history column (per metre of depth in plane strain, of the
// full ring in axisymmetry); "" where the field's unit is not known here.
std::string unit_of(const HistorySpec& spec, bool axisymmetric) {
  const std::string& q = spec.quantity;
  const std::string per = axisymmetric ? "" : "/m";
  if (q.starts_with("reaction_")) return "N" + per;
  if (q.starts_with("displacement_")) return "m";
  if (q.starts_with("velocity_")) return "m/s";
  if (q.starts_with("acceleration_")) return "m/s^2";
  if (q == "mass") return "kg" + per;
  if (q == "volume") return "m^3" + per;
  if (q.starts_with("momentum_")) return "kg m/s" + per;
  if (q != "element_field") return "-";  // quality_min
  const std::string& f = spec.field;
  if (f == "pressure" || f == "stress" || f.ends_with(".stress") || f.ends_with("pressure") ||
      f.find("stress_") != std::string::npos)
    return "Pa";
  if (f == "density" || f.ends_with(".density")) return "kg/m^3";
  if (f.starts_with("volume_fraction_") || f == "quality" || f.ends_with("void_ratio") || f.ends_with("porosity"))
    return "-";
  return "";
}

// [output] plot = true: history.png of every column.
void plot_columns(const Problem& problem, const std::vector<HistorySpec>& history, const std::string& output_dir,
                  RunLog& log) {
  if (!problem.output.plot) return;
  std::vector<PlotColumn> columns;
  for (const HistorySpec& spec : history) {
    const std::string unit = unit_of(spec, problem.geometry == Geometry::axisymmetric);
    columns.push_back({spec.name, unit.empty() ? spec.name : spec.name + " [" + unit + "]"});
  }
  plot_history(output_dir, problem.title, columns);
  log.info("history plot: " + output_dir + "/history.png");
}

}  // namespace

void run_case(const Problem& problem, Simulation& simulation, const std::string& output_dir, RunLog& log) {
  std::vector<HistorySpec> history = problem.output.history;
  for (HistorySpec& spec : standard_history(problem)) history.push_back(std::move(spec));
  std::vector<std::string> columns;
  for (const HistorySpec& spec : history) columns.push_back(spec.name);
  const std::string stem = std::filesystem::path(problem.case_file).stem().string();
  ResultFiles files(output_dir, stem, columns);
  double last_output_time = -1.0;
  auto write_output = [&](double time) {
    last_output_time = time;
    const PolygonMeshView mesh{simulation.node_xy(), problem.mesh.element_offsets, problem.mesh.element_nodes};
    const std::string path = files.write_output(time, mesh, to_data_fields(simulation.node_fields()),
                                                to_data_fields(simulation.element_fields()));
    if (problem.materials.size() > 1) {
      std::vector<double> segments;
      std::vector<int> materials;
      simulation.interfaces(segments, materials);
      files.write_interfaces(segments, materials);
    }
    files.flush_history();
    log.info("output at t = " + number(time) + " s: " + path);
  };
  const double start_time = simulation.time();
  const std::vector<double> initial_row = history_row(simulation, history);
  files.add_history(start_time, initial_row);
  // Conservation and mesh quality in the progress lines of a remapping run:
  // Q_min and the largest relative change of a material's mass since t = 0.
  const auto conservation = [&](const std::vector<double>& row) {
    if (problem.ale.mesh_motion == MeshMotion::lagrangian) return std::string();
    double drift = 0.0, quality = 1.0;
    for (std::size_t i = 0; i < history.size(); ++i) {
      if (history[i].quantity == "mass" && initial_row[i] > 0.0)
        drift = std::max(drift, std::abs(row[i] / initial_row[i] - 1.0));
      if (history[i].quantity == "quality_min") quality = row[i];
    }
    char text[64];
    std::snprintf(text, sizeof text, "  Q_min %.3f  mass drift %.1e", quality, drift);
    return std::string(text);
  };
  write_output(start_time);

  const double total = problem.time.end_time - start_time;
  TimeLoopCallbacks callbacks;
  callbacks.step = [&](double dt) { return simulation.step(dt); };
  callbacks.accepted = [&](const AcceptedStep& s) {
    const std::vector<double> row = history_row(simulation, history);
    files.add_history(s.time, row);
    if (problem.time.log_iterations) log_iterations(log, s.report);
    const double left = estimated_seconds_left(log.elapsed_seconds(), s.time - start_time, total);
    const double percent = std::round(1000.0 * (s.time - start_time) / total) / 10.0;
    log.progress("step " + std::to_string(s.step) + "  t = " + number(s.time) + " s (" + number(percent) + "%)  dt = " +
                 number(s.dt) + " s  Newton " + std::to_string(s.report.newton_iterations) + conservation(row) +
                 "  ETA " + format_duration(left));
    if (!s.report.remap_summary.empty()) log.info("  " + s.report.remap_summary);
    if (s.output_time) write_output(s.time);
  };
  callbacks.rejected = [&](double time, double dt, const StepReport& r) {
    if (problem.time.log_iterations) log_iterations(log, r);
    log.info("step at t = " + number(time) + " s with dt = " + number(dt) + " s failed after " +
             std::to_string(r.newton_iterations) + " Newton iterations: " + r.message + "; retrying with dt / 2");
  };
  callbacks.stop_requested = [] { return interruption_signal() != 0; };
  TimeLoopSummary summary;
  try {
    summary = run_time_loop(problem.time, start_time, problem.output.interval, callbacks);
  } catch (...) {
    // Keep the history up to the failure; the failure reported is the
    // original one, also when the history cannot be written (a full disk).
    try {
      files.flush_history();
    } catch (const std::exception& e) {
      log.error("the history up to the failure could not be written: " + std::string(e.what()));
    }
    throw;
  }
  files.flush_history();
  if (summary.interrupted) {
    if (last_output_time != summary.end_time) write_output(summary.end_time);
    plot_columns(problem, history, output_dir, log);
    const int signal = interruption_signal();
    throw Interrupted(std::string("interrupted by ") + signal_name(signal) + " at t = " + number(summary.end_time) +
                          " s after " + std::to_string(summary.accepted_steps) +
                          " steps; the output files hold the state of that time",
                      signal);
  }
  log.info("finished: t = " + number(summary.end_time) + " s, " + std::to_string(summary.accepted_steps) + " steps (" +
           std::to_string(summary.rejected_steps) + " cut back), " + std::to_string(summary.newton_iterations) +
           " Newton iterations, dt in [" + number(summary.smallest_dt) + ", " + number(summary.largest_dt) + "] s");
  log.info("time: " + format_duration(log.elapsed_seconds()) + " wall, " + format_duration(summary.assembly_seconds) +
           " assembly, " + format_duration(summary.solve_seconds) + " linear solves; " + std::to_string(files.n_outputs()) +
           " VTU files, collection " + files.pvd_path());
  plot_columns(problem, history, output_dir, log);
  if (const auto& headline = problem.output.summary)
    log.info(headline_line(*headline, simulation.history_value({headline->label, headline->quantity, headline->set})));
}

}  // namespace mmale
