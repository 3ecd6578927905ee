#include "remap/nodal_velocity_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vof {
namespace {

// A velocity this far beyond its range, relative to the range's magnitude,
// is round-off of the momentum sums (a uniform velocity is not clipped).
constexpr double round_off_margin = 64.0 * std::numeric_limits<double>::epsilon();

// The component v clipped to [lo, hi] unless it is within the margin.
double clipped(double v, double lo, double hi) {
  const double margin = round_off_margin * std::max(std::abs(lo), std::abs(hi));
  if (v < lo - margin) return lo;
  if (v > hi + margin) return hi;
  return v;
}

}  // namespace

std::vector<std::array<double, 4>> neighbourhood_velocity_ranges(const Mesh& mesh, std::span<const double> velocity) {
  std::vector<std::array<double, 4>> ranges(static_cast<std::size_t>(mesh.n_nodes()));
  for (std::int64_t x = 0; x < mesh.n_nodes(); ++x) {
    const auto i = static_cast<std::size_t>(x);
    std::array<double, 4> r{velocity[2 * i], velocity[2 * i], velocity[2 * i + 1], velocity[2 * i + 1]};
    for (const std::int64_t e : mesh.node_elements(x)) {
      for (int I = 0; I < mesh.element_size(e); ++I) {
        const auto y = static_cast<std::size_t>(mesh.global_node(e, I));
        r[0] = std::min(r[0], velocity[2 * y]);
        r[1] = std::max(r[1], velocity[2 * y]);
        r[2] = std::min(r[2], velocity[2 * y + 1]);
        r[3] = std::max(r[3], velocity[2 * y + 1]);
      }
    }
    ranges[i] = r;
  }
  return ranges;
}

namespace {

// Moves the momentum `excess` (of one component c, clipped off node x) to
// the receivers, each up to the room its own range leaves it, m (hi - v)
// for an excess > 0, m (v - lo) for one < 0, in proportion to that room;
// returns what they could not take.
double hand_out(std::span<const std::int64_t> receivers, std::span<const std::array<double, 4>> ranges,
                std::span<const double> node_mass, std::span<double> velocity, int c, double excess) {
  double room = 0.0;
  const auto room_of = [&](std::int64_t y) {
    const auto j = static_cast<std::size_t>(y);
    const double v = velocity[2 * j + static_cast<std::size_t>(c)];
    const double r = excess > 0.0 ? ranges[j][2 * c + 1] - v : v - ranges[j][2 * c];
    return node_mass[j] * std::max(0.0, r);
  };
  for (const std::int64_t y : receivers) room += room_of(y);
  if (room <= 0.0) return excess;
  const double share = std::min(1.0, std::abs(excess) / room);  // of each receiver's room
  for (const std::int64_t y : receivers) {
    const auto j = static_cast<std::size_t>(y);
    const double dv = std::copysign(share * room_of(y), excess) / node_mass[j];
    velocity[2 * j + static_cast<std::size_t>(c)] += dv;
  }
  return excess - std::copysign(share * room, excess);
}

// Moves the momentum `excess` of component c to the receivers as one
// velocity increment of their total mass.
void spread(std::span<const std::int64_t> receivers, std::span<const double> node_mass, std::span<double> velocity,
            int c, double excess) {
  double mass = 0.0;
  for (const std::int64_t y : receivers) mass += node_mass[static_cast<std::size_t>(y)];
  for (const std::int64_t y : receivers)
    velocity[2 * static_cast<std::size_t>(y) + static_cast<std::size_t>(c)] += excess / mass;
}

}  // namespace

void bound_nodal_velocities(const Mesh& mesh, std::span<const std::array<double, 4>> ranges,
                            std::span<const double> node_mass, std::span<double> velocity) {
  std::vector<std::int64_t> receivers;
  for (std::int64_t x = 0; x < mesh.n_nodes(); ++x) {
    const auto i = static_cast<std::size_t>(x);
    if (node_mass[i] <= 0.0) continue;
    const std::array<double, 4>& r = ranges[i];
    const std::array<double, 2> bounded{clipped(velocity[2 * i], r[0], r[1]), clipped(velocity[2 * i + 1], r[2], r[3])};
    if (bounded[0] == velocity[2 * i] && bounded[1] == velocity[2 * i + 1]) continue;
    receivers.clear();
    for (const std::int64_t e : mesh.node_elements(x)) {
      for (int I = 0; I < mesh.element_size(e); ++I) {
        const std::int64_t y = mesh.global_node(e, I);
        if (y == x || node_mass[static_cast<std::size_t>(y)] <= 0.0) continue;
        if (std::find(receivers.begin(), receivers.end(), y) != receivers.end()) continue;
        receivers.push_back(y);
      }
    }
    if (receivers.empty()) continue;  // nowhere to put the momentum: the node keeps it
    for (int c = 0; c < 2; ++c) {
      double& v = velocity[2 * i + static_cast<std::size_t>(c)];
      if (bounded[static_cast<std::size_t>(c)] == v) continue;
      // The momentum clipped off, M (v - v_bounded): first within the
      // receivers' room, the rest as one velocity increment of their mass.
      const double left = hand_out(receivers, ranges, node_mass, velocity, c,
                                   node_mass[i] * (v - bounded[static_cast<std::size_t>(c)]));
      v = bounded[static_cast<std::size_t>(c)];
      if (left != 0.0) spread(receivers, node_mass, velocity, c, left);
    }
  }
}

}  // namespace vof
