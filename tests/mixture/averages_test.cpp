// Element averages (36)-(38) and the granular terms.
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "expect_error.hpp"
#include "rules/averages.hpp"

TEST(MixturePressure, WeightedByVolumeFractions) {
  // 0.2*1e5 + 0.3*2e5 + 0.5*4e5 = 2.8e5 Pa.
  const std::vector<double> f{0.2, 0.3, 0.5}, p{1e5, 2e5, 4e5};
  EXPECT_NEAR(mixture::mixture_pressure(f, p), 2.8e5, 1e-9);
}

TEST(MixturePressure, VoidScalesByNonVoidFraction) {
  const std::vector<double> f{0.2, 0.3, 0.5}, p{1e5, 2e5, 0.0};  // third material is void
  EXPECT_NEAR(mixture::mixture_pressure(f, p), 0.8e5, 1e-9);
  const std::vector<double> all_void{1.0}, zero{0.0};
  EXPECT_EQ(mixture::mixture_pressure(all_void, zero), 0.0);
}

TEST(MixtureDensity, SolidFluidAndGranular) {
  // rho^G = 0.6*2650 + 0.4*1000 = 1990; <rho> = 0.2*7850 + 0.3*1000 + 0.5*1990 = 2865 kg/m^3.
  const double rho_g = mixture::granular_density(0.4, 2650.0, 1000.0);
  EXPECT_DOUBLE_EQ(rho_g, 1990.0);
  const std::vector<double> f{0.2, 0.3, 0.5}, rho{7850.0, 1000.0, rho_g};
  EXPECT_NEAR(mixture::mixture_density(f, rho), 2865.0, 1e-10);
}

TEST(MixtureDensity, RejectsNegativeDensity) {
  const std::vector<double> f{0.5, 0.5}, rho{1000.0, -1.0};
  expect_error([&] { mixture::mixture_density(f, rho); }, MIXTURE_ERROR_INVALID_PARAMETER, "'densities'[1]");
}

TEST(MixtureExtraStress, ComponentwiseAverageWithVoid) {
  // Material 0: s = (1, -2, 1, 3) kPa with f = 0.25; material 1: void (0) with f = 0.75.
  const std::vector<double> f{0.25, 0.75};
  const std::vector<double> s{1e3, -2e3, 1e3, 3e3, 0.0, 0.0, 0.0, 0.0};
  const mixture::StressVector avg = mixture::mixture_extra_stress(f, s);
  EXPECT_DOUBLE_EQ(avg[0], 250.0);
  EXPECT_DOUBLE_EQ(avg[1], -500.0);
  EXPECT_DOUBLE_EQ(avg[2], 250.0);
  EXPECT_DOUBLE_EQ(avg[3], 750.0);
}

TEST(MixtureExtraStress, TwoMaterials) {
  const std::vector<double> f{0.4, 0.6};
  const std::vector<double> s{10.0, 20.0, -30.0, 5.0, -5.0, 0.0, 5.0, 1.0};
  const mixture::StressVector avg = mixture::mixture_extra_stress(f, s);
  EXPECT_DOUBLE_EQ(avg[0], 1.0);   // 4 - 3
  EXPECT_DOUBLE_EQ(avg[1], 8.0);   // 8 + 0
  EXPECT_DOUBLE_EQ(avg[2], -9.0);  // -12 + 3
  EXPECT_DOUBLE_EQ(avg[3], 2.6);   // 2 + 0.6
}

TEST(MixtureExtraStress, RejectsWrongLengthAndNaN) {
  const std::vector<double> f{0.4, 0.6};
  const std::vector<double> short_s{1.0, 2.0, 3.0, 4.0};
  expect_error([&] { mixture::mixture_extra_stress(f, short_s); }, MIXTURE_ERROR_INVALID_ARGUMENT, "'stresses'");
  std::vector<double> nan_s(8, 0.0);
  nan_s[6] = std::numeric_limits<double>::quiet_NaN();
  expect_error([&] { mixture::mixture_extra_stress(f, nan_s); }, MIXTURE_ERROR_NOT_FINITE, "'stresses'[6]");
}

TEST(GranularTerms, PressureAndExtraStress) {
  EXPECT_DOUBLE_EQ(mixture::granular_pressure(150e3, 100e3), 250e3);  // p^G = p^G' + p^fG
  const mixture::StressVector s = mixture::granular_extra_stress({10.0, -5.0, -5.0, 2.0}, 0.4, {1.0, 1.0, -2.0, 5.0});
  EXPECT_DOUBLE_EQ(s[0], 10.4);
  EXPECT_DOUBLE_EQ(s[2], -5.8);
  EXPECT_DOUBLE_EQ(s[3], 4.0);
}
