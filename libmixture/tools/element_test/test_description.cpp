#include "test_description.hpp"

#include <cmath>
#include <istream>
#include <sstream>

namespace element_test {
namespace {

struct LineContext {
  const std::string& file;
  int line;
  [[noreturn]] void fail(const std::string& reason) const {
    throw FormatError(file + ":" + std::to_string(line) + ": " + reason);
  }
};

std::string trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return {};
  const auto end = s.find_last_not_of(" \t\r");
  return s.substr(begin, end - begin + 1);
}

double parse_number(const std::string& text, const LineContext& where, const std::string& what) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    where.fail(what + ": '" + text + "' is not a number");
  }
  if (used != text.size()) where.fail(what + ": '" + text + "' is not a number");
  if (!std::isfinite(value)) where.fail(what + ": '" + text + "' is not finite");
  return value;
}

std::vector<double> parse_numbers(const std::string& text, const LineContext& where, const std::string& what) {
  std::istringstream words(text);
  std::vector<double> values;
  for (std::string word; words >> word;) values.push_back(parse_number(word, where, what));
  return values;
}

Stage parse_stage(const std::string& text, const LineContext& where) {
  Stage stage;
  stage.line = where.line;
  static constexpr const char* components[4] = {"xx", "yy", "zz", "xy"};
  std::array<bool, 4> given{};
  bool duration_given = false;
  std::istringstream words(text);
  for (std::string word; words >> word;) {
    const auto eq = word.find('=');
    if (eq == std::string::npos) where.fail("stage: expected key=value, got '" + word + "'");
    const std::string key = word.substr(0, eq), value = word.substr(eq + 1);
    if (key == "increments") {
      const double n = parse_number(value, where, "stage increments");
      if (n < 1.0 || n != std::floor(n) || n > 1e7) where.fail("stage: increments must be an integer >= 1");
      stage.increments = static_cast<int>(n);
      continue;
    }
    if (key == "duration") {
      stage.duration = parse_number(value, where, "stage duration");
      if (!(stage.duration > 0.0)) where.fail("stage: duration must be > 0");
      duration_given = true;
      continue;
    }
    int component = -1;
    for (int i = 0; i < 4; ++i) {
      if (key == components[i]) component = i;
    }
    if (component < 0) where.fail("stage: unknown key '" + key + "' (increments, duration, xx, yy, zz, xy)");
    if (given[component]) where.fail("stage: component '" + key + "' given twice");
    const auto colon = value.find(':');
    const std::string kind = value.substr(0, colon);
    if (colon == std::string::npos || (kind != "strain" && kind != "stress")) {
      where.fail("stage: component '" + key + "' must be strain:<value> or stress:<value>");
    }
    stage.control[component] = {kind == "stress", parse_number(value.substr(colon + 1), where, "stage " + key)};
    given[component] = true;
  }
  if (stage.increments == 0) where.fail("stage: increments=<n> is missing");
  for (int i = 0; i < 4; ++i) {
    if (!given[i]) where.fail(std::string("stage: component '") + components[i] + "' is missing");
  }
  if (!duration_given) stage.duration = stage.increments;
  return stage;
}

}  // namespace

TestDescription parse_test_description(std::istream& in, const std::string& file) {
  TestDescription test;
  bool stress_given = false;
  int number = 0;
  for (std::string raw; std::getline(in, raw);) {
    const LineContext where{file, ++number};
    const std::string line = trim(raw.substr(0, raw.find('#')));
    if (line.empty()) continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos) where.fail("expected 'key = value', got '" + line + "'");
    const std::string key = trim(line.substr(0, eq)), value = trim(line.substr(eq + 1));
    if (value.empty()) where.fail("key '" + key + "' has no value");
    if (key == "title") {
      test.title = value;
    } else if (key == "model") {
      if (!test.model.empty()) where.fail("model given twice");
      test.model = value;
    } else if (key.rfind("parameter.", 0) == 0 && key.size() > 10) {
      test.parameters.emplace_back(key.substr(10), parse_number(value, where, key));
    } else if (key == "stress") {
      if (stress_given) where.fail("stress given twice");
      const std::vector<double> s = parse_numbers(value, where, "stress");
      if (s.size() != 4) where.fail("stress needs 4 values {xx yy zz xy}, got " + std::to_string(s.size()));
      for (int i = 0; i < 4; ++i) test.stress[i] = s[i];
      stress_given = true;
    } else if (key.rfind("state.", 0) == 0 && key.size() > 6) {
      StateValue v{key.substr(6), parse_numbers(value, where, key), number};
      if (v.values.size() != 1 && v.values.size() != 4) where.fail(key + " needs 1 or 4 values");
      test.state.push_back(std::move(v));
    } else if (key == "stage") {
      test.stages.push_back(parse_stage(value, where));
    } else if (key == "plot") {
      std::istringstream words(value);
      Plot plot{{}, {}, number};
      std::string extra;
      if (!(words >> plot.x >> plot.y) || (words >> extra)) where.fail("plot needs two column names: <x> <y>");
      test.plots.push_back(plot);
    } else if (key == "plots") {
      if (value == "triaxial") test.plot_set = PlotSet::triaxial;
      else if (value == "compression") test.plot_set = PlotSet::compression;
      else where.fail("plots: unknown set '" + value + "' (triaxial, compression)");
    } else {
      where.fail("unknown key '" + key +
                 "' (title, model, parameter.<name>, stress, state.<name>, stage, plot, plots)");
    }
  }
  const LineContext end{file, number};
  if (test.model.empty()) end.fail("no 'model = <name>' line");
  if (test.stages.empty()) end.fail("no 'stage = ...' line: the loading programme is empty");
  return test;
}

}  // namespace element_test
