// Youngs' method exactly as in Sect. 5.3 on a Cartesian block of nx x ny
// rectangles: the gradient stencil (63), the angle alpha of eq. (64) in the
// reflected 3 x 3 block, the case logic of Fig. 5 and the side fractions of
// Alg. 5 (with the corrected Case IV).
#pragma once

#include <cstdint>
#include <span>

#include "geometry/vec2.hpp"

namespace vof {

/// Fractions of the edges of an element lying in the material, Fig. 4.
struct SideFractions {
  double bottom = 0.0;  ///< f_b
  double right = 0.0;   ///< f_r
  double top = 0.0;     ///< f_t
  double left = 0.0;    ///< f_l
};

/// Alg. 5 on the unit square in the canonical orientation of Fig. 5: the
/// material occupies the bottom-right corner and the interface rises at the
/// angle alpha, tan(alpha) = rise / run with rise, run >= 0 and not both zero
/// (0 <= alpha <= pi/2 of eq. (64); no trigonometric function is evaluated).
/// The material part of the bottom and top edges is their right end, that of
/// the left and right edges their lower end. Requires 0 < f < 1.
SideFractions side_fractions_alg5(double f, double rise, double run);

/// A Cartesian block: element (i, j) is [x0 + i dx, x0 + (i+1) dx] x
/// [y0 + j dy, y0 + (j+1) dy], stored at i + nx j.
struct CartesianBlock {
  std::int64_t nx = 0;
  std::int64_t ny = 0;
  double dx = 0.0;
  double dy = 0.0;
  Vec2 origin;
};

/// The reconstructed interface of one element.
struct YoungsInterface {
  Vec2 normal;               ///< n = -m / |m|, out of the material
  double line_constant = 0;  ///< d of eq. (62): the material is n . x <= d
  Vec2 p0, p1;               ///< the segment; the material lies to its right
  SideFractions side;        ///< f_b, f_r, f_t, f_l of the true orientation
};

/// Raw stencil sums of eq. (63) times (dx, dy), i.e. the gradient m scaled to
/// the unit element, for element (i, j). Missing neighbours are ghosts that
/// take the value of the real element they mirror across the block boundary
/// (zero gradient): the neighbour index is clamped into the block, so a ghost
/// in a stencil corner next to an edge takes the value of the edge neighbour
/// it faces, and the diagonal ghost beyond a block corner takes the value of
/// the element itself (mirrored across both boundaries).
Vec2 youngs_stencil(const CartesianBlock& block, std::span<const double> fractions,
                    std::int64_t i, std::int64_t j);

/// Youngs' method for element (i, j); fractions must be valid (in [0, 1]).
YoungsInterface youngs_cartesian_element(const CartesianBlock& block,
                                         std::span<const double> fractions,
                                         std::int64_t i, std::int64_t j);

}  // namespace vof
