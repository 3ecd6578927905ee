#include "demo/region_file.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace mmale::demo {

std::vector<double> read_region_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open region file");
  std::vector<double> xy;
  std::string line;
  for (int line_number = 1; std::getline(in, line); ++line_number) {
    const std::string content = line.substr(0, line.find('#'));
    std::istringstream fields(content);
    double x = 0.0, y = 0.0;
    std::string rest;
    if (!(fields >> x)) {
      if (content.find_first_not_of(" \t\r") == std::string::npos) continue;  // blank
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": expected 'x y', got '" + line + "'");
    }
    if (!(fields >> y) || (fields >> rest)) {
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": expected exactly two numbers 'x y', got '" +
                               line + "'");
    }
    if (!std::isfinite(x) || !std::isfinite(y)) {
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": coordinates must be finite");
    }
    xy.push_back(x);
    xy.push_back(y);
  }
  if (xy.size() < 6) throw std::runtime_error(path + ": a region needs at least three vertices");
  return xy;
}

}  // namespace mmale::demo
