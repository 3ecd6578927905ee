// Step control of the Lagrangian core (the contract of Simulation::step):
// a failed step (Newton not converged, an element inverted, a constitutive
// integration failed) reports why and leaves the state unchanged, so the
// driver can retry with a smaller step; a problem that cannot be set up
// throws mmale::Error naming the culprit.
#include <gtest/gtest.h>

#include "fem/error.hpp"
#include "fem/lagrangian_core.hpp"
#include "fem/simulation.hpp"
#include "fem_test_support.hpp"

namespace mmale::fem {
namespace {

// Hypoplastic sand whose substepping may not refine below half the step:
// a strain increment too large for integration_tolerance fails to
// integrate (MIXTURE_ERROR_NOT_CONVERGED), a small one succeeds.
MaterialSpec stiff_substepping_sand() {
  return MaterialSpec{"soil", "hypoplastic", {{"initial_void_ratio", 0.7}, {"minimum_substep", 0.5}, {"integration_tolerance", 1e-4}}, 1600.0};
}

Problem compressed_block(double top_velocity) {
  Problem p;
  p.mesh = test::rectangle_mesh(0.0, 0.0, 1.0, 1.0, 2, 2);
  test::single_material(p, test::elastic("soil", 1e8, 6e7, 2000.0));
  p.velocity_bcs = {{"bottom", 0, test::constant(0.0)},
                    {"bottom", 1, test::constant(0.0)},
                    {"top", 1, test::constant(top_velocity)}};
  p.time.quasi_static = true;
  return p;
}

void expect_same_state(const Simulation& sim, const std::vector<double>& xy, const std::vector<Field>& elements,
                       double time) {
  EXPECT_EQ(sim.time(), time);
  EXPECT_EQ(sim.node_xy(), xy);
  const auto now = sim.element_fields();
  ASSERT_EQ(now.size(), elements.size());
  for (std::size_t i = 0; i < now.size(); ++i) EXPECT_EQ(now[i].values, elements[i].values) << now[i].name;
}

TEST(LagrangianCoreStepControl, NewtonFailureLeavesTheStateUnchanged) {
  Problem p = compressed_block(-1e-3);
  p.time.max_newton_iterations = 1;
  p.time.residual_tolerance = 1e-15;
  p.time.increment_tolerance = 1e-15;
  Simulation sim(p);
  const auto xy = sim.node_xy();
  const auto elements = sim.element_fields();
  const StepReport r = sim.step(1.0);
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.message.find("Newton did not converge"), std::string::npos) << r.message;
  expect_same_state(sim, xy, elements, 0.0);
}

TEST(LagrangianCoreStepControl, InvertedElementFailsTheStep) {
  Simulation sim(compressed_block(-1.0));  // the top moves down 1.0 in a step of 1 s: flattens the block
  const auto xy = sim.node_xy();
  const auto elements = sim.element_fields();
  const StepReport r = sim.step(1.0);
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.message.find("inverted"), std::string::npos) << r.message;
  expect_same_state(sim, xy, elements, 0.0);
  // A smaller step of the same motion succeeds.
  const StepReport small = sim.step(0.01);
  EXPECT_TRUE(small.converged) << small.message;
  EXPECT_DOUBLE_EQ(sim.time(), 0.01);
}

TEST(LagrangianCoreStepControl, ConstitutiveFailureFailsTheStepAndNamesTheMaterial) {
  Problem p = compressed_block(-0.01);  // oedometric: the sides on rollers
  p.velocity_bcs.push_back({"left", 0, test::constant(0.0)});
  p.velocity_bcs.push_back({"right", 0, test::constant(0.0)});
  test::single_material(p, stiff_substepping_sand());
  p.gravity = {0.0, -9.81};
  p.initial_stress = {true, 10.0, 0.5, std::nullopt};
  LagrangianCore core(p);
  const std::vector<double> xy = core.node_xy();
  const StepReport r = core.step(1.0);  // strain increment ~ 1e-2: one half-step substep is too coarse
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.message.find("material 'soil' (hypoplastic)"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("substepping did not converge"), std::string::npos) << r.message;
  EXPECT_EQ(core.node_xy(), xy);
  EXPECT_EQ(core.time(), 0.0);
  const StepReport small = core.step(0.002);  // strain increments ~ 2e-5
  EXPECT_TRUE(small.converged) << small.message;
}

// Forces whose squares overflow used to pass every convergence test
// (inf <= inf): the step was committed without iterating, with zero
// displacements. Now the step fails and says why.
TEST(LagrangianCoreStepControl, OverflowingForcesFailTheStep) {
  Problem traction = compressed_block(0.0);
  traction.velocity_bcs.pop_back();  // the top is free, loaded by the pressure
  traction.traction_bcs = {{"top", test::constant(1e155), std::nullopt}};
  Problem gravity = compressed_block(0.0);
  gravity.gravity = {0.0, -1e300};
  for (const Problem& p : {traction, gravity}) {
    Simulation sim(p);
    const auto xy = sim.node_xy();
    const auto elements = sim.element_fields();
    const StepReport r = sim.step(2.5e-7);  // the time of the message: not "0.000000"
    EXPECT_FALSE(r.converged);
    EXPECT_TRUE(r.message.find("exceed 1e150") != std::string::npos ||
                r.message.find("not finite") != std::string::npos)
        << r.message;
    EXPECT_NE(r.message.find("at t = 2.5e-07"), std::string::npos) << r.message;
    expect_same_state(sim, xy, elements, 0.0);
  }
}

TEST(LagrangianCoreStepControl, ReportsTimings) {
  Simulation sim(compressed_block(-1e-3));
  const StepReport r = sim.step(1.0);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_GT(r.newton_iterations, 0);
  EXPECT_GT(r.assembly_seconds, 0.0);
  EXPECT_GT(r.solve_seconds, 0.0);
  EXPECT_LE(r.residual_norm, 1e-8);
}

TEST(LagrangianCoreSetup, RejectsBadProblemsWithAClearMessage) {
  auto message_of = [](const Problem& p) {
    try {
      Simulation sim(p);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  Problem unknown_set = compressed_block(0.0);
  unknown_set.velocity_bcs.push_back({"nowhere", 0, test::constant(0.0)});
  EXPECT_NE(message_of(unknown_set).find("no node set 'nowhere'"), std::string::npos);
  Problem bad_fractions = compressed_block(0.0);
  bad_fractions.fractions[2] = 0.7;
  EXPECT_NE(message_of(bad_fractions).find("element 2: volume fractions sum to"), std::string::npos);
  Problem bad_model = compressed_block(0.0);
  bad_model.materials[0].model = "no_such_model";
  EXPECT_NE(message_of(bad_model).find("material 'soil'"), std::string::npos) << message_of(bad_model);
  Problem clockwise = compressed_block(0.0);
  std::swap(clockwise.mesh.element_nodes[1], clockwise.mesh.element_nodes[3]);
  EXPECT_NE(message_of(clockwise).find("element 0 is inverted"), std::string::npos) << message_of(clockwise);
}

}  // namespace
}  // namespace mmale::fem
