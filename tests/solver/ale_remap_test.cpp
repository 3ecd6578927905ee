// The remap step (solver/ale/) on states of the Lagrangian core: a
// relocation beyond the Courant limit is sub-cycled and conserves every
// material's mass; one beyond 64 sub-steps fails with a clear message and
// leaves the state unchanged; the void cut-off decides which material the
// Lagrangian step carries (its effect on the base reaction of a block).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ale/element_quality.hpp"
#include "ale/remap_step.hpp"
#include "fem/lagrangian_core.hpp"
#include "fem/simulation.hpp"
#include "fem_test_support.hpp"

namespace mmale::ale {
namespace {

// A 20 x 10 mesh of unit elements holding a block of sand (hypoplastic,
// prestressed) cut at fractions by the element edges, in void.
Problem block_in_void(MeshMotion motion) {
  Problem p;
  p.mesh = test::rectangle_mesh(0.0, 0.0, 20.0, 10.0, 20, 10);
  p.materials = {MaterialSpec{"sand", "hypoplastic", {{"initial_void_ratio", 0.75}}, 1600.0},
                 MaterialSpec{"void", "void", {}, 0.0}};
  for (std::int64_t e = 0; e < p.mesh.n_elements(); ++e) {
    const double x0 = static_cast<double>(e % 20), y0 = static_cast<double>(e / 20);
    const double overlap = std::max(0.0, std::min(x0 + 1.0, 11.6) - std::max(x0, 3.3)) *
                           std::max(0.0, std::min(y0 + 1.0, 7.45) - std::max(y0, 2.2));
    p.fractions.insert(p.fractions.end(), {overlap, 1.0 - overlap});
  }
  p.material_stresses = {{0, {-1e5, -1.3e5, -1.1e5, 1e4}, 0.0}};
  p.time.quasi_static = true;
  p.ale.mesh_motion = motion;
  return p;
}

std::vector<double> material_masses(const fem::CoreState& s, const std::vector<double>& volumes) {
  std::vector<double> masses(static_cast<std::size_t>(s.n_materials), 0.0);
  for (std::size_t e = 0; e < volumes.size(); ++e)
    for (int k = 0; k < s.n_materials; ++k)
      masses[k] += s.densities[e * s.n_materials + k] * s.fractions[e * s.n_materials + k] * volumes[e];
  return masses;
}

std::vector<double> unit_volumes(std::size_t n) { return std::vector<double>(n, 1.0); }

TEST(RemapStep, RelocationBeyondTheCourantLimitIsSubCycled) {
  const Problem p = block_in_void(MeshMotion::eulerian);
  fem::LagrangianCore core(p);
  RemapStep remap(core.problem(), core.materials());
  fem::CoreState& state = core.state_for_remap();
  // x-: the whole mesh translated by (2.3, 0.7) element sizes (a Lagrangian
  // step of a rigid motion); the Eulerian remap brings it back.
  for (std::size_t i = 0; i < state.node_xy.size(); ++i) state.node_xy[i] += i % 2 == 0 ? 2.3 : 0.7;
  const auto before = material_masses(state, unit_volumes(static_cast<std::size_t>(p.mesh.n_elements())));
  const RemapReport r = remap.apply(state, remap.quality(state.node_xy));
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_TRUE(r.remapped);
  EXPECT_GE(r.sub_steps, 8);  // (2.3 + 0.7) / 8 = 0.375 of an element per sub-step <= courant_max = 0.5
  EXPECT_LE(r.courant, p.ale.courant_max);
  EXPECT_EQ(state.node_xy, p.mesh.node_xy);
  const auto after = material_masses(state, unit_volumes(static_cast<std::size_t>(p.mesh.n_elements())));
  EXPECT_NEAR(after[0], before[0], 1e-12 * before[0]);
  for (std::size_t e = 0; e < static_cast<std::size_t>(p.mesh.n_elements()); ++e) {
    EXPECT_GE(state.fractions[2 * e], 0.0);
    EXPECT_LE(state.fractions[2 * e], 1.0);
    EXPECT_NEAR(state.fractions[2 * e] + state.fractions[2 * e + 1], 1.0, 1e-12);
  }
  std::printf("sub-cycled remap: %d sub-steps, Courant %.3f, mass change %.1e\n", r.sub_steps, r.courant,
              std::abs(after[0] / before[0] - 1.0));
}

TEST(RemapStep, RelocationBeyondSixtyFourSubStepsFailsAndLeavesTheStateUnchanged) {
  const Problem p = block_in_void(MeshMotion::eulerian);
  fem::LagrangianCore core(p);
  RemapStep remap(core.problem(), core.materials());
  fem::CoreState& state = core.state_for_remap();
  for (std::size_t i = 0; i < state.node_xy.size(); i += 2) state.node_xy[i] += 40.0;  // 40 elements: > 64 x 0.5
  const fem::CoreState before = state;
  const RemapReport r = remap.apply(state, remap.quality(state.node_xy));
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("more than 64 sub-steps"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("element"), std::string::npos) << r.message;  // libvof names the worst element
  EXPECT_EQ(state.node_xy, before.node_xy);
  EXPECT_EQ(state.fractions, before.fractions);
  EXPECT_EQ(state.stress, before.stress);
  EXPECT_EQ(state.state, before.state);
}

// A block of soil on a fixed base under gravity, in void; its top cuts the
// elements at fractions 0.05 to 0.95. The Lagrangian step carries the weight
// of the active elements only: the base reaction is g times their mass,
// and a larger cut-off drops the mass of the elements below it.
double base_reaction(double cutoff, double& active_mass) {
  Problem p;
  p.mesh = test::rectangle_mesh(0.0, 0.0, 4.0, 3.0, 4, 3);
  p.materials = {test::elastic("soil", 1e7, 5e6, 2000.0), MaterialSpec{"void", "void", {}, 0.0}};
  const std::vector<double> top_fraction{0.05, 0.2, 0.6, 0.95};  // of the elements of the middle row
  for (int e = 0; e < 12; ++e) {
    const double f = e < 4 ? 1.0 : e < 8 ? top_fraction[e - 4] : 0.0;
    p.fractions.insert(p.fractions.end(), {f, 1.0 - f});
  }
  p.gravity = {0.0, -10.0};
  p.velocity_bcs = {{"bottom", 0, test::constant(0.0)}, {"bottom", 1, test::constant(0.0)}};
  p.time.quasi_static = true;
  p.ale.void_cutoff = cutoff;
  Simulation sim(p);
  const StepReport r = sim.step(1.0);
  EXPECT_TRUE(r.converged) << r.message;
  active_mass = 0.0;
  for (int e = 0; e < 8; ++e) {
    const double f = e < 4 ? 1.0 : top_fraction[e - 4];
    if (f >= cutoff) active_mass += 2000.0 * f;
  }
  return sim.history_value({"base", "reaction_y", "bottom"});
}

// A water column collapsing in an Eulerian box with roller walls (the dam
// break's set-up, coarse): the remap carries momentum from the flow to the
// wall nodes, but a prescribed velocity component must stay prescribed (0)
// and the wall nodes on the walls, or material leaks through them.
TEST(RemapStep, PrescribedVelocityComponentsStayPrescribed) {
  Problem p;
  p.mesh = test::rectangle_mesh(0.0, 0.0, 0.3, 0.12, 15, 6);
  p.materials = {MaterialSpec{"water", "newtonian_fluid", {{"bulk_modulus", 1e6}, {"viscosity", 1e-3}}, 1000.0},
                 MaterialSpec{"void", "void", {}, 0.0}};
  for (std::int64_t e = 0; e < p.mesh.n_elements(); ++e) {
    const bool water = e % 15 < 3 && e / 15 < 5;  // 0.06 wide, 0.1 high
    p.fractions.insert(p.fractions.end(), {water ? 1.0 : 0.0, water ? 0.0 : 1.0});
  }
  p.gravity = {0.0, -9.81};
  for (const auto& [set, component] : {std::pair{"left", 0}, {"right", 0}, {"bottom", 1}})
    p.velocity_bcs.push_back({set, component, test::constant(0.0)});
  p.time.end_time = 1.0;
  p.time.dt = 0.002;
  p.ale.mesh_motion = MeshMotion::eulerian;
  Simulation simulation(p);
  const double water = simulation.history_value({"m", "mass", "water"});
  double worst = 0.0;
  for (int step = 0; step < 20; ++step) {
    const StepReport r = simulation.step(0.002);
    ASSERT_TRUE(r.converged) << r.message;
    const SimulationState s = simulation.saved_state();
    for (const auto& [set, component] : {std::pair{"left", 0}, {"right", 0}, {"bottom", 1}}) {
      for (const std::int64_t node : p.mesh.node_sets.at(set)) {
        const auto dof = static_cast<std::size_t>(2 * node + component);
        worst = std::max({worst, std::abs(s.core.velocity[dof]), std::abs(s.core.acceleration[dof])});
      }
    }
  }
  EXPECT_EQ(worst, 0.0);
  EXPECT_NEAR(simulation.history_value({"m", "mass", "water"}), water, 1e-12 * water);
}

TEST(VoidCutoff, TheBaseCarriesTheWeightOfTheActiveElementsOnly) {
  double mass_small = 0.0, mass_large = 0.0;
  const double small = base_reaction(1e-3, mass_small), large = base_reaction(0.3, mass_large);
  EXPECT_NEAR(small, 10.0 * mass_small, 1e-9 * small);  // all 8 elements: 4 + 1.8 element masses
  EXPECT_NEAR(large, 10.0 * mass_large, 1e-9 * large);  // 0.05 and 0.2 dropped
  EXPECT_NEAR(small - large, 10.0 * 2000.0 * 0.25, 1e-9 * small);
  std::printf("void cut-off 1e-3: base reaction %.1f N/m; 0.3: %.1f N/m (the 0.25 element of soil below it dropped)\n",
              small, large);
}

}  // namespace
}  // namespace mmale::ale
