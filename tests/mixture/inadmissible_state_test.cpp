// Steps that lead out of a model's domain fail with a status instead of
// returning a meaningless state as success: hypoplastic steps that compress
// the void ratio below zero or start where the rates are not finite (these
// are not the tension cut-off, which still applies in tension), and plastic
// models given a negative equivalent plastic strain; and the work of a
// hypoplastic step is bounded. Outputs stay untouched on failure.
#include <gtest/gtest.h>

#include <array>
#include <string>
#include <vector>

#include "material_support.hpp"
#include "mixture/mixture.h"

namespace {

constexpr double untouched = 12345.0;

struct Outcome {
  mixture_status status = MIXTURE_SUCCESS;
  std::string message;
  std::array<double, 4> stress{};
  std::vector<double> state;
};

Outcome integrate(const MaterialHandle& m, const Stress& stress, const std::vector<double>& state, const Stress& d,
                  bool tangent) {
  Outcome out;
  out.stress.fill(untouched);
  out.state.assign(state.size(), untouched);
  Matrix t{};
  out.status = mixture_material_integrate(m.get(), stress.data(), state.data(), d.data(), 0.0, 1.0, out.stress.data(),
                                          out.state.data(), tangent ? t.data() : nullptr);
  out.message = mixture_last_error_message();
  return out;
}

void expect_refused(const Outcome& out, mixture_status status, const std::string& phrase) {
  EXPECT_EQ(out.status, status) << out.message;
  EXPECT_NE(out.message.find(phrase), std::string::npos) << out.message;
  for (double v : out.stress) EXPECT_EQ(v, untouched);
  for (double v : out.state) EXPECT_EQ(v, untouched);
}

TEST(InadmissibleHypoplasticStep, CompressionBelowZeroVoidRatioFails) {
  // e0 = 0.7 under a volumetric strain of -0.75: (1 + e0) exp(-0.75) - 1 < 0.
  MaterialHandle m("hypoplastic", {{"density", 1600.0}, {"initial_void_ratio", 0.7}, {"integration_tolerance", 0.01}});
  ASSERT_EQ(m.status(), MIXTURE_SUCCESS) << mixture_last_error_message();
  for (bool tangent : {false, true})
    expect_refused(integrate(m, {-1e5, -1e5, -1e5, 0.0}, m.initial_state(), {-0.25, -0.25, -0.25, 0.0}, tangent),
                   MIXTURE_ERROR_NOT_CONVERGED, "void ratio");
}

TEST(InadmissibleHypoplasticStep, TinyVoidRatioCompressedFails) {
  MaterialHandle m("hypoplastic", {{"density", 1600.0}, {"initial_void_ratio", 0.7}});
  ASSERT_EQ(m.status(), MIXTURE_SUCCESS) << mixture_last_error_message();
  std::vector<double> state = m.initial_state();
  state[0] = 1e-9;
  expect_refused(integrate(m, {-1e5, -1e5, -1e5, 0.0}, state, {-1e-3, 0.0, 0.0, 0.0}, false),
                 MIXTURE_ERROR_NOT_CONVERGED, "not defined");
}

TEST(InadmissibleHypoplasticStep, OverflowingPressureIsNotALossOfContact) {
  // At 1e20 Pa, e_i(p) underflows to 0 and the rates are not finite; the
  // step used to come back as the cut-off stress (-1, -1, -1, 0) Pa.
  MaterialHandle m("hypoplastic", {{"density", 1600.0}, {"initial_void_ratio", 0.7}});
  ASSERT_EQ(m.status(), MIXTURE_SUCCESS) << mixture_last_error_message();
  expect_refused(integrate(m, {-1e20, -1e20, -1e20, 0.0}, m.initial_state(), {-1e-4, 0.0, 0.0, 0.0}, false),
                 MIXTURE_ERROR_NOT_CONVERGED, "not defined");
}

TEST(InadmissibleHypoplasticStep, ExtensionStillLosesContact) {
  // The tension cut-off is unchanged: isotropic extension of a sample at
  // 1 kPa ends at -p_min I with success.
  MaterialHandle m("hypoplastic", {{"density", 1600.0}, {"initial_void_ratio", 0.7}});
  ASSERT_EQ(m.status(), MIXTURE_SUCCESS) << mixture_last_error_message();
  const Outcome out = integrate(m, {-1e3, -1e3, -1e3, 0.0}, m.initial_state(), {1e-2, 1e-2, 1e-2, 0.0}, true);
  ASSERT_EQ(out.status, MIXTURE_SUCCESS) << out.message;
  EXPECT_GT(out.state[0], 0.7);
  EXPECT_DOUBLE_EQ(out.stress[0], out.stress[1]);
  EXPECT_LT(out.stress[0], 0.0);
  EXPECT_GT(out.stress[0], -1e3);
}

TEST(InadmissibleHypoplasticStep, WorkOfAStepIsBounded) {
  // A tolerance no substep can meet used to hang the call (with the
  // tangent, its substep plan grew without bound).
  MaterialHandle m("hypoplastic", {{"density", 1600.0}, {"initial_void_ratio", 0.7},
                                   {"integration_tolerance", 1e-300}, {"minimum_substep", 1e-300}});
  ASSERT_EQ(m.status(), MIXTURE_SUCCESS) << mixture_last_error_message();
  for (bool tangent : {false, true})
    expect_refused(integrate(m, {-1e5, -1e5, -1e5, 0.0}, m.initial_state(), {-1e-3, 0.0, 0.0, 2e-4}, tangent),
                   MIXTURE_ERROR_NOT_CONVERGED, "more than 100000 substeps");
}

// A huge shear increment: accepted substeps used to shrink the next ones by
// 0.2 each, far below minimum_substep (the step failed at a substep of
// 3.8e-106 with minimum_substep = 1e-6). No substep may be smaller than
// minimum_substep: the failure comes at it.
TEST(InadmissibleHypoplasticStep, SubstepsStayAtOrAboveTheMinimum) {
  MaterialHandle m("hypoplastic", {{"density", 1600.0}, {"initial_void_ratio", 0.7}});
  ASSERT_EQ(m.status(), MIXTURE_SUCCESS) << mixture_last_error_message();
  const Outcome out = integrate(m, {-1e5, -1e5, -1e5, 0.0}, m.initial_state(), {-5.0, 3.0, 0.0, 4.0}, false);
  expect_refused(out, MIXTURE_ERROR_NOT_CONVERGED, "a substep of 1e-06 (minimum_substep = 1e-06)");
}

TEST(InadmissiblePlasticState, NegativeEquivalentPlasticStrainIsRefused) {
  const std::vector<std::pair<const char*, std::vector<std::pair<std::string, double>>>> models = {
      {"von_mises", {{"young_modulus", 1e7}, {"poisson_ratio", 0.3}, {"yield_stress", 1e4},
                     {"hardening_modulus", 1e6}, {"density", 2000.0}}},
      {"drucker_prager", {{"young_modulus", 1e7}, {"poisson_ratio", 0.3}, {"cohesion", 1e4},
                          {"friction_angle", 30.0}, {"density", 2000.0}}}};
  for (const auto& [model, parameters] : models) {
    MaterialHandle m(model, parameters);
    ASSERT_EQ(m.status(), MIXTURE_SUCCESS) << model << ": " << mixture_last_error_message();
    const Outcome out = integrate(m, {-1e4, -1e4, -1e4, 0.0}, {-1.0}, {1e-3, -1e-3, 0.0, 0.0}, true);
    SCOPED_TRACE(model);
    expect_refused(out, MIXTURE_ERROR_INVALID_ARGUMENT, "equivalent_plastic_strain");
  }
}

}  // namespace
