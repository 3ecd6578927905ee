// The mixture rules through the C API: results, NULL handling, statuses,
// the thread-local last-error message, untouched outputs on failure.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <thread>

#include "mixture/mixture.h"

namespace {

bool message_contains(const char* part) { return std::string(mixture_last_error_message()).find(part) != std::string::npos; }

}  // namespace

TEST(MixtureCapiRules, ReussAndLastErrorClearedOnSuccess) {
  const double f[2] = {0.25, 0.75}, k[2] = {1e9, 3e9};
  double out = -1.0;
  EXPECT_EQ(mixture_reuss_bulk_modulus(2, f, nullptr, &out), MIXTURE_ERROR_NULL_POINTER);
  EXPECT_TRUE(message_contains("'bulk_moduli' is NULL"));
  EXPECT_EQ(out, -1.0);
  ASSERT_EQ(mixture_reuss_bulk_modulus(2, f, k, &out), MIXTURE_SUCCESS);
  EXPECT_NEAR(out, 2e9, 1e-6);
  EXPECT_STREQ(mixture_last_error_message(), "");
}

TEST(MixtureCapiRules, NullPointersAreNamed) {
  const double f[1] = {1.0}, k[1] = {1e9};
  double out = 0.0, s[4] = {};
  EXPECT_EQ(mixture_reuss_bulk_modulus(1, nullptr, k, &out), MIXTURE_ERROR_NULL_POINTER);
  EXPECT_TRUE(message_contains("'fractions'"));
  EXPECT_EQ(mixture_reuss_bulk_modulus(1, f, k, nullptr), MIXTURE_ERROR_NULL_POINTER);
  EXPECT_TRUE(message_contains("'k'"));
  EXPECT_EQ(mixture_average_extra_stress(1, f, nullptr, s), MIXTURE_ERROR_NULL_POINTER);
  EXPECT_TRUE(message_contains("'stresses'"));
  EXPECT_EQ(mixture_volume_fraction_update(1, f, k, 0.1, 1.0, nullptr), MIXTURE_ERROR_NULL_POINTER);
  EXPECT_TRUE(message_contains("'fractions_out'"));
  EXPECT_EQ(mixture_effective_stress(nullptr, 0.0, 0.3, s, s), MIXTURE_ERROR_NULL_POINTER);
  EXPECT_TRUE(message_contains("'total_stress'"));
  EXPECT_EQ(mixture_gassmann_bulk_modulus(0.3, 36e9, 2.25e9, 4e9, nullptr), MIXTURE_ERROR_NULL_POINTER);
  EXPECT_EQ(mixture_biot_willis_coefficient(4e9, 36e9, nullptr), MIXTURE_ERROR_NULL_POINTER);
  EXPECT_EQ(mixture_porosity_update(0.4, 0, 0, 36e9, 1e8, 0, 1, nullptr), MIXTURE_ERROR_NULL_POINTER);
  EXPECT_EQ(mixture_constituent_density_update(1000.0, 2.2e9, 0.0, nullptr), MIXTURE_ERROR_NULL_POINTER);
  EXPECT_EQ(mixture_granular_density(0.4, 2650.0, 1000.0, nullptr), MIXTURE_ERROR_NULL_POINTER);
  EXPECT_EQ(mixture_average_pressure(1, f, nullptr, &out), MIXTURE_ERROR_NULL_POINTER);
  EXPECT_EQ(mixture_average_density(1, f, k, nullptr), MIXTURE_ERROR_NULL_POINTER);
  EXPECT_EQ(mixture_total_stress(s, 0.0, 0.3, nullptr, s), MIXTURE_ERROR_NULL_POINTER);
  EXPECT_TRUE(message_contains("'pore_fluid_extra_stress'"));
}

TEST(MixtureCapiRules, MaterialCountMustBePositive) {
  const double f[1] = {1.0}, k[1] = {1e9};
  double out = 0.0;
  EXPECT_EQ(mixture_reuss_bulk_modulus(0, f, k, &out), MIXTURE_ERROR_INVALID_ARGUMENT);
  EXPECT_TRUE(message_contains("'n_materials' is 0"));
  EXPECT_EQ(mixture_average_pressure(-3, f, k, &out), MIXTURE_ERROR_INVALID_ARGUMENT);
}

