#include "remap/material_transport.hpp"

#include "remap/corner_transport.hpp"
#include "remap/flow_through.hpp"
#include "remap/fraction_repair.hpp"
#include "remap/truncation_volume.hpp"

namespace vof {
namespace {

RegionMoments scaled(RegionMoments r, double s) { return {s * r.volume, s * r.first_moment}; }

// Bounds the material shares of one region to [0, Delta V] and rescales
// them to sum to Delta V (consistency F^{f=1} = F^V, eq. (71)). The shares
// come from signed triangles and may leave that range where the two
// triangles of a non-convex quadrilateral have opposite signs, or where the
// extended interface of a sliver cuts far outside the donor; if no share is
// positive, the donor's fractions split the volume.
void bound_region_shares(std::span<RegionMoments> shares, RegionMoments region, const double* donor_fractions) {
  double sum = 0.0;
  for (RegionMoments& share : shares) {
    if (share.volume <= 0.0) {
      share = {};
    } else if (share.volume > region.volume) {
      share = scaled(share, region.volume / share.volume);
    }
    sum += share.volume;
  }
  if (sum == region.volume) return;
  if (sum > 0.0) {
    for (RegionMoments& share : shares) share = scaled(share, region.volume / sum);
    return;
  }
  for (std::size_t k = 0; k < shares.size(); ++k) shares[k] = scaled(region, donor_fractions[k]);
}

// Whether every element of the neighbourhood holds one and the same
// material (returned in `material`): the region is then all of it.
bool uniform_neighbourhood(const MaterialInterfaces& interfaces, std::span<const std::int64_t> elements, int& material) {
  material = interfaces.material(elements[0], 0);
  for (const std::int64_t e : elements) {
    if (interfaces.cuts(e) != 0 || interfaces.material(e, 0) != material) return false;
  }
  return true;
}

// The shares of a region inside the convex donor: its half-planes are its
// material regions there (truncation volumes, Alg. 6 line 10), the last
// material taking the remainder (eq. (71) consistency). `region` is oriented
// as leaving the donor, `sign` the orientation of `swept`.
void donor_truncation_shares(const SweptRegion& swept, RegionMoments region, double sign, std::int64_t donor,
                             MaterialTransport& out, std::span<RegionMoments> shares) {
  const MaterialInterfaces& interfaces = out.interfaces;
  const int cuts = interfaces.cuts(donor);
  if (cuts == 0) {
    shares[static_cast<std::size_t>(interfaces.material(donor, 0))] = region;
    return;
  }
  const std::span<RegionMoments> slots(out.slot_moments.data(), static_cast<std::size_t>(cuts));
  for (RegionMoments& slot : slots) slot = {};
  add_truncation_volumes(swept, interfaces, donor, slots, out.clip_buffer);
  for (int s = 0; s < cuts; ++s) {
    const RegionMoments& slot = slots[static_cast<std::size_t>(s)];
    const RegionMoments share{sign * slot.volume, sign * (slot.first_moment + slot.volume * swept.origin)};
    shares[static_cast<std::size_t>(interfaces.material(donor, s))] = share;
    region = {region.volume - share.volume, region.first_moment - share.first_moment};
  }
  shares[static_cast<std::size_t>(interfaces.material(donor, cuts))] = region;
}

// The material shares of region j (volumes moved from donor to receiver, and
// their first moments): truncation volumes (Alg. 6 line 10) with the
// material regions of the elements the region covers on x- and of their
// boundary ghosts (corner_transport.hpp): volume entering through the domain
// boundary carries the state of the boundary elements next to it, their
// interfaces extended (the zero-gradient ghost). Two shortcuts give the same
// result: a neighbourhood of one material, and a region inside the convex
// donor (donor_truncation_shares).
void region_material_shares(const Transport& transport, std::size_t j, std::span<const double> fractions,
                            MaterialTransport& out, std::span<RegionMoments> shares) {
  const TransportRegion& transported = transport.regions()[j];
  const auto n_materials = static_cast<std::size_t>(out.interfaces.n_materials);
  const double sign = transported.swept.volume > 0.0 ? 1.0 : -1.0;
  const RegionMoments region = scaled(transported.swept, sign);  // oriented as leaving the donor
  const std::int64_t donor = transported.donor() >= 0 ? transported.donor() : transported.receiver();
  const Mesh& mesh = transport.before();
  const std::int64_t a = mesh.global_node(transported.element, transported.local);
  const std::int64_t b = mesh.global_node(transported.element, mesh.next(transported.element, transported.local));
  std::vector<std::int64_t>& neighbourhood = out.corner.neighbourhood;
  edge_neighbourhood(mesh, a, b, neighbourhood);
  int material = 0;
  if (uniform_neighbourhood(out.interfaces, neighbourhood, material)) {
    shares[static_cast<std::size_t>(material)] = region;
    return;
  }
  const SweptRegion swept = transport.geometry(j);
  if (transported.donor() >= 0 && region_in_convex_element(swept, mesh, donor, out.corner)) {
    donor_truncation_shares(swept, region, sign, donor, out, shares);
  } else {
    add_corner_material_moments(swept, mesh, out.interfaces, neighbourhood, donor, shares, out.corner);
    for (RegionMoments& share : shares) {
      share = {sign * share.volume, sign * (share.first_moment + share.volume * swept.origin)};
    }
  }
  bound_region_shares(shares, region, &fractions[static_cast<std::size_t>(donor) * n_materials]);
}

// The sums over the regions (Alg. 6 lines 11-12, each region once): per
// element and material what leaves it and what it has in the step
// (available = f_k^- V_e^- + what enters), and the boundary exchange. The
// eq. (73) numerator is then available - leaving. start_material_flows sets
// the holdings, add_region_flows adds region j as soon as its shares are
// known (while they are in cache).
void start_material_flows(const Transport& transport, std::span<const double> fractions, MaterialTransport& out) {
  const auto n_materials = static_cast<std::size_t>(out.interfaces.n_materials);
  const auto n_el = transport.volumes_before().size();
  out.available.resize(n_el * n_materials);
  for (std::size_t e = 0; e < n_el; ++e) {
    const double volume = transport.volumes_before()[e];
    for (std::size_t k = 0; k < n_materials; ++k) {
      out.available[e * n_materials + k] = fractions[e * n_materials + k] * volume;
    }
  }
  out.leaving.assign(n_el * n_materials, 0.0);
  out.boundary_volumes.assign(n_materials, 0.0);
}

void add_region_flows(const TransportRegion& region, std::span<const RegionMoments> shares, MaterialTransport& out) {
  const std::size_t n_materials = shares.size();
  const std::int64_t donor = region.donor();
  const std::int64_t receiver = region.receiver();
  double* leaving = donor >= 0 ? &out.leaving[static_cast<std::size_t>(donor) * n_materials] : nullptr;
  double* available = receiver >= 0 ? &out.available[static_cast<std::size_t>(receiver) * n_materials] : nullptr;
  for (std::size_t k = 0; k < n_materials; ++k) {
    const double volume = shares[k].volume;
    if (leaving != nullptr) {
      leaving[k] += volume;
    } else {
      out.boundary_volumes[k] += volume;
    }
    if (available != nullptr) {
      available[k] += volume;
    } else {
      out.boundary_volumes[k] -= volume;
    }
  }
}

// No material may leave a donor in larger amount than the donor has of it
// in the step: what it holds on x- (f_k^- V_e^-) plus what enters it (the
// bound that keeps f_k^+ >= 0 by eq. (73); the holding alone would be too
// strict where the same material passes through the element, as in a
// translation). The regions are processed independently, so the bound is
// applied afterwards, to the sums over the donor's regions: a material drawn
// beyond what it has gets its shares scaled down on every region leaving the
// donor, and the volume removed on each region is given to the donor's
// other materials in proportion to what they have to spare. That suffices,
// since the total leaving a donor is at most Co_e V_e^- <= V_e^-. Scaling a
// share down lowers the inflow of its receiver, which is then checked again:
// passes over the affected elements until none is overdrawn (the donors of a
// pass are found from the sums at its start, so the result does not depend
// on the order of the elements; what remains after max_limiting_passes is
// left to the repair).
constexpr int max_limiting_passes = 32;

// One region leaving an overdrawn donor: its overdrawn materials scaled by
// their holding factors, the volume removed given to the donor's other
// materials by their spare shares; the sums follow, and a receiver whose
// inflow fell becomes a candidate of the next pass.
void rescale_region(const TransportRegion& region, std::size_t j, MaterialTransport& out) {
  const auto n_materials = static_cast<std::size_t>(out.interfaces.n_materials);
  const auto d = static_cast<std::size_t>(region.donor());
  const double* factor = &out.holding_factor[d * n_materials];
  const double* share = &out.spare_share[d * n_materials];
  RegionMoments* shares = &out.region_materials[j * n_materials];
  double removed = 0.0;
  for (std::size_t k = 0; k < n_materials; ++k) {
    if (factor[k] == 1.0) continue;
    removed += (1.0 - factor[k]) * shares[k].volume;
  }
  if (removed == 0.0) return;
  const Vec2 centroid = (1.0 / region.swept.volume) * region.swept.first_moment;
  const std::int64_t receiver = region.receiver();
  for (std::size_t k = 0; k < n_materials; ++k) {
    const RegionMoments old = shares[k];
    if (factor[k] != 1.0) {
      shares[k] = scaled(old, factor[k]);
    } else if (share[k] != 0.0) {
      const double added = removed * share[k];
      shares[k] = {old.volume + added, old.first_moment + added * centroid};
    }
    const double change = shares[k].volume - old.volume;
    out.leaving[d * n_materials + k] += change;
    if (receiver < 0) {
      out.boundary_volumes[k] -= change;
    } else {
      out.available[static_cast<std::size_t>(receiver) * n_materials + k] += change;
      if (change < 0.0 && out.overdrawn[static_cast<std::size_t>(receiver)] == 0) {
        out.overdrawn[static_cast<std::size_t>(receiver)] = 1;  // flags the next candidates
        out.candidates.push_back(receiver);
      }
    }
  }
}

void limit_to_available(const Transport& transport, MaterialTransport& out) {
  const auto n_materials = static_cast<std::size_t>(out.interfaces.n_materials);
  const std::span<const TransportRegion> regions = transport.regions();
  const auto n_el = transport.volumes_before().size();
  const Mesh& mesh = transport.before();
  out.overdrawn.assign(n_el, 0);
  out.holding_factor.resize(n_el * n_materials);
  out.spare_share.resize(n_el * n_materials);
  for (int pass = 0; pass < max_limiting_passes; ++pass) {
    // Overdrawn donors among the candidates (pass 0: every element).
    out.overdrawn_donors.clear();
    const std::size_t n_candidates = pass == 0 ? n_el : out.candidates.size();
    for (std::size_t i = 0; i < n_candidates; ++i) {
      const auto e = pass == 0 ? i : static_cast<std::size_t>(out.candidates[i]);
      out.overdrawn[e] = 0;
      double excess = 0.0, spare = 0.0;
      for (std::size_t k = 0; k < n_materials; ++k) {
        const double available = out.available[e * n_materials + k];
        const double drawn = out.leaving[e * n_materials + k];
        if (drawn > available) {
          excess += drawn - available;
        } else {
          spare += available - drawn;
        }
      }
      if (!(excess > 0.0 && spare > 0.0)) continue;  // none, or round-off with nothing to spare
      out.overdrawn_donors.push_back(static_cast<std::int64_t>(e));
      for (std::size_t k = 0; k < n_materials; ++k) {
        const double available = std::max(0.0, out.available[e * n_materials + k]);
        const double drawn = out.leaving[e * n_materials + k];
        const bool overdrawn = drawn > available;
        out.holding_factor[e * n_materials + k] = overdrawn ? available / drawn : 1.0;
        out.spare_share[e * n_materials + k] = overdrawn ? 0.0 : (available - drawn) / spare;
      }
    }
    if (out.overdrawn_donors.empty()) return;
    // Rescale their shares (on the regions of their edges that leave them);
    // the receivers become the next candidates.
    out.candidates.clear();
    for (const std::int64_t donor : out.overdrawn_donors) {
      for (std::int64_t edge = mesh.element_begin(donor); edge < mesh.element_begin(donor + 1); ++edge) {
        const Transport::RegionRange range = transport.edge_regions(edge);
        for (std::size_t j = range.first; j < range.first + range.count; ++j) {
          if (regions[j].donor() == donor) rescale_region(regions[j], j, out);
        }
      }
    }
  }
}

}  // namespace

void transport_materials(const Transport& transport, int n_materials, std::span<const double> fractions,
                         InterfaceMethod method, std::span<const std::int32_t> material_order,
                         MaterialTransport& out) {
  out.n_materials = 0;
  reconstruct_material_interfaces(transport.before(), n_materials, fractions, method, material_order,
                                  out.interfaces);
  const auto n_mat = static_cast<std::size_t>(n_materials);
  const std::span<const TransportRegion> regions = transport.regions();
  out.region_materials.resize(regions.size() * n_mat);
  out.clip_buffer.resize(n_mat > 16 ? 2 * (4 + n_mat) : 0);
  out.slot_moments.resize(n_mat);
  start_material_flows(transport, fractions, out);
  for (std::size_t j = 0; j < regions.size(); ++j) {
    const std::span<RegionMoments> shares(&out.region_materials[j * n_mat], n_mat);
    for (RegionMoments& share : shares) share = {};
    if (regions[j].swept.volume == 0.0) continue;
    region_material_shares(transport, j, fractions, out, shares);
    add_region_flows(regions[j], shares, out);
  }
  limit_to_available(transport, out);
  // Eq. (73) numerators f_k^- V_e^- - sum_I Delta V^f_{e,I}.
  out.flux_volumes.resize(out.available.size());
  // Material passing through (flow_through.hpp); through_parts is kept
  // zero but for the entries listed, so only the last call's are reset.
  for (const std::int64_t i : out.through_entries) out.through_parts[static_cast<std::size_t>(i)] = 0.0;
  out.through_entries.clear();
  out.through_parts.resize(out.available.size());
  for (std::size_t e = 0, i = 0; e < transport.volumes_before().size(); ++e) {
    for (std::size_t k = 0; k < n_mat; ++k, ++i) {
      out.flux_volumes[i] = out.available[i] - out.leaving[i];
      const double holding = fractions[i] * transport.volumes_before()[e];
      if (out.leaving[i] > holding) {
        out.through_entries.push_back(static_cast<std::int64_t>(i));
        out.through_parts[i] = through_part(out.leaving[i], holding);
      }
    }
  }
  out.fractions_after.resize(out.flux_volumes.size());
  out.unplaced_volumes.resize(n_mat);
  out.repaired_volume = repair_fractions(transport.after(), transport.volumes_after(), n_materials,
                                         out.flux_volumes, out.fractions_after, out.unplaced_volumes);
  out.fractions_before.assign(fractions.begin(), fractions.end());
  out.n_materials = n_materials;
}

}  // namespace vof
