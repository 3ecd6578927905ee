#include "output/history_plot.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace mmale {
namespace {

// Text inside a gnuplot string in double quotes (names are plain: no
// quotes or control characters; backslashes escaped).
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '\\' || c == '"') out += '\\';
    out += c;
  }
  return out + "\"";
}

// A path for the shell, in single quotes.
std::string shell_quoted(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

bool gnuplot_available() { return std::system("gnuplot --version > /dev/null 2>&1") == 0; }

void plot_history(const std::string& directory, const std::string& title, const std::vector<PlotColumn>& columns) {
  const std::string script_path = directory + "/history.gp";
  const auto n = static_cast<int>(columns.size());
  const int n_columns = n <= 1 ? 1 : (n <= 4 ? 2 : 3);
  const int n_rows = (n + n_columns - 1) / n_columns;
  {
    std::ofstream script(script_path);
    script << "set datafile separator ','\n"
           << "set terminal pngcairo size " << 420 * n_columns << "," << 300 * n_rows + 40 << " font ',9'\n"
           << "set output " << quoted(directory + "/history.png") << "\n"
           << "set grid\nset key off\nset xlabel 'time [s]'\n"
           << "set multiplot layout " << n_rows << "," << n_columns << " title " << quoted(title) << " noenhanced\n";
    for (const PlotColumn& c : columns) {
      script << "set title " << quoted(c.name) << " noenhanced\nset ylabel " << quoted(c.label) << " noenhanced\n"
             << "plot " << quoted(directory + "/history.csv") << " using 'time':" << quoted(c.name)
             << " with linespoints lw 2 pt 7 ps 0.4\n";
    }
    script << "unset multiplot\nunset output\n";
    if (!script) throw std::runtime_error("cannot write " + script_path);
  }
  if (std::system(("gnuplot " + shell_quoted(script_path) + " 2> " + shell_quoted(script_path + ".log")).c_str()) != 0) {
    throw std::runtime_error("gnuplot failed on " + script_path + " (its messages: " + script_path + ".log)");
  }
  std::remove((script_path + ".log").c_str());
}

}  // namespace mmale
