#include "reconstruct/youngs_cartesian.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace vof {

SideFractions side_fractions_alg5(double f, double rise, double run) {
  // The case conditions keep every side fraction in [0, 1] in exact
  // arithmetic; min/max only absorb the rounding of the square roots.
  // Alg. 5, lines 1-7: alpha < pi/4, with tan(alpha) = t <= 1.
  if (rise < run) {
    const double t = rise / run;
    if (f <= 0.5 * t) {  // Case I
      return {std::min(1.0, std::sqrt(2.0 * f / t)), std::sqrt(2.0 * f * t), 0.0, 0.0};
    }
    if (f <= 1.0 - 0.5 * t) return {1.0, f + 0.5 * t, 0.0, f - 0.5 * t};  // Case II
    const double g = 1.0 - f;  // Case IV (corrected: 1 - f, not f)
    return {1.0, 1.0, std::max(0.0, 1.0 - std::sqrt(2.0 * g / t)), 1.0 - std::sqrt(2.0 * g * t)};
  }
  // Alg. 5, lines 8-14: alpha >= pi/4, with cot(alpha) = c <= 1.
  const double c = run / rise;
  if (f <= 0.5 * c) {  // Case I
    return {std::sqrt(2.0 * f * c), std::min(1.0, std::sqrt(2.0 * f / c)), 0.0, 0.0};
  }
  if (f <= 1.0 - 0.5 * c) return {f + 0.5 * c, 1.0, f - 0.5 * c, 0.0};  // Case III
  const double g = 1.0 - f;  // Case IV
  return {1.0, 1.0, 1.0 - std::sqrt(2.0 * g * c), std::max(0.0, 1.0 - std::sqrt(2.0 * g / c))};
}

namespace {

// Value of element (i, j) or of the ghost standing in for it: eq. (63) with
// zero-gradient ghosts, i.e. the index clamped into the block.
double stencil_value(const CartesianBlock& block, std::span<const double> fractions, std::int64_t i,
                     std::int64_t j) {
  i = std::clamp<std::int64_t>(i, 0, block.nx - 1);
  j = std::clamp<std::int64_t>(j, 0, block.ny - 1);
  return fractions[static_cast<std::size_t>(i + block.nx * j)];
}

}  // namespace

Vec2 youngs_stencil(const CartesianBlock& block, std::span<const double> fractions, std::int64_t i,
                    std::int64_t j) {
  auto v = [&](int di, int dj) { return stencil_value(block, fractions, i + di, j + dj); };
  // Eq. (63) times dx (resp. dy), in the compass notation of Fig. 4, summed
  // as differences across the element so that equal values cancel exactly:
  // m_x dx = (f_NE - f_NW) + 2 (f_E - f_W) + (f_SE - f_SW), likewise m_y dy.
  const double mx = (v(1, 1) - v(-1, 1)) + 2.0 * (v(1, 0) - v(-1, 0)) + (v(1, -1) - v(-1, -1));
  const double my = (v(1, 1) - v(1, -1)) + 2.0 * (v(0, 1) - v(0, -1)) + (v(-1, 1) - v(-1, -1));
  return {mx, my};
}

YoungsInterface youngs_cartesian_element(const CartesianBlock& block, std::span<const double> fractions,
                                         std::int64_t i, std::int64_t j) {
  const double f = fractions[static_cast<std::size_t>(i + block.nx * j)];
  const Vec2 lower_left{block.origin.x + static_cast<double>(i) * block.dx,
                        block.origin.y + static_cast<double>(j) * block.dy};
  if (f == 0.0 || f == 1.0) return {{0.0, 0.0}, 0.0, lower_left, lower_left, {f, f, f, f}};

  // Work in the unit element (x - x_i) / dx, (y - y_j) / dy, where Alg. 5
  // holds as printed: the gradient there is m_unit = (m_x dx, m_y dy), the
  // plain stencil sums, and tan(alpha) of eq. (64) carries the factor dx/dy
  // of the paper's remark. Side fractions are ratios along the edges and so
  // are the same in the unit and the true element.
  Vec2 m_unit = youngs_stencil(block, fractions, i, j);
  if (m_unit.x == 0.0 && m_unit.y == 0.0) m_unit = {0.0, -1.0};  // no gradient: material below

  // Reflect the 3 x 3 block about the element's midlines into the canonical
  // orientation of Fig. 5 (m_unit.x >= 0, m_unit.y <= 0: material in the
  // bottom-right corner, 0 <= alpha <= pi/2). Reflections suffice: the
  // quarter turns of the square combine a reflection with the diagonal
  // swap alpha -> pi/2 - alpha, which Alg. 5 treats by its own two branches.
  const bool flip_x = m_unit.x < 0.0;
  const bool flip_y = m_unit.y > 0.0;
  const SideFractions c = side_fractions_alg5(f, std::abs(m_unit.x), std::abs(m_unit.y));

  // Ends of the interface in the canonical unit square (Fig. 5): it leaves
  // the left edge if f_l > 0, else the bottom edge; it reaches the top edge if
  // f_t > 0, else the right edge. The material lies to the right of a -> b.
  Vec2 a = c.left > 0.0 ? Vec2{0.0, c.left} : Vec2{1.0 - c.bottom, 0.0};
  Vec2 b = c.top > 0.0 ? Vec2{1.0 - c.top, 1.0} : Vec2{1.0, c.right};

  // Back to the true orientation; one reflection reverses the segment.
  SideFractions side = c;
  if (flip_x) {
    std::swap(side.left, side.right);
    a.x = 1.0 - a.x;
    b.x = 1.0 - b.x;
  }
  if (flip_y) {
    std::swap(side.bottom, side.top);
    a.y = 1.0 - a.y;
    b.y = 1.0 - b.y;
  }
  if (flip_x != flip_y) std::swap(a, b);
  const Vec2 p0{lower_left.x + a.x * block.dx, lower_left.y + a.y * block.dy};
  const Vec2 p1{lower_left.x + b.x * block.dx, lower_left.y + b.y * block.dy};

  // n = -m / |m| with the true gradient m = (m_unit.x / dx, m_unit.y / dy).
  const Vec2 m{m_unit.x / block.dx, m_unit.y / block.dy};
  const double norm = std::hypot(m.x, m.y);
  const Vec2 n{-m.x / norm, -m.y / norm};
  const double d = 0.5 * (dot(n, p0) + dot(n, p1));
  return {n, d, p0, p1, side};
}

}  // namespace vof
