// Validation of volume fractions and moduli: status and argument named.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "common/validate.hpp"
#include "expect_error.hpp"
#include "rules/reuss.hpp"

TEST(Validation, FractionSumToleranceIsOneE12) {
  const std::vector<double> k{1e9, 3e9};
  EXPECT_NO_THROW(mixture::reuss_bulk_modulus(std::vector<double>{0.5, 0.5 + 5e-13}, k));
  expect_error([&] { mixture::reuss_bulk_modulus(std::vector<double>{0.5, 0.5 + 2e-12}, k); },
               MIXTURE_ERROR_INVALID_ARGUMENT, "'fractions' sums to");
  expect_error([&] { mixture::reuss_bulk_modulus(std::vector<double>{0.5, 0.4}, k); }, MIXTURE_ERROR_INVALID_ARGUMENT,
               "'fractions' sums to");
}

TEST(Validation, FractionOutOfRangeNamesIndex) {
  const std::vector<double> k{1e9, 3e9, 2e9};
  expect_error([&] { mixture::reuss_bulk_modulus(std::vector<double>{0.6, -0.1, 0.5}, k); },
               MIXTURE_ERROR_INVALID_ARGUMENT, "'fractions'[1]");
  expect_error([&] { mixture::reuss_bulk_modulus(std::vector<double>{1.5, -0.25, -0.25}, k); },
               MIXTURE_ERROR_INVALID_ARGUMENT, "'fractions'[0]");
}

TEST(Validation, NotFiniteNamesIndex) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  expect_error([&] { mixture::reuss_bulk_modulus(std::vector<double>{0.5, nan}, std::vector<double>{1e9, 1e9}); },
               MIXTURE_ERROR_NOT_FINITE, "'fractions'[1]");
  expect_error([&] { mixture::reuss_bulk_modulus(std::vector<double>{0.5, 0.5}, std::vector<double>{1e9, inf}); },
               MIXTURE_ERROR_NOT_FINITE, "'bulk_moduli'[1]");
}

TEST(Validation, NegativeModulusIsInvalidParameter) {
  expect_error([&] { mixture::reuss_bulk_modulus(std::vector<double>{0.5, 0.5}, std::vector<double>{-1e9, 1e9}); },
               MIXTURE_ERROR_INVALID_PARAMETER, "'bulk_moduli'[0]");
}

TEST(Validation, CountsMustMatchAndBeNonZero) {
  expect_error([&] { mixture::reuss_bulk_modulus(std::vector<double>{1.0}, std::vector<double>{1e9, 1e9}); },
               MIXTURE_ERROR_INVALID_ARGUMENT, "'bulk_moduli' has 2 entries, expected 1");
  expect_error([&] { mixture::reuss_bulk_modulus(std::vector<double>{}, std::vector<double>{}); },
               MIXTURE_ERROR_INVALID_ARGUMENT, "'fractions' is empty");
}

TEST(Validation, PorosityOpenInterval) {
  expect_error([] { mixture::require_porosity(0.0, "porosity"); }, MIXTURE_ERROR_INVALID_ARGUMENT, "'porosity'");
  expect_error([] { mixture::require_porosity(1.0, "porosity"); }, MIXTURE_ERROR_INVALID_ARGUMENT, "'porosity'");
  expect_error([] { mixture::require_porosity(std::nan(""), "porosity"); }, MIXTURE_ERROR_NOT_FINITE, "'porosity'");
  EXPECT_NO_THROW(mixture::require_porosity(0.5, "porosity"));
}
