// history.png ([output] plot = true): every history column against time,
// one panel each, drawn by gnuplot from history.csv.
#pragma once

#include <string>
#include <vector>

namespace mmale {

/// A column to draw: its CSV name and the axis label (name and unit).
struct PlotColumn {
  std::string name;
  std::string label;
};

/// Whether `gnuplot` runs (on PATH).
bool gnuplot_available();

/// Writes DIRECTORY/history.gp and draws DIRECTORY/history.png from
/// DIRECTORY/history.csv (columns "time" and `columns`); throws
/// std::runtime_error naming the script if gnuplot fails.
void plot_history(const std::string& directory, const std::string& title, const std::vector<PlotColumn>& columns);

}  // namespace mmale
