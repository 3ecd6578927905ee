// Bounds of the remapped nodal velocity (vof_transport_remap_nodal_velocity):
// v+ = (M- v- + Delta P) / M+ conserves momentum, but where the step nearly
// empties a node (a sliver of material leaving for void) the momentum the
// fluxes carried off at their elements' velocities is divided by the little
// mass that stays, and v+ can leave the range of the velocities around the
// node by any factor (1e13 m/s from 1 m/s flows were seen). A node's v+ is
// therefore kept, component by component, in the range of v- over the nodes
// of its elements (a local-extremum-diminishing nodal remap), and the
// momentum clipped off goes to the other nodes of its elements that keep
// mass (within their own ranges as far as these allow), so that momentum
// stays conserved.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "topology/mesh.hpp"

namespace vof {

/// Per node {x_lo, x_hi, y_lo, y_hi}: the range of `velocity` (2 per node)
/// over the nodes of the node's elements, the node itself included.
std::vector<std::array<double, 4>> neighbourhood_velocity_ranges(const Mesh& mesh, std::span<const double> velocity);

/// Brings every node's velocity with mass (node_mass > 0) into its range,
/// beyond a round-off margin. The momentum clipped off goes to the other
/// nodes of its elements with mass: first each up to the room its own range
/// leaves it, in proportion to that room, the rest as one velocity
/// increment of their total mass (which then may leave their ranges, by
/// about the clipped node's share of the mass times its range's width).
/// One pass, in node order; a node without such neighbours keeps its
/// velocity. Momentum is conserved.
void bound_nodal_velocities(const Mesh& mesh, std::span<const std::array<double, 4>> ranges,
                            std::span<const double> node_mass, std::span<double> velocity);

}  // namespace vof
