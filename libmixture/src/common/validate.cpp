#include "common/validate.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "common/error.hpp"

namespace mixture {
namespace {

std::string describe(const char* name, std::size_t index, double value) {
  std::ostringstream text;
  text.precision(17);
  text << "argument '" << name << "'[" << index << "] is " << value;
  return text.str();
}

std::string describe(const char* name, double value) {
  std::ostringstream text;
  text.precision(17);
  text << "argument '" << name << "' is " << value;
  return text.str();
}

}  // namespace

void require_finite(double x, const char* name) {
  if (!std::isfinite(x)) throw Error(MIXTURE_ERROR_NOT_FINITE, describe(name, x) + ", must be finite");
}

void require_finite(std::span<const double> values, const char* name) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw Error(MIXTURE_ERROR_NOT_FINITE, describe(name, i, values[i]) + ", must be finite");
    }
  }
}

void require_fractions(std::span<const double> fractions, const char* name) {
  if (fractions.empty()) {
    throw Error(MIXTURE_ERROR_INVALID_ARGUMENT, std::string("argument '") + name + "' is empty, need at least one material");
  }
  require_finite(fractions, name);
  double sum = 0.0;
  for (std::size_t i = 0; i < fractions.size(); ++i) {
    if (fractions[i] < 0.0 || fractions[i] > 1.0) {
      throw Error(MIXTURE_ERROR_INVALID_ARGUMENT, describe(name, i, fractions[i]) + ", must be in [0, 1]");
    }
    sum += fractions[i];
  }
  if (std::abs(sum - 1.0) > fraction_sum_tolerance) {
    std::ostringstream text;
    text.precision(17);
    text << "argument '" << name << "' sums to " << sum << ", must sum to 1 within " << fraction_sum_tolerance;
    throw Error(MIXTURE_ERROR_INVALID_ARGUMENT, text.str());
  }
}

void require_same_count(std::size_t expected, std::size_t actual, const char* name) {
  if (expected != actual) {
    throw Error(MIXTURE_ERROR_INVALID_ARGUMENT, std::string("argument '") + name + "' has " + std::to_string(actual) +
                                                    " entries, expected " + std::to_string(expected));
  }
}

void require_moduli_or_void(std::span<const double> moduli, const char* name) {
  require_finite(moduli, name);
  for (std::size_t i = 0; i < moduli.size(); ++i) {
    if (moduli[i] < 0.0) {
      throw Error(MIXTURE_ERROR_INVALID_PARAMETER, describe(name, i, moduli[i]) + ", must be > 0 (or 0 for void)");
    }
  }
}

void require_positive_parameter(double x, const char* name) {
  require_finite(x, name);
  if (!(x > 0.0)) throw Error(MIXTURE_ERROR_INVALID_PARAMETER, describe(name, x) + ", must be > 0");
}

void require_non_negative_parameter(double x, const char* name) {
  require_finite(x, name);
  if (x < 0.0) throw Error(MIXTURE_ERROR_INVALID_PARAMETER, describe(name, x) + ", must be >= 0");
}

void require_porosity(double n, const char* name) {
  require_finite(n, name);
  if (!(n > 0.0 && n < 1.0)) throw Error(MIXTURE_ERROR_INVALID_ARGUMENT, describe(name, n) + ", must be in (0, 1)");
}

}  // namespace mixture
