// With D(p) = orient2d(b0, b1, p) and C(p) = orient2d(c0, c1, p), both affine
// in p, the crossing is X = a0 + t (a1 - a0) with t = D0 / (D0 - D1), so
//   C(X) = (D0 C1 - D1 C0) / (D0 - D1),
// a ratio of polynomials of degree 4 and 2 in the coordinates. Both are
// evaluated exactly as floating-point expansions (Shewchuk 1997: sums of
// non-overlapping doubles), which is slow but needed only to confirm that
// two crossings whose rounded coordinates nearly agree are the same point.
#include "geometry/boolean/exact_crossing.hpp"

#include <cmath>
#include <vector>

namespace vof::boolean {
namespace {

// Non-overlapping components in increasing magnitude, zeros eliminated.
using Expansion = std::vector<double>;

// s + e = a + b exactly (Knuth's TwoSum).
void two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  const double b_virtual = s - a;
  const double a_virtual = s - b_virtual;
  e = (a - a_virtual) + (b - b_virtual);
}

// Grow-Expansion: e += b exactly.
void add(Expansion& e, double b) {
  double q = b;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < e.size(); ++i) {
    double h;
    two_sum(q, e[i], q, h);
    if (h != 0.0) e[kept++] = h;
  }
  e.resize(kept);
  if (q != 0.0) e.push_back(q);
}

// e += a * b exactly (the FMA yields the rounding error of the product).
void add_product(Expansion& e, double a, double b) {
  const double p = a * b;
  add(e, std::fma(a, b, -p));
  add(e, p);
}

Expansion product(const Expansion& e, const Expansion& f) {
  Expansion result;
  for (const double x : e) {
    for (const double y : f) add_product(result, x, y);
  }
  return result;
}

Expansion difference(const Expansion& e, const Expansion& f) {
  Expansion result = e;
  for (const double y : f) add(result, -y);
  return result;
}

int sign(const Expansion& e) {
  if (e.empty()) return 0;
  return e.back() > 0.0 ? 1 : -1;
}

// cross(a1 - a0, b1 - b0), expanded into eight exact products.
Expansion cross_exact(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1) {
  Expansion e;
  add_product(e, a1.x, b1.y);
  add_product(e, -a1.x, b0.y);
  add_product(e, -a0.x, b1.y);
  add_product(e, a0.x, b0.y);
  add_product(e, -a1.y, b1.x);
  add_product(e, a1.y, b0.x);
  add_product(e, a0.y, b1.x);
  add_product(e, -a0.y, b0.x);
  return e;
}

}  // namespace

// The value of an expansion, rounded (summed from the smallest component).
double approximate(const Expansion& e) {
  double sum = 0.0;
  for (const double x : e) sum += x;
  return sum;
}

double crossing_parameter(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1) {
  // t = cross(b0 - a0, b1 - b0) / cross(a1 - a0, b1 - b0)
  return approximate(cross_exact(a0, b0, a0, b1)) / approximate(cross_exact(a0, a1, b0, b1));
}

int orient2d_of_crossing(Vec2 c0, Vec2 c1, Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1) {
  // orient2d(p, q, r) = cross(q - p, r - p)
  const Expansion d0 = cross_exact(b0, b1, b0, a0);
  const Expansion d1 = cross_exact(b0, b1, b0, a1);
  const Expansion e0 = cross_exact(c0, c1, c0, a0);
  const Expansion e1 = cross_exact(c0, c1, c0, a1);
  const int numerator = sign(difference(product(d0, e1), product(d1, e0)));
  const int denominator = sign(difference(d0, d1));
  return numerator * denominator;
}

}  // namespace vof::boolean
