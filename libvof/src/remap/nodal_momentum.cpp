#include "remap/nodal_momentum.hpp"

#include <algorithm>
#include <vector>

#include "remap/flow_through.hpp"
#include "remap/nodal_velocity_bounds.hpp"

namespace vof {
namespace {

// Corner shares of x-: corner I of element e is the quadrilateral (node I,
// midpoint of edge I, centroid, midpoint of edge prev(I)); its signed area
// over V_e. The corners tile the element, so the shares sum to 1. They are
// positive on convex elements; where one is negative (a non-convex element
// whose centroid lies beyond a reflex node) the element's shares are equal,
// 1 / n_en, so that no node mass is negative.
void corner_shares(const Transport& transport, std::vector<double>& shares) {
  const Mesh& mesh = transport.before();
  shares.resize(static_cast<std::size_t>(mesh.n_connectivity()));
  for (std::int64_t e = 0; e < mesh.n_elements(); ++e) {
    const int n = mesh.element_size(e);
    const Vec2 c = transport.centroids_before()[static_cast<std::size_t>(e)];
    const double volume = transport.volumes_before()[static_cast<std::size_t>(e)];
    const auto begin = static_cast<std::size_t>(mesh.element_begin(e));
    bool negative = false;
    for (int I = 0; I < n; ++I) {
      const Vec2 x = mesh.node(mesh.global_node(e, I)) - c;
      const Vec2 next = mesh.node(mesh.global_node(e, mesh.next(e, I))) - c;
      const Vec2 prev = mesh.node(mesh.global_node(e, mesh.prev(e, I))) - c;
      const Vec2 mid_next = 0.5 * (x + next);
      const Vec2 mid_prev = 0.5 * (x + prev);
      // Quadrilateral (x, mid_next, 0, mid_prev), the centroid at the origin.
      const double area = 0.5 * (cross(x, mid_next) + cross(mid_prev, x));
      shares[begin + static_cast<std::size_t>(I)] = area / volume;
      negative = negative || area < 0.0;
    }
    if (negative) std::fill_n(shares.begin() + static_cast<std::ptrdiff_t>(begin), n, 1.0 / n);
  }
}

// Material passing through a donor (flow_through.hpp): the part of material
// k's outflow beyond the donor's holding carries the density and mass-mean
// velocity of the donor's inflow of k, not the donor's. The material mass
// fluxes of the region loop (donor state) are corrected by the difference,
// to donor and receiver alike (the flow-through donors: those of
// MaterialTransport::through_entries).
void add_through_corrections(const Transport& transport, const MaterialTransport& materials,
                             std::span<const double> densities, std::span<const Vec2> element_velocity,
                             std::span<double> mass_change, std::span<Vec2> momentum_change) {
  const auto n_mat = static_cast<std::size_t>(materials.n_materials);
  const std::span<const TransportRegion> regions = transport.regions();
  const Mesh& mesh = transport.before();
  std::vector<FlowLink> links;
  std::vector<ThroughDonor> donors;
  std::vector<double> weights, values;
  for (std::size_t k = 0; k < n_mat; ++k) {
    donors.clear();
    for (std::size_t i = 0; i < materials.through_entries.size(); ++i) {
      const auto entry = static_cast<std::size_t>(materials.through_entries[i]);
      if (entry % n_mat == k) donors.push_back({static_cast<std::int64_t>(entry / n_mat), materials.through_parts[entry]});
    }
    if (donors.empty()) continue;
    const auto part_of = [&](std::int64_t e) {
      return e >= 0 ? materials.through_parts[static_cast<std::size_t>(e) * n_mat + k] : 0.0;
    };
    // The fluxes of k entering or leaving a flow-through donor (each once:
    // from its donor if that is one), found on the donors' edges, and their
    // held parts with the donor's (or, entering through the boundary, the
    // receiver's) state.
    links.clear();
    for (const ThroughDonor& through : donors) {
      const std::int64_t d = through.element;
      for (std::int64_t edge = mesh.element_begin(d); edge < mesh.element_begin(d + 1); ++edge) {
        const Transport::RegionRange range = transport.edge_regions(edge);
        for (std::size_t j = range.first; j < range.first + range.count; ++j) {
          if (regions[j].swept.volume == 0.0) continue;
          const double volume = materials.region_materials[j * n_mat + k].volume;
          const std::int64_t donor = regions[j].donor(), receiver = regions[j].receiver();
          if (volume > 0.0 && (donor == d || (receiver == d && part_of(donor) == 0.0))) {
            const auto source = static_cast<std::size_t>(donor >= 0 ? donor : receiver);
            links.push_back({donor, receiver, volume, densities[source * n_mat + k], links.size()});
          }
        }
      }
    }
    weights.resize(links.size());
    values.resize(2 * links.size());
    for (std::size_t i = 0; i < links.size(); ++i) {
      const FlowLink& l = links[i];
      const Vec2 u = element_velocity[static_cast<std::size_t>(l.donor >= 0 ? l.donor : l.receiver)];
      weights[i] = (1.0 - part_of(l.donor)) * l.volume * l.density;
      values[2 * i] = u.x;
      values[2 * i + 1] = u.y;
    }
    add_through_flows(donors, links, 2, false, weights, values);
    for (std::size_t i = 0; i < links.size(); ++i) {
      const FlowLink& l = links[i];
      if (part_of(l.donor) == 0.0) continue;  // unchanged
      const Vec2 u = element_velocity[static_cast<std::size_t>(l.donor)];
      const double before = l.volume * l.density;  // the region loop's flux
      const double dm = weights[i] - before;
      const Vec2 dp = Vec2{weights[i] * values[2 * i], weights[i] * values[2 * i + 1]} - before * u;
      const auto d = static_cast<std::size_t>(l.donor);
      mass_change[d] -= dm;
      momentum_change[d] = momentum_change[d] - dp;
      if (l.receiver >= 0) {
        const auto r = static_cast<std::size_t>(l.receiver);
        mass_change[r] += dm;
        momentum_change[r] = momentum_change[r] + dp;
      }
    }
  }
}

// A node the step empties (M^+ <= 0, its elements' material gone, as a
// sliver of heavy material leaving for void) cannot hold the momentum left on
// it, M^- v^- + Delta P, which the mass fluxes carry at element velocities,
// not at the node's. That momentum goes to the nodes of its elements that
// keep mass, in proportion to their mass (one velocity increment for all),
// so that the step conserves momentum; if none keeps mass it is lost (the
// whole neighbourhood is void).
void give_away_emptied_momentum(const Mesh& mesh, std::span<const double> node_mass,
                                std::span<const double> mass_after, std::span<const Vec2> momentum_change,
                                std::span<const double> velocity, std::span<double> new_velocity) {
  std::vector<std::int64_t> receivers;
  for (std::int64_t x = 0; x < mesh.n_nodes(); ++x) {
    const auto i = static_cast<std::size_t>(x);
    if (mass_after[i] > 0.0) continue;
    const Vec2 left = node_mass[i] * Vec2{velocity[2 * i], velocity[2 * i + 1]} + momentum_change[i];
    if (left.x == 0.0 && left.y == 0.0) continue;
    receivers.clear();
    double mass = 0.0;
    for (const std::int64_t e : mesh.node_elements(x)) {
      for (int I = 0; I < mesh.element_size(e); ++I) {
        const std::int64_t y = mesh.global_node(e, I);
        if (mass_after[static_cast<std::size_t>(y)] <= 0.0) continue;
        if (std::find(receivers.begin(), receivers.end(), y) != receivers.end()) continue;
        receivers.push_back(y);
        mass += mass_after[static_cast<std::size_t>(y)];
      }
    }
    for (const std::int64_t y : receivers) {
      const auto j = static_cast<std::size_t>(y);
      new_velocity[2 * j] += left.x / mass;
      new_velocity[2 * j + 1] += left.y / mass;
    }
  }
}

}  // namespace

void remap_nodal_velocity(const Transport& transport, const MaterialTransport& materials,
                          std::span<const double> densities, std::span<const double> velocity,
                          std::span<double> new_velocity, std::span<double> new_node_masses) {
  const Mesh& mesh = transport.before();
  const auto n_el = static_cast<std::size_t>(mesh.n_elements());
  const auto n_np = static_cast<std::size_t>(mesh.n_nodes());
  const auto n_mat = static_cast<std::size_t>(materials.n_materials);
  const std::vector<std::array<double, 4>> ranges = neighbourhood_velocity_ranges(mesh, velocity);
  std::vector<double> shares;
  corner_shares(transport, shares);

  // Element masses m_e = sum_k rho_k f_k V_e and mass-averaged velocities
  // (the corner masses are shares of m_e, so the average is share-weighted).
  std::vector<double> element_mass(n_el);
  std::vector<Vec2> element_velocity(n_el);
  for (std::size_t e = 0; e < n_el; ++e) {
    double m = 0.0;
    for (std::size_t k = 0; k < n_mat; ++k) m += densities[e * n_mat + k] * materials.fractions_before[e * n_mat + k];
    element_mass[e] = m * transport.volumes_before()[e];
    Vec2 v;
    const auto ie = static_cast<std::int64_t>(e);
    for (int I = 0; I < mesh.element_size(ie); ++I) {
      const auto x = static_cast<std::size_t>(mesh.global_node(ie, I));
      v = v + shares[static_cast<std::size_t>(mesh.element_begin(ie) + I)] * Vec2{velocity[2 * x], velocity[2 * x + 1]};
    }
    element_velocity[e] = v;
  }

  // Element increments of mass and momentum from the material mass fluxes
  // (first order: donor densities; entering through the boundary: the
  // element's own state).
  std::vector<double> mass_change(n_el, 0.0);
  std::vector<Vec2> momentum_change(n_el);
  const std::span<const TransportRegion> regions = transport.regions();
  for (std::size_t j = 0; j < regions.size(); ++j) {
    if (regions[j].swept.volume == 0.0) continue;
    const std::int64_t donor = regions[j].donor();
    const std::int64_t receiver = regions[j].receiver();
    const auto source = static_cast<std::size_t>(donor >= 0 ? donor : receiver);
    double mass = 0.0;
    for (std::size_t k = 0; k < n_mat; ++k) {
      mass += materials.region_materials[j * n_mat + k].volume * densities[source * n_mat + k];
    }
    const Vec2 momentum = mass * element_velocity[source];
    if (donor >= 0) {
      mass_change[static_cast<std::size_t>(donor)] -= mass;
      momentum_change[static_cast<std::size_t>(donor)] = momentum_change[static_cast<std::size_t>(donor)] - momentum;
    }
    if (receiver >= 0) {
      mass_change[static_cast<std::size_t>(receiver)] += mass;
      momentum_change[static_cast<std::size_t>(receiver)] = momentum_change[static_cast<std::size_t>(receiver)] + momentum;
    }
  }

  add_through_corrections(transport, materials, densities, element_velocity, mass_change, momentum_change);

  // Node masses of x- and the node increments, shared like the masses.
  std::vector<double> node_mass(n_np, 0.0), node_mass_change(n_np, 0.0);
  std::vector<Vec2> node_momentum_change(n_np);
  for (std::size_t e = 0; e < n_el; ++e) {
    const auto ie = static_cast<std::int64_t>(e);
    for (int I = 0; I < mesh.element_size(ie); ++I) {
      const auto x = static_cast<std::size_t>(mesh.global_node(ie, I));
      const double w = shares[static_cast<std::size_t>(mesh.element_begin(ie) + I)];
      node_mass[x] += w * element_mass[e];
      node_mass_change[x] += w * mass_change[e];
      node_momentum_change[x] = node_momentum_change[x] + w * momentum_change[e];
    }
  }
  // v^+ = (M^- v^- + Delta P) / (M^- + Delta M), written as an increment so
  // that a step without fluxes returns v^- exactly.
  std::vector<double> mass_after(n_np);
  for (std::size_t x = 0; x < n_np; ++x) {
    mass_after[x] = node_mass[x] + node_mass_change[x];
    const Vec2 v{velocity[2 * x], velocity[2 * x + 1]};
    Vec2 v_new = v;  // no mass: keep the velocity
    if (mass_after[x] > 0.0) v_new = v + (1.0 / mass_after[x]) * (node_momentum_change[x] - node_mass_change[x] * v);
    new_velocity[2 * x] = v_new.x;
    new_velocity[2 * x + 1] = v_new.y;
  }
  give_away_emptied_momentum(mesh, node_mass, mass_after, node_momentum_change, velocity, new_velocity);
  bound_nodal_velocities(mesh, ranges, mass_after, new_velocity);
  if (!new_node_masses.empty()) {
    for (std::size_t x = 0; x < n_np; ++x) new_node_masses[x] = std::max(0.0, mass_after[x]);  // round-off below 0
  }
}

}  // namespace vof
