// Exact predicates by a floating-point filter backed by exact expansion
// arithmetic (Shewchuk 1997). Exact for all finite inputs whose products
// neither overflow nor underflow (|coordinate| roughly in [1e-140, 1e140]).
#include "geometry/predicates.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace vof {
namespace {

constexpr double unit_roundoff = std::numeric_limits<double>::epsilon() / 2.0;
// Error bound of the filtered sign of a difference of two rounded products of
// rounded differences (Shewchuk's ccwerrboundA).
constexpr double filter_error_bound = (3.0 + 16.0 * unit_roundoff) * unit_roundoff;

int sign(double v) { return (v > 0.0) - (v < 0.0); }

// x + y = a + b exactly (Knuth's TwoSum).
void two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  const double b_virtual = x - a;
  const double a_virtual = x - b_virtual;
  y = (a - a_virtual) + (b - b_virtual);
}

// Expansion: non-overlapping components in increasing magnitude; its sign is
// the sign of the largest non-zero component.
struct Expansion {
  static constexpr std::size_t capacity = 17;
  double component[capacity]{};
  std::size_t length = 0;

  // Grow-Expansion: adds b exactly.
  void add(double b) {
    double q = b;
    std::size_t kept = 0;
    for (std::size_t i = 0; i < length; ++i) {
      double h;
      two_sum(q, component[i], q, h);
      if (h != 0.0) component[kept++] = h;
    }
    component[kept++] = q;
    length = kept;
  }
  // Adds the exact product a * b as two components (FMA gives the error term).
  void add_product(double a, double b) {
    const double p = a * b;
    add(std::fma(a, b, -p));
    add(p);
  }
  int sign_of() const {
    for (std::size_t i = length; i-- > 0;) {
      if (component[i] != 0.0) return sign(component[i]);
    }
    return 0;
  }
};

// Exact sign of (u1 - u2)(v1 - v2) - (w1 - w2)(z1 - z2).
int sign_of_product_difference(double u1, double u2, double v1, double v2, double w1, double w2,
                               double z1, double z2) {
  const double left = (u1 - u2) * (v1 - v2);
  const double right = (w1 - w2) * (z1 - z2);
  const double det = left - right;
  // A rounded difference has the sign of the exact one, so the filter is only
  // needed when both products have the same sign.
  if ((left > 0.0 && right <= 0.0) || (left < 0.0 && right >= 0.0) || left == 0.0 ||
      right == 0.0) {
    return sign(det);
  }
  if (std::abs(det) >= filter_error_bound * (std::abs(left) + std::abs(right))) return sign(det);

  Expansion e;
  e.add_product(u1, v1);
  e.add_product(-u1, v2);
  e.add_product(-u2, v1);
  e.add_product(u2, v2);
  e.add_product(-w1, z1);
  e.add_product(w1, z2);
  e.add_product(w2, z1);
  e.add_product(-w2, z2);
  return e.sign_of();
}

}  // namespace

int orient2d(Vec2 a, Vec2 b, Vec2 c) {
  // det[a - c, b - c] = det[b - a, c - a]
  return sign_of_product_difference(a.x, c.x, b.y, c.y, a.y, c.y, b.x, c.x);
}

int dot_sign(Vec2 a, Vec2 b, Vec2 c) {
  // (b - a).(c - a) = (bx - ax)(cx - ax) - (ay - by)(cy - ay)
  return sign_of_product_difference(b.x, a.x, c.x, a.x, a.y, b.y, c.y, a.y);
}

int cross_sign(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1) {
  // (a1x - a0x)(b1y - b0y) - (a1y - a0y)(b1x - b0x)
  return sign_of_product_difference(a1.x, a0.x, b1.y, b0.y, a1.y, a0.y, b1.x, b0.x);
}

bool on_segment(Vec2 p, Vec2 a, Vec2 b) {
  if (orient2d(a, b, p) != 0) return false;
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

}  // namespace vof
