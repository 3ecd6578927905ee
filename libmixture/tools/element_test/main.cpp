// mixture-element-test: runs a single-element (material point) test of a
// libmixture material through the public C API, from a test description
// (format: test_description.hpp; examples in data/element_tests/), writes
// the CSV (csv_output.hpp) and, if gnuplot is on PATH, the PNG curves.
//
// Usage: mixture-element-test [--output-dir DIR] [--no-plot] TEST_FILE
// Exit status: 0 success, 1 usage, 2 malformed test file, 3 material or
// integration failure, 4 output failure.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "csv_output.hpp"
#include "loading_programme.hpp"
#include "test_description.hpp"

namespace {

int usage() {
  std::cerr << "usage: mixture-element-test [--output-dir DIR] [--no-plot] TEST_FILE\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  std::string file, output_dir = ".";
  bool plot = true;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--output-dir" && i + 1 < argc) {
      output_dir = argv[++i];
    } else if (arg == "--no-plot") {
      plot = false;
    } else if (!arg.empty() && arg[0] != '-' && file.empty()) {
      file = arg;
    } else {
      return usage();
    }
  }
  if (file.empty()) return usage();

  std::ifstream in(file);
  if (!in) {
    std::cerr << "mixture-element-test: cannot open " << file << "\n";
    return 2;
  }
  try {
    const element_test::TestDescription test = element_test::parse_test_description(in, file);
    const element_test::Result result = element_test::run_loading_programme(test, file);
    element_test::check_plot_columns(test, result, file);

    fs::create_directories(output_dir);
    const std::string stem = (fs::path(output_dir) / fs::path(file).stem()).string();
    const std::string csv_path = stem + ".csv";
    std::ofstream csv(csv_path);
    element_test::write_csv(result, csv);
    csv.close();
    if (!csv) {
      std::cerr << "mixture-element-test: cannot write " << csv_path << "\n";
      return 4;
    }
    std::cout << file << ": " << result.records.size() - 1 << " increments, wrote " << csv_path << "\n";
    if (plot && (!test.plots.empty() || test.plot_set != element_test::PlotSet::none)) {
      if (element_test::gnuplot_available()) {
        for (const std::string& png : element_test::draw_plots(test, result, csv_path, stem))
          std::cout << "wrote " << png << "\n";
      } else {
        std::cout << "gnuplot not found on PATH: PNG plots skipped\n";
      }
    }
  } catch (const element_test::FormatError& e) {
    std::cerr << "mixture-element-test: " << e.what() << "\n";
    return 2;
  } catch (const element_test::RunError& e) {
    std::cerr << "mixture-element-test: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "mixture-element-test: " << e.what() << "\n";
    return 4;
  }
  return 0;
}
