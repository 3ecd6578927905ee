// Porosity evolution (41) and compression models (43).
#include <gtest/gtest.h>

#include <cmath>

#include "expect_error.hpp"
#include "rules/compression.hpp"
#include "rules/porosity.hpp"

TEST(PorosityUpdate, ClosedFormForCompressionAtConstantGrainPressure) {
  // n = 0.4, div v = -0.1 /s, dt = 1 s, no pressure rates:
  // n_out = 1 - 0.6 exp(0.1) = 0.3368974491546114.
  EXPECT_NEAR(mixture::porosity_update(0.4, 0.0, 0.0, 36e9, 1e8, -0.1, 1.0), 0.3368974491546114, 1e-15);
}

TEST(PorosityUpdate, GrainPressureRateOfEq41) {
  // p^sG' = 1e5 * 36e9/1e8 + 1e6 = 3.7e7 Pa/s.
  EXPECT_DOUBLE_EQ(mixture::grain_pressure_rate(1e5, 1e6, 36e9, 1e8), 3.7e7);
}

TEST(PorosityUpdate, AgreesWithRungeKuttaIntegrationOfEq41) {
  const double k_s = 36e9, k_dr = 1e8, div_v = -0.05, dt = 2.0;
  const double p_sG_rate = mixture::grain_pressure_rate(1e5, 1e6, k_s, k_dr);
  double n = 0.45;
  const int steps = 1000;
  const double h = dt / steps;
  for (int i = 0; i < steps; ++i) {
    const double a = mixture::porosity_rate(n, p_sG_rate, k_s, div_v);
    const double b = mixture::porosity_rate(n + 0.5 * h * a, p_sG_rate, k_s, div_v);
    const double c = mixture::porosity_rate(n + 0.5 * h * b, p_sG_rate, k_s, div_v);
    const double d = mixture::porosity_rate(n + h * c, p_sG_rate, k_s, div_v);
    n += h / 6.0 * (a + 2.0 * b + 2.0 * c + d);
  }
  EXPECT_NEAR(mixture::porosity_update(0.45, 1e5, 1e6, k_s, k_dr, div_v, dt), n, 1e-13);
}

TEST(PorosityUpdate, RejectsStepThatClosesThePores) {
  // 1 - 0.6 e^1 < 0.
  expect_error([] { mixture::porosity_update(0.4, 0.0, 0.0, 36e9, 1e8, -1.0, 1.0); }, MIXTURE_ERROR_INVALID_ARGUMENT,
               "porosity");
  expect_error([] { mixture::porosity_update(0.4, 0.0, 0.0, 36e9, 0.0, -1.0, 1.0); }, MIXTURE_ERROR_INVALID_PARAMETER,
               "'drained_modulus'");
}

TEST(ConstituentDensityUpdate, ExactSolutionOfEq43) {
  // Water, K = 2.2 GPa, dp = 10 MPa: rho = 1000 exp(1e7/2.2e9) = 1004.5558007941615.
  EXPECT_NEAR(mixture::constituent_density_update(1000.0, 2.2e9, 1e7), 1004.5558007941615, 1e-10);
  // Unloading back restores the density.
  const double up = mixture::constituent_density_update(1000.0, 2.2e9, 1e7);
  EXPECT_NEAR(mixture::constituent_density_update(up, 2.2e9, -1e7), 1000.0, 1e-10);
}

TEST(ConstituentDensityUpdate, VoidStaysVoidAndHasNoMass) {
  EXPECT_EQ(mixture::constituent_density_update(0.0, 0.0, 1e7), 0.0);
  expect_error([] { mixture::constituent_density_update(1000.0, 0.0, 1e7); }, MIXTURE_ERROR_INVALID_PARAMETER,
               "'bulk_modulus'");
}