TEST(MixtureCapiRules, StatusesOfValidationErrors) {
  const double bad_f[2] = {0.5, 0.6}, k[2] = {1e9, 1e9}, nan_k[2] = {1e9, NAN}, neg_k[2] = {1e9, -1.0};
  const double f[2] = {0.5, 0.5};
  double out = 7.0;
  EXPECT_EQ(mixture_reuss_bulk_modulus(2, bad_f, k, &out), MIXTURE_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(mixture_reuss_bulk_modulus(2, f, nan_k, &out), MIXTURE_ERROR_NOT_FINITE);
  EXPECT_TRUE(message_contains("'bulk_moduli'[1]"));
  EXPECT_EQ(mixture_reuss_bulk_modulus(2, f, neg_k, &out), MIXTURE_ERROR_INVALID_PARAMETER);
  EXPECT_EQ(out, 7.0);
  EXPECT_EQ(mixture_gassmann_bulk_modulus(0.3, 36e9, 2.25e9, 30e9, &out), MIXTURE_ERROR_INVALID_PARAMETER);
  EXPECT_TRUE(message_contains("Voigt bound"));
}

TEST(MixtureCapiRules, AveragesAndGranularDensity) {
  const double f[3] = {0.2, 0.3, 0.5}, p[3] = {1e5, 2e5, 4e5};
  double out = 0.0;
  ASSERT_EQ(mixture_average_pressure(3, f, p, &out), MIXTURE_SUCCESS);
  EXPECT_NEAR(out, 2.8e5, 1e-9);
  ASSERT_EQ(mixture_granular_density(0.4, 2650.0, 1000.0, &out), MIXTURE_SUCCESS);
  EXPECT_DOUBLE_EQ(out, 1990.0);
  const double rho[3] = {7850.0, 1000.0, 1990.0};
  ASSERT_EQ(mixture_average_density(3, f, rho, &out), MIXTURE_SUCCESS);
  EXPECT_NEAR(out, 2865.0, 1e-10);
  const double s[8] = {10.0, 20.0, -30.0, 5.0, -5.0, 0.0, 5.0, 1.0}, g[2] = {0.4, 0.6};
  double avg[4] = {};
  ASSERT_EQ(mixture_average_extra_stress(2, g, s, avg), MIXTURE_SUCCESS);
  EXPECT_DOUBLE_EQ(avg[3], 2.6);
}

TEST(MixtureCapiRules, VolumeFractionUpdateInPlace) {
  double f[3] = {0.2, 0.5, 0.3};
  const double k[3] = {1e5, 2.2e9, 36e9};
  ASSERT_EQ(mixture_volume_fraction_update(3, f, k, -3.0, 1.0, f), MIXTURE_SUCCESS);
  EXPECT_NEAR(f[0] + f[1] + f[2], 1.0, 1e-14);
  EXPECT_LT(f[0], 0.2);
}

TEST(MixtureCapiRules, PorosityDensityAndModuli) {
  double out = 0.0;
  ASSERT_EQ(mixture_porosity_update(0.4, 0.0, 0.0, 36e9, 1e8, -0.1, 1.0, &out), MIXTURE_SUCCESS);
  EXPECT_NEAR(out, 0.3368974491546114, 1e-15);
  ASSERT_EQ(mixture_constituent_density_update(1000.0, 2.2e9, 1e7, &out), MIXTURE_SUCCESS);
  EXPECT_NEAR(out, 1004.5558007941615, 1e-10);
  ASSERT_EQ(mixture_biot_willis_coefficient(4e9, 36e9, &out), MIXTURE_SUCCESS);
  EXPECT_DOUBLE_EQ(out, 8.0 / 9.0);
  ASSERT_EQ(mixture_gassmann_bulk_modulus(0.3, 36e9, 2.25e9, 4e9, &out), MIXTURE_SUCCESS);
  EXPECT_NEAR(out, 9.278350515e9, 1.0);
}

TEST(MixtureCapiRules, EffectiveStressRoundTripInPlace) {
  double sigma[4] = {-300e3, -200e3, -250e3, 50e3};
  const double s_fluid[4] = {1e3, -500.0, -500.0, 200.0};
  ASSERT_EQ(mixture_effective_stress(sigma, 100e3, 0.4, s_fluid, sigma), MIXTURE_SUCCESS);
  EXPECT_DOUBLE_EQ(sigma[0], -200400.0);
  ASSERT_EQ(mixture_total_stress(sigma, 100e3, 0.4, s_fluid, sigma), MIXTURE_SUCCESS);
  EXPECT_NEAR(sigma[0], -300e3, 1e-9);
  EXPECT_NEAR(sigma[3], 50e3, 1e-9);
}

TEST(MixtureCapiRules, LastErrorIsThreadLocal) {
  double out = 0.0;
  ASSERT_EQ(mixture_gassmann_bulk_modulus(2.0, 36e9, 2.25e9, 4e9, &out), MIXTURE_ERROR_INVALID_ARGUMENT);
  std::string other;
  std::thread([&] {
    other = mixture_last_error_message();
    const double f[1] = {1.0}, k[1] = {-1.0};
    mixture_reuss_bulk_modulus(1, f, k, &out);
  }).join();
  EXPECT_EQ(other, "");
  EXPECT_TRUE(message_contains("'porosity'"));
}
