// Output of an element test: one CSV row per record with the columns
//   stage, increment, time, eps_xx, eps_yy, eps_zz, gamma_xy, eps_v,
//   sigma_xx, sigma_yy, sigma_zz, sigma_xy, p, q, q_over_p,
//   [p_effective, q_effective, q_over_p_effective]   (if the model has the
//                                                      state "effective_stress")
//   then every state variable (a tensor as <name>_xx, _yy, _zz, _xy),
// with p = -tr(sigma)/3 (compression positive), q = sqrt(3/2 s:s) the von
// Mises equivalent of the deviator s, eps_v = eps_xx + eps_yy + eps_zz;
// and the curves of the "plot" lines drawn to PNG by gnuplot.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "loading_programme.hpp"
#include "test_description.hpp"

namespace element_test {

std::vector<std::string> column_names(const Result& result);

void write_csv(const Result& result, std::ostream& out);

/// Throws FormatError naming the plot line if a column does not exist, or
/// the file if the standard plot set needs a column the model lacks.
void check_plot_columns(const TestDescription& test, const Result& result, const std::string& file);

/// True if `gnuplot` runs (found on PATH).
bool gnuplot_available();

/// Writes <stem>.gp and runs gnuplot on it: one PNG <stem>_<y>_vs_<x>.png
/// per plot line, and those of the standard set (`plots = triaxial`:
/// <stem>_q_vs_axial_strain, _volumetric_strain_vs_axial_strain (drained) or
/// _excess_pore_pressure_vs_axial_strain (undrained), _stress_path with the
/// critical state line; `plots = compression`: _void_ratio_vs_mean_stress),
/// from the CSV at csv_path. Returns the PNG paths; throws RunError if
/// gnuplot fails.
std::vector<std::string> draw_plots(const TestDescription& test, const Result& result, const std::string& csv_path,
                                    const std::string& stem);

}  // namespace element_test
