// Conservative repair of the round-off overshoot of the volume fractions
// after eq. (73): the material volumes the fluxes give may fall a few
// rounding errors below 0 or above V_e^+.
#pragma once

#include <span>

#include "topology/mesh.hpp"

namespace vof {

/// From the material volumes (n_el * n_materials, element-major, consumed
/// as scratch) computes fractions (same layout) in [0, 1] summing to 1 in
/// every element of positive volume. A negative material volume is set to 0
/// and the deficit taken from the edge neighbours holding that material, in
/// proportion to their holding; a material volume above V_e^+ is cut to
/// V_e^+ and the excess given to the edge neighbours, in proportion to their
/// room V_f^+ - (their volume of it). Then f_k = volume_k / V_e^+,
/// renormalised by their sum. Returns the total volume moved; unplaced[k]
/// (n_materials) receives what the repair could not place, the sum over the
/// elements of volume_k minus f_k V_e^+ (positive: volume lost, where the
/// neighbours had no room or none of the material to give, and by the
/// renormalisation), so that nothing is dropped unreported.
double repair_fractions(const Mesh& mesh, std::span<const double> volumes_after, int n_materials,
                        std::span<const double> material_volumes, std::span<double> fractions,
                        std::span<double> unplaced);

}  // namespace vof
