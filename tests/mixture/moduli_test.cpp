// Reuss average (39)_1, Biot-Willis coefficient (39)_2, Gassmann modulus (40).
#include <gtest/gtest.h>

#include <vector>

#include "expect_error.hpp"
#include "rules/gassmann.hpp"
#include "rules/reuss.hpp"

namespace {

// Eq. (40) exactly as printed in the paper, as an independent oracle.
double gassmann_as_printed(double n, double k_s, double k_f, double k_dr) {
  const double zeta = 1.0 - k_dr / k_s;
  return k_dr * (1.0 + zeta * zeta / (zeta * k_dr / k_s + n * (k_dr / k_f - k_dr / k_s)));
}

}  // namespace

TEST(ReussBulkModulus, TwoMaterialsHandValue) {
  // 1/K = 0.25/1 GPa + 0.75/3 GPa = 0.5 /GPa  ->  K = 2 GPa.
  const std::vector<double> f{0.25, 0.75}, k{1e9, 3e9};
  EXPECT_NEAR(mixture::reuss_bulk_modulus(f, k), 2e9, 1e-6);
}

TEST(ReussBulkModulus, SingleMaterialIsItsOwnModulus) {
  const std::vector<double> f{1.0}, k{2.2e9};
  EXPECT_DOUBLE_EQ(mixture::reuss_bulk_modulus(f, k), 2.2e9);
}

TEST(ReussBulkModulus, VoidIsExcluded) {
  // phi = 0.5; shares 0.4 and 0.6: 1/K = 0.4/1 GPa + 0.6/3 GPa = 0.6 /GPa.
  const std::vector<double> f{0.2, 0.3, 0.5}, k{1e9, 3e9, 0.0};
  EXPECT_NEAR(mixture::reuss_bulk_modulus(f, k), 1e9 / 0.6, 1e-5);
  EXPECT_DOUBLE_EQ(mixture::non_void_fraction(f, k), 0.5);
}

TEST(ReussBulkModulus, AllVoidIsZero) {
  const std::vector<double> f{0.5, 0.5}, k{0.0, 0.0};
  EXPECT_EQ(mixture::reuss_bulk_modulus(f, k), 0.0);
}

TEST(ReussBulkModulus, ZeroFractionDoesNotSoften) {
  const std::vector<double> f{0.0, 1.0}, k{1.0, 5e9};  // a very soft material with f = 0
  EXPECT_DOUBLE_EQ(mixture::reuss_bulk_modulus(f, k), 5e9);
}

TEST(BiotWillisCoefficient, IsOneMinusModulusRatio) {
  EXPECT_DOUBLE_EQ(mixture::biot_willis_coefficient(4e9, 36e9), 8.0 / 9.0);
  EXPECT_DOUBLE_EQ(mixture::biot_willis_coefficient(0.0, 36e9), 1.0);
}

TEST(GassmannBulkModulus, TextbookQuartzSandWithWater) {
  // n = 0.3, K_sG = 36 GPa (quartz), K_fG = 2.25 GPa (water), K_dr = 4 GPa:
  // zeta = 8/9, 1/M = (8/9 - 0.3)/36e9 + 0.3/2.25e9 = 1.496914e-10 /Pa,
  // M = 6.680412 GPa, K^G = 4 + (64/81) 6.680412 = 9.278351 GPa.
  const double k = mixture::gassmann_bulk_modulus(0.3, 36e9, 2.25e9, 4e9);
  EXPECT_NEAR(k, 9.278350515e9, 1.0);
  EXPECT_NEAR(k, gassmann_as_printed(0.3, 36e9, 2.25e9, 4e9), 1e-5);
  EXPECT_NEAR(mixture::biot_modulus(0.3, 36e9, 2.25e9, 4e9), 6.680412371e9, 1.0);
}

TEST(GassmannBulkModulus, RigidGrainsGiveDrainedPlusFluidOverPorosity) {
  // K_sG -> infinity: K^G -> K_dr + K_fG / n = 4 + 2.25/0.3 = 11.5 GPa.
  EXPECT_NEAR(mixture::gassmann_bulk_modulus(0.3, 1e30, 2.25e9, 4e9), 11.5e9, 1e-3);
}

TEST(GassmannBulkModulus, DryPoresGiveDrainedModulus) {
  EXPECT_EQ(mixture::gassmann_bulk_modulus(0.3, 36e9, 0.0, 4e9), 4e9);
  // K_fG -> 0 continuously: air at 0.1 MPa changes K^G by about zeta^2 K_fG / n.
  EXPECT_NEAR(mixture::gassmann_bulk_modulus(0.3, 36e9, 1e5, 4e9), 4e9, 1e6);
  EXPECT_GT(mixture::gassmann_bulk_modulus(0.3, 36e9, 1e5, 4e9), 4e9);
}

TEST(GassmannBulkModulus, SuspensionIsReussOfGrainsAndFluid) {
  // K_dr = 0 (no grain contacts): 1/K = 0.7/36e9 + 0.3/2.25e9 -> 6.545454 GPa.
  EXPECT_NEAR(mixture::gassmann_bulk_modulus(0.3, 36e9, 2.25e9, 0.0), 6.545454545e9, 1.0);
}

TEST(GassmannBulkModulus, RejectsSkeletonStifferThanVoigtBound) {
  // (1 - 0.3) * 36 GPa = 25.2 GPa < 30 GPa.
  expect_error([] { mixture::gassmann_bulk_modulus(0.3, 36e9, 2.25e9, 30e9); }, MIXTURE_ERROR_INVALID_PARAMETER,
               "'drained_modulus'");
}

TEST(GassmannBulkModulus, ValidatesEachArgument) {
  expect_error([] { mixture::gassmann_bulk_modulus(0.0, 36e9, 2.25e9, 4e9); }, MIXTURE_ERROR_INVALID_ARGUMENT,
               "'porosity'");
  expect_error([] { mixture::gassmann_bulk_modulus(1.0, 36e9, 2.25e9, 4e9); }, MIXTURE_ERROR_INVALID_ARGUMENT,
               "'porosity'");
  expect_error([] { mixture::gassmann_bulk_modulus(0.3, 0.0, 2.25e9, 4e9); }, MIXTURE_ERROR_INVALID_PARAMETER,
               "'grain_modulus'");
  expect_error([] { mixture::gassmann_bulk_modulus(0.3, 36e9, -1.0, 4e9); }, MIXTURE_ERROR_INVALID_PARAMETER,
               "'fluid_modulus'");
  expect_error([] { mixture::gassmann_bulk_modulus(0.3, 36e9, 2.25e9, -4e9); }, MIXTURE_ERROR_INVALID_PARAMETER,
               "'drained_modulus'");
  expect_error([] { mixture::biot_willis_coefficient(40e9, 36e9); }, MIXTURE_ERROR_INVALID_PARAMETER,
               "'drained_modulus'");
}
