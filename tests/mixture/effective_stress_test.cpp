// Principle of effective stress (48)-(49), signs of eq. (3).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "expect_error.hpp"
#include "rules/effective_stress.hpp"

TEST(EffectiveStress, HandValueWithPaperSigns) {
  // sigma' = sigma + p^fG I - n s^fG, tension positive, p positive in compression:
  // xx: -300e3 + 100e3 - 0.4*1e3 = -200400, yy: -200e3 + 100e3 + 0.4*500 = -99800,
  // zz: -250e3 + 100e3 + 200 = -149800, xy: 50e3 - 0.4*200 = 49920.
  const mixture::StressVector sigma{-300e3, -200e3, -250e3, 50e3};
  const mixture::StressVector s_fluid{1e3, -500.0, -500.0, 200.0};
  const auto eff = mixture::effective_stress(sigma, 100e3, 0.4, s_fluid);
  EXPECT_DOUBLE_EQ(eff[0], -200400.0);
  EXPECT_DOUBLE_EQ(eff[1], -99800.0);
  EXPECT_DOUBLE_EQ(eff[2], -149800.0);
  EXPECT_DOUBLE_EQ(eff[3], 49920.0);
}

TEST(EffectiveStress, TerzaghiWithoutFluidExtraStress) {
  // Eq. (48): a pore pressure equal to the confining pressure leaves no effective stress.
  const auto eff = mixture::effective_stress({-1e5, -1e5, -1e5, 0.0}, 1e5, 0.3, {0.0, 0.0, 0.0, 0.0});
  for (double c : eff) EXPECT_EQ(c, 0.0);
}

TEST(EffectiveStress, RoundTrip) {
  const mixture::StressVector sigma{-123.5e3, 45.25e3, -7.0e3, 13.0e3};
  const mixture::StressVector s_fluid{3.0, -1.0, -2.0, 0.5};
  const auto back = mixture::total_stress(mixture::effective_stress(sigma, 77e3, 0.35, s_fluid), 77e3, 0.35, s_fluid);
  for (std::size_t c = 0; c < 4; ++c) EXPECT_NEAR(back[c], sigma[c], 1e-9);
}

TEST(EffectiveStress, Validates) {
  expect_error([] { mixture::effective_stress({0, 0, 0, 0}, 1.0, 1.2, {0, 0, 0, 0}); },
               MIXTURE_ERROR_INVALID_ARGUMENT, "'porosity'");
  expect_error([] { mixture::effective_stress({0, 0, 0, 0}, std::numeric_limits<double>::infinity(), 0.3, {0, 0, 0, 0}); },
               MIXTURE_ERROR_NOT_FINITE, "'pore_pressure'");
  expect_error([] { mixture::total_stress({0, 0, std::nan(""), 0}, 1.0, 0.3, {0, 0, 0, 0}); },
               MIXTURE_ERROR_NOT_FINITE, "'effective_stress'[2]");
}
