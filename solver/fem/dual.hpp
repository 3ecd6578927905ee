// Forward-mode derivatives for the element kernel of the Lagrangian step:
// a value and its derivatives with respect to the element's nodal
// velocities (up to 8: 4 nodes x 2 components). The kinematics (Newmark
// positions, mid- and end-configuration quadrature, rate of deformation,
// spin, B-bar volume change) and the internal forces are written once, as
// templates on the number type, so that the residual (double) and the
// consistent Jacobian (Dual) come from the same code; the constitutive part
// enters through libmixture's tangents (chain rule in element_response.cpp).
#pragma once

#include <array>
#include <cmath>
#include <utility>

namespace mmale::fem {

inline constexpr int dual_size = 8;

struct Dual {
  double v = 0.0;
  std::array<double, dual_size> d{};

  Dual() = default;
  Dual(double value) : v(value) {}  // NOLINT: a constant has no derivatives
  /// The independent variable number `index` with the given value and
  /// derivative `slope` (d value / d v_index).
  static Dual variable(double value, int index, double slope) {
    Dual x(value);
    x.d[index] = slope;
    return x;
  }

  Dual& operator+=(const Dual& b) {
    v += b.v;
    for (int i = 0; i < dual_size; ++i) d[i] += b.d[i];
    return *this;
  }
  Dual& operator-=(const Dual& b) {
    v -= b.v;
    for (int i = 0; i < dual_size; ++i) d[i] -= b.d[i];
    return *this;
  }
  Dual& operator*=(const Dual& b) {
    for (int i = 0; i < dual_size; ++i) d[i] = d[i] * b.v + v * b.d[i];
    v *= b.v;
    return *this;
  }
  // Values are computed exactly as in double arithmetic (v / b.v, not
  // v * (1 / b.v)): the residual assembled with the Jacobian is the one
  // assembled alone.
  Dual& operator/=(const Dual& b) {
    v /= b.v;
    const double inv = 1.0 / b.v;
    for (int i = 0; i < dual_size; ++i) d[i] = (d[i] - v * b.d[i]) * inv;
    return *this;
  }
};

inline Dual operator+(Dual a, const Dual& b) { return a += b; }
inline Dual operator-(Dual a, const Dual& b) { return a -= b; }
inline Dual operator*(Dual a, const Dual& b) { return a *= b; }
inline Dual operator/(Dual a, const Dual& b) { return a /= b; }
inline Dual operator-(Dual a) {
  a.v = -a.v;
  for (double& x : a.d) x = -x;
  return a;
}
// Products with constants, without the zero derivatives of a converted constant.
inline Dual operator*(Dual a, double s) {
  a.v *= s;
  for (double& x : a.d) x *= s;
  return a;
}
inline Dual operator*(double s, Dual a) { return std::move(a) * s; }
inline Dual operator/(Dual a, double s) {
  a.v /= s;
  for (double& x : a.d) x /= s;
  return a;
}
inline Dual operator+(Dual a, double s) {
  a.v += s;
  return a;
}
inline Dual operator+(double s, Dual a) { return std::move(a) + s; }
inline Dual operator-(Dual a, double s) {
  a.v -= s;
  return a;
}
inline Dual operator-(double s, const Dual& a) { return -a + s; }
/// The reciprocal s / b, with derivative -s / b^2 db.
inline Dual operator/(double s, const Dual& b) {
  Dual r(s / b.v);
  const double slope = -r.v / b.v;
  for (int i = 0; i < dual_size; ++i) r.d[i] = slope * b.d[i];
  return r;
}

/// atan with its derivative 1 / (1 + x^2).
inline Dual atan(const Dual& x) {
  Dual r(std::atan(x.v));
  const double slope = 1.0 / (1.0 + x.v * x.v);
  for (int i = 0; i < dual_size; ++i) r.d[i] = slope * x.d[i];
  return r;
}

/// sqrt with its derivative 1 / (2 sqrt(x)).
inline Dual sqrt(const Dual& x) {
  Dual r(std::sqrt(x.v));
  const double slope = 0.5 / r.v;
  for (int i = 0; i < dual_size; ++i) r.d[i] = slope * x.d[i];
  return r;
}

/// The value of a number (comparisons and tests of the kernel look at values).
inline double value_of(double x) { return x; }
inline double value_of(const Dual& x) { return x.v; }

}  // namespace mmale::fem
