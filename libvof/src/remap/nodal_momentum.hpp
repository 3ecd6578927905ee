// Conservative remap of the nodal velocity in momentum
// (vof_transport_remap_nodal_velocity in vof.h): element masses shared among
// the nodes by median-dual corner areas of x- (equal shares on non-convex
// elements where a corner area is negative), element mass fluxes carrying
// the donor's mass-averaged velocity (material passing through the donor:
// its inflow's, flow_through.hpp), and the element increments of mass and
// momentum shared among its nodes in the same proportions. A node the step
// empties gives the momentum left on it to its neighbours that keep mass.
#pragma once

#include <span>

#include "remap/material_transport.hpp"
#include "remap/transport.hpp"

namespace vof {

/// densities: n_el * n_materials on x-; velocity, new_velocity: 2 * n_nodes
/// (may alias); new_node_masses: n_nodes or empty.
void remap_nodal_velocity(const Transport& transport, const MaterialTransport& materials,
                          std::span<const double> densities, std::span<const double> velocity,
                          std::span<double> new_velocity, std::span<double> new_node_masses);

}  // namespace vof
