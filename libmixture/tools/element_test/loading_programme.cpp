#include "loading_programme.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "mixture/mixture.h"

namespace element_test {
namespace {

class Material {
 public:
  explicit Material(const TestDescription& test) {
    std::vector<const char*> names;
    std::vector<double> values;
    for (const auto& [name, value] : test.parameters) {
      names.push_back(name.c_str());
      values.push_back(value);
    }
    if (mixture_material_create(test.model.c_str(), static_cast<int32_t>(names.size()), names.data(), values.data(),
                                &handle_) != MIXTURE_SUCCESS) {
      throw RunError("model '" + test.model + "': " + mixture_last_error_message());
    }
  }
  ~Material() { mixture_material_destroy(&handle_); }
  Material(const Material&) = delete;
  Material& operator=(const Material&) = delete;
  const mixture_material* get() const { return handle_; }

 private:
  mixture_material* handle_ = nullptr;
};

void check(mixture_status status, const std::string& where) {
  if (status != MIXTURE_SUCCESS) {
    throw RunError(where + ": " + mixture_status_string(status) + ": " + mixture_last_error_message());
  }
}

std::vector<StateVariable> state_variables(const mixture_material* material) {
  int32_t count = 0;
  check(mixture_material_state_variable_count(material, &count), "state variables");
  std::vector<StateVariable> variables;
  for (int32_t i = 0; i < count; ++i) {
    const char* name = nullptr;
    int32_t components = 0, offset = 0;
    check(mixture_material_state_variable(material, i, &name, nullptr, &components, &offset), "state variable");
    variables.push_back({name, components, offset});
  }
  return variables;
}

void apply_initial_state(const TestDescription& test, const std::string& file,
                         const std::vector<StateVariable>& variables, std::vector<double>& state) {
  for (const StateValue& given : test.state) {
    const auto found = std::find_if(variables.begin(), variables.end(),
                                    [&](const StateVariable& v) { return v.name == given.name; });
    const std::string where = file + ":" + std::to_string(given.line) + ": state." + given.name;
    if (found == variables.end()) {
      std::string known;
      for (const StateVariable& v : variables) known += (known.empty() ? "" : ", ") + v.name;
      throw RunError(where + ": model '" + test.model + "' has no such state variable (known: " + known + ")");
    }
    if (static_cast<int>(given.values.size()) != found->components) {
      throw RunError(where + " needs " + std::to_string(found->components) + " value(s)");
    }
    std::copy(given.values.begin(), given.values.end(), state.begin() + found->offset);
  }
}

/// Solves a x = b (n <= 4) by Gaussian elimination with partial pivoting;
/// false if a is singular.
bool solve(std::array<std::array<double, 4>, 4> a, std::array<double, 4>& b, int n) {
  for (int k = 0; k < n; ++k) {
    int pivot = k;
    for (int i = k + 1; i < n; ++i) {
      if (std::abs(a[i][k]) > std::abs(a[pivot][k])) pivot = i;
    }
    if (!(std::abs(a[pivot][k]) > 0.0)) return false;
    std::swap(a[k], a[pivot]);
    std::swap(b[k], b[pivot]);
    for (int i = k + 1; i < n; ++i) {
      const double f = a[i][k] / a[k][k];
      for (int j = k; j < n; ++j) a[i][j] -= f * a[k][j];
      b[i] -= f * b[k];
    }
  }
  for (int k = n - 1; k >= 0; --k) {
    for (int j = k + 1; j < n; ++j) b[k] -= a[k][j] * b[j];
    b[k] /= a[k][k];
  }
  return true;
}

}  // namespace

Result run_loading_programme(const TestDescription& test, const std::string& file) {
  const Material material(test);
  Result result;
  int32_t n_parameters = 0;
  check(mixture_material_parameter_count(material.get(), &n_parameters), "parameter count");
  for (int32_t i = 0; i < n_parameters; ++i) {
    const char* name = nullptr;
    double value = 0.0;
    check(mixture_material_parameter(material.get(), i, &name, nullptr, nullptr, &value), "parameter");
    result.parameters.emplace_back(name, value);
  }
  result.state_variables = state_variables(material.get());
  int32_t size = 0;
  check(mixture_material_state_size(material.get(), &size), "state size");
  std::vector<double> state(size), next(size);
  check(mixture_material_initial_state(material.get(), state.data()), "initial state");
  apply_initial_state(test, file, result.state_variables, state);

  Record current{0, 0, 0.0, {}, test.stress, state};
  result.records.push_back(current);
  for (std::size_t s = 0; s < test.stages.size(); ++s) {
    const Stage& stage = test.stages[s];
    std::vector<int> controlled;  // stress-controlled components
    for (int i = 0; i < 4; ++i) {
      if (stage.control[i].stress_controlled) controlled.push_back(i);
    }
    const int n_controlled = static_cast<int>(controlled.size());
    const std::array<double, 4> stage_start = current.stress;
    const double dt = stage.duration / stage.increments;
    std::array<double, 4> increment{};  // Voigt strain increment; stress-controlled entries are unknowns
    for (int i = 0; i < 4; ++i) {
      if (!stage.control[i].stress_controlled) increment[i] = stage.control[i].value / stage.increments;
    }
    for (int k = 1; k <= stage.increments; ++k) {
      const double fraction = static_cast<double>(k) / stage.increments;
      std::array<double, 4> target{};
      for (int i : controlled) target[i] = stage_start[i] + fraction * (stage.control[i].value - stage_start[i]);
      std::array<double, 4> stress{};
      std::array<double, 16> tangent{};
      std::ostringstream where;
      where << file << ":" << stage.line << ": stage " << s + 1 << ", increment " << k;
      for (int iteration = 0;; ++iteration) {
        const double d[4] = {increment[0] / dt, increment[1] / dt, increment[2] / dt, 0.5 * increment[3] / dt};
        check(mixture_material_integrate(material.get(), current.stress.data(), current.state.data(), d, 0.0, dt,
                                         stress.data(), next.data(), n_controlled > 0 ? tangent.data() : nullptr),
              where.str());
        if (n_controlled == 0) break;
        double scale = 1e-8 / stress_control_tolerance;
        for (double x : stress) scale = std::max(scale, std::abs(x));
        std::array<double, 4> residual{};
        double worst = 0.0;
        for (int a = 0; a < n_controlled; ++a) {
          residual[a] = target[controlled[a]] - stress[controlled[a]];
          worst = std::max(worst, std::abs(residual[a]));
        }
        if (worst <= stress_control_tolerance * scale) break;
        if (iteration == newton_iterations) {
          std::ostringstream text;
          text << where.str() << ": the stress-controlled components did not reach their targets in "
               << newton_iterations << " Newton iterations (residual " << worst << " Pa)";
          throw RunError(text.str());
        }
        std::array<std::array<double, 4>, 4> jacobian{};
        for (int a = 0; a < n_controlled; ++a)
          for (int b = 0; b < n_controlled; ++b) jacobian[a][b] = tangent[4 * controlled[a] + controlled[b]];
        if (!solve(jacobian, residual, n_controlled)) {
          throw RunError(where.str() + ": singular tangent for the stress-controlled components");
        }
        for (int a = 0; a < n_controlled; ++a) increment[controlled[a]] += residual[a];
      }
      current.stage = static_cast<int>(s) + 1;
      current.increment = k;
      current.time += dt;
      for (int i = 0; i < 4; ++i) current.strain[i] += increment[i];
      current.stress = stress;
      current.state = next;
      result.records.push_back(current);
    }
  }
  return result;
}

}  // namespace element_test
