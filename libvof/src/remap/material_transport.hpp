// Material transport volumes and the volume fraction update of a remap step
// (Sect. 5.4, eq. (73), Alg. 6 lines 10-13): truncation volumes of every
// edge's swept region with the material regions (nested dissection on x-)
// of the elements it covers (corner_transport.hpp), bounded so that no material leaves a donor it is not in or in
// larger amount than the donor has (holding plus inflow), then eq. (73) and
// the repair of the
// round-off overshoot of f+ (fraction_repair.hpp).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "reconstruct/material_interfaces.hpp"
#include "remap/corner_transport.hpp"
#include "remap/swept_region.hpp"
#include "remap/transport.hpp"

namespace vof {

/// Results of transport_materials, kept for the field remaps, and the
/// scratch storage reused from call to call.
struct MaterialTransport {
  int n_materials = 0;  ///< 0 until transport_materials succeeded
  std::vector<double> fractions_before;  ///< n_el * n_materials, f^- (element-major)
  std::vector<double> fractions_after;   ///< n_el * n_materials, f^+ after the repair
  /// n_el * n_materials: f_k^- V^- - sum out + sum in (eq. (73) numerators),
  /// the material volumes the fluxes give, before the repair.
  std::vector<double> flux_volumes;
  /// n_regions * n_materials: volume (>= 0) and first moment of material k
  /// moved from the region's donor to its receiver (TransportRegion).
  std::vector<RegionMoments> region_materials;
  std::vector<double> boundary_volumes;  ///< n_materials: entering minus leaving
  /// Material passing through an element (flow_through.hpp): the entries
  /// e * n_materials + k, increasing, where more of k leaves e than e held
  /// on x- (leaving > f_k^- V_e^-, within what flows in), and per entry
  /// (n_el * n_materials) the part of the outflow beyond the holding,
  /// (leaving - f_k^- V_e^-) / leaving, 0 elsewhere.
  std::vector<std::int64_t> through_entries;
  std::vector<double> through_parts;
  double repaired_volume = 0.0;
  std::vector<double> unplaced_volumes;  ///< n_materials, what the repair could not place

  // Scratch, reused.
  MaterialInterfaces interfaces;
  CornerScratch corner;
  std::vector<Vec2> clip_buffer;
  std::vector<RegionMoments> slot_moments;
  std::vector<double> leaving;         ///< n_el * n_materials, volumes leaving the element
  std::vector<double> available;       ///< n_el * n_materials
  std::vector<double> holding_factor;  ///< n_el * n_materials
  std::vector<std::int64_t> overdrawn_donors;
  std::vector<std::int64_t> candidates;
  std::vector<unsigned char> overdrawn;  ///< n_el flags of the candidates
  std::vector<double> spare_share;     ///< n_el * n_materials

  /// f^- of material k in element e.
  double fraction_before(std::int64_t e, int k) const noexcept {
    return fractions_before[static_cast<std::size_t>(e * n_materials + k)];
  }
};

/// Alg. 6 for n_materials materials: reconstructs the interfaces of
/// `fractions` (on x-, validated there) and fills `out`. Throws vof::Error;
/// on failure `out` is left without results (n_materials = 0).
void transport_materials(const Transport& transport, int n_materials, std::span<const double> fractions,
                         InterfaceMethod method, std::span<const std::int32_t> material_order,
                         MaterialTransport& out);

}  // namespace vof
