#include "remap/fraction_repair.hpp"

#include <algorithm>

namespace vof {
namespace {

// Moves `amount` (> 0) of material k between element e and its edge
// neighbours: taken from them (take = true) in proportion to weight(f), or
// given to them. Returns the amount that found a neighbour.
template <class Weight>
double exchange_with_neighbours(const Mesh& mesh, std::int64_t e, std::size_t k, std::size_t n_materials,
                                double amount, bool take, std::span<double> volumes, Weight&& weight) {
  double total = 0.0;
  for (int I = 0; I < mesh.element_size(e); ++I) {
    const std::int64_t f = mesh.adj(e, I);
    if (f >= 0) total += weight(f);
  }
  if (!(total > 0.0)) return 0.0;
  const double moved = std::min(amount, total);
  for (int I = 0; I < mesh.element_size(e); ++I) {
    const std::int64_t f = mesh.adj(e, I);
    if (f < 0) continue;
    const double part = moved * (weight(f) / total);
    volumes[static_cast<std::size_t>(f) * n_materials + k] += take ? -part : part;
  }
  return moved;
}

}  // namespace

double repair_fractions(const Mesh& mesh, std::span<const double> volumes_after, int n_materials,
                        std::span<const double> material_volumes, std::span<double> fractions,
                        std::span<double> unplaced) {
  const auto n_mat = static_cast<std::size_t>(n_materials);
  // The repaired volumes are built in `fractions`, then divided in place.
  std::copy(material_volumes.begin(), material_volumes.end(), fractions.begin());
  const std::span<double> volumes = fractions;
  double repaired = 0.0;
  for (std::int64_t e = 0; e < mesh.n_elements(); ++e) {
    const auto ue = static_cast<std::size_t>(e);
    for (std::size_t k = 0; k < n_mat; ++k) {
      double& v = volumes[ue * n_mat + k];
      if (v < 0.0) {
        const double deficit = -v;
        v = 0.0;
        repaired += exchange_with_neighbours(mesh, e, k, n_mat, deficit, true, volumes, [&](std::int64_t f) {
          return std::max(0.0, volumes[static_cast<std::size_t>(f) * n_mat + k]);
        });
      } else if (v > volumes_after[ue]) {
        const double excess = v - volumes_after[ue];
        v = volumes_after[ue];
        repaired += exchange_with_neighbours(mesh, e, k, n_mat, excess, false, volumes, [&](std::int64_t f) {
          return std::max(0.0, volumes_after[static_cast<std::size_t>(f)] -
                                   volumes[static_cast<std::size_t>(f) * n_mat + k]);
        });
      }
    }
  }
  for (std::size_t e = 0; e < volumes_after.size(); ++e) {
    double sum = 0.0;
    for (std::size_t k = 0; k < n_mat; ++k) {
      double& f = fractions[e * n_mat + k];
      f = std::clamp(f / volumes_after[e], 0.0, 1.0);
      sum += f;
    }
    if (sum > 0.0 && sum != 1.0) {  // (a division by 1 would change nothing)
      for (std::size_t k = 0; k < n_mat; ++k) fractions[e * n_mat + k] /= sum;
    }
  }
  std::fill(unplaced.begin(), unplaced.end(), 0.0);
  for (std::size_t e = 0; e < volumes_after.size(); ++e) {
    for (std::size_t k = 0; k < n_mat; ++k) {
      unplaced[k] += material_volumes[e * n_mat + k] - fractions[e * n_mat + k] * volumes_after[e];
    }
  }
  return repaired;
}

}  // namespace vof
