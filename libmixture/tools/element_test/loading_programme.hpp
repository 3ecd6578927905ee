// Runs the loading programme of an element test on one material point
// through the public C API of libmixture (mixture.h) only: strain-controlled
// components take their increment directly; stress-controlled ones are
// found by a Newton iteration on their strain increments with the
// material's tangent, so that the stress reaches its (linearly
// interpolated) target at the end of every increment.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "test_description.hpp"

namespace element_test {

/// The material refused the test or a step failed; what() says where.
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct StateVariable {
  std::string name;
  int components = 1;
  int offset = 0;
};

/// The material point after an increment (row 0: the initial state).
struct Record {
  int stage = 0;  ///< 1-based; 0 for the initial state
  int increment = 0;
  double time = 0.0;
  std::array<double, 4> strain{};  ///< total {eps_xx, eps_yy, eps_zz, gamma_xy}
  std::array<double, 4> stress{};
  std::vector<double> state;
};

struct Result {
  /// Every parameter of the material with its value (defaults included).
  std::vector<std::pair<std::string, double>> parameters;
  std::vector<StateVariable> state_variables;
  std::vector<Record> records;
};

/// Newton tolerance on a stress-controlled component, relative to the
/// largest stress component (absolute floor 1e-8 Pa).
inline constexpr double stress_control_tolerance = 1e-9;
inline constexpr int newton_iterations = 50;

Result run_loading_programme(const TestDescription& test, const std::string& file);

}  // namespace element_test
