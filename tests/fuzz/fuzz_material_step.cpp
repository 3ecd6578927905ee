// Fuzz target: the material step of libmixture's C API (mixture.h):
// mixture_material_create from a model name and parameters, the initial
// state, and mixture_material_integrate with its tangent.
//
// The input is an element-test description (data/element_tests/README.md,
// read by mixture-element-test's own parser; inputs it rejects are
// skipped): model, parameters, initial stress and state variables by name,
// stages. Each stage, up to max_stages, gives one strain increment from
// the end of the previous one: dt = duration / increments, the strain of a
// strain-controlled component divided by increments (a stress-controlled
// component is held: zero strain), and the vorticity of simple shear
// v_x = gamma_dot y, w = d_xy, so that the rotation of the stress is
// exercised too.
//
// The contract checked (mixture.h, CONVENTIONS and STEP):
//  - a material that cannot be created gives MIXTURE_ERROR_INVALID_PARAMETER
//    (the parser passes only finite numbers), leaves the handle NULL and
//    explains itself in mixture_last_error_message();
//  - a step either succeeds with finite stress, state and tangent, or fails
//    with a status other than MIXTURE_ERROR_INTERNAL ("please report it"),
//    a message, and its outputs untouched ("written only on success");
//  - no crash, sanitizer report or hang (libFuzzer's -timeout).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "mixture/mixture.h"
#include "test_description.hpp"

namespace {

constexpr std::size_t max_stages = 4;
// Written into the outputs before a step: a failed step must leave it.
constexpr double untouched = -1.2345e-67;

struct Material {
  mixture_material* handle = nullptr;
  ~Material() { mixture_material_destroy(&handle); }
};

bool all_finite(const double* values, std::size_t n) {
  return std::all_of(values, values + n, [](double x) { return std::isfinite(x); });
}

bool all_untouched(const double* values, std::size_t n) {
  return std::all_of(values, values + n, [](double x) { return std::memcmp(&x, &untouched, sizeof x) == 0; });
}

std::string last_error() { return mixture_last_error_message(); }

// The given state variables written into `state` by name; false if the
// description names a variable the model lacks or gives the wrong number of
// components (the description's error, not the library's).
bool apply_state(const mixture_material* material, const element_test::TestDescription& test,
                 std::vector<double>& state) {
  int32_t count = 0;
  fuzz::require(mixture_material_state_variable_count(material, &count) == MIXTURE_SUCCESS, last_error());
  for (const element_test::StateValue& given : test.state) {
    bool found = false;
    for (int32_t i = 0; i < count && !found; ++i) {
      const char* name = nullptr;
      int32_t components = 0, offset = 0;
      fuzz::require(mixture_material_state_variable(material, i, &name, nullptr, &components, &offset) ==
                        MIXTURE_SUCCESS, last_error());
      fuzz::require(offset >= 0 && offset + components <= static_cast<int32_t>(state.size()),
                    "state variable beyond the state size");
      if (given.name != name) continue;
      if (static_cast<int32_t>(given.values.size()) != components) return false;
      std::copy(given.values.begin(), given.values.end(), state.begin() + offset);
      found = true;
    }
    if (!found) return false;
  }
  return true;
}

// One increment of `stage` from (stress, state), replacing them on success;
// false if the step failed (correctly: the checks passed).
bool step(const mixture_material* material, const element_test::Stage& stage, std::array<double, 4>& stress,
          std::vector<double>& state) {
  const double dt = stage.duration / stage.increments;
  std::array<double, 4> d{};
  for (int i = 0; i < 4; ++i) {
    if (!stage.control[i].stress_controlled) d[i] = stage.control[i].value / stage.increments / dt;
  }
  d[3] *= 0.5;  // engineering shear strain gamma_xy to the tensor component
  std::array<double, 4> stress_np1;
  std::array<double, 16> tangent;
  std::vector<double> state_np1(state.size());
  stress_np1.fill(untouched);
  tangent.fill(untouched);
  std::fill(state_np1.begin(), state_np1.end(), untouched);
  const mixture_status status = mixture_material_integrate(material, stress.data(), state.data(), d.data(), d[3], dt,
                                                           stress_np1.data(), state_np1.data(), tangent.data());
  if (status != MIXTURE_SUCCESS) {
    fuzz::require(status != MIXTURE_ERROR_INTERNAL, "internal error: " + last_error());
    fuzz::require(!last_error().empty(), "a failed step without a message");
    fuzz::require(all_untouched(stress_np1.data(), 4) && all_untouched(state_np1.data(), state_np1.size()) &&
                      all_untouched(tangent.data(), 16),
                  "a failed step wrote its outputs");
    return false;
  }
  fuzz::require(all_finite(stress_np1.data(), 4), "a successful step with a stress not finite");
  fuzz::require(all_finite(state_np1.data(), state_np1.size()), "a successful step with a state not finite");
  fuzz::require(all_finite(tangent.data(), 16), "a successful step with a tangent not finite");
  stress = stress_np1;
  state = state_np1;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream text(std::string(reinterpret_cast<const char*>(data), size));
  element_test::TestDescription test;
  try {
    test = element_test::parse_test_description(text, "input");
  } catch (const element_test::FormatError&) {
    return -1;  // not a description: not added to the corpus
  }
  std::vector<const char*> names;
  std::vector<double> values;
  for (const auto& [name, value] : test.parameters) {
    names.push_back(name.c_str());
    values.push_back(value);
  }
  Material material;
  const mixture_status created = mixture_material_create(test.model.c_str(), static_cast<int32_t>(names.size()),
                                                         names.data(), values.data(), &material.handle);
  if (created != MIXTURE_SUCCESS) {
    fuzz::require(created == MIXTURE_ERROR_INVALID_PARAMETER,
                  std::string("creation failed with ") + mixture_status_string(created) + ": " + last_error());
    fuzz::require(material.handle == nullptr, "a failed creation returned a handle");
    fuzz::require(!last_error().empty(), "a failed creation without a message");
    return 0;
  }
  int32_t state_size = 0;
  fuzz::require(mixture_material_state_size(material.handle, &state_size) == MIXTURE_SUCCESS && state_size >= 0,
                last_error());
  std::vector<double> state(static_cast<std::size_t>(state_size));
  fuzz::require(mixture_material_initial_state(material.handle, state.data()) == MIXTURE_SUCCESS, last_error());
  fuzz::require(all_finite(state.data(), state.size()), "an initial state not finite");
  if (!apply_state(material.handle, test, state)) return -1;
  std::array<double, 4> stress = test.stress;
  for (std::size_t s = 0; s < std::min(test.stages.size(), max_stages); ++s) {
    if (!step(material.handle, test.stages[s], stress, state)) break;
  }
  return 0;
}
