// Interface positioning, Sect. 5.3: the line constant d of n.x - d = 0,
// eq. (62), whose material side matches the volume fraction. Every computed
// d is checked by recomputing the truncated area independently with
// clip_halfplane_area.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "geometry/halfplane_clip.hpp"
#include "geometry/polygon_area.hpp"
#include "reconstruct/line_constant.hpp"
#include "random_polygons.hpp"
#include "vof/vof.h"

using vof::Vec2;
using vof::test::random_convex;
using vof::test::random_star;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();
const std::vector<Vec2> unit_square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};

// |area(P ∩ {n.x <= d}) - f area(P)| / area(P).
double relative_volume_error(const std::vector<Vec2>& p, Vec2 n, double f, double d) {
  const double area = vof::signed_area(p);
  return std::abs(vof::clip_halfplane_area(p, n, d) - f * area) / area;
}

double diameter(const std::vector<Vec2>& p) {
  double diam = 0.0;
  for (const Vec2& a : p)
    for (const Vec2& b : p) diam = std::max(diam, std::hypot(a.x - b.x, a.y - b.y));
  return diam;
}

std::vector<Vec2> random_triangle(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (;;) {
    std::vector<Vec2> p{{u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}};
    if (vof::signed_area(p) < 0) std::swap(p[1], p[2]);
    if (vof::signed_area(p) > 0.05) return p;
  }
}

// The unit square with every corner moved by up to 0.3 (convex or not).
std::vector<Vec2> random_distorted_quad(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  std::vector<Vec2> p = unit_square;
  for (Vec2& v : p) v = v + Vec2{u(rng), u(rng)};
  return p;
}

// A normal of random direction and a length between 1e-3 and 1e3.
Vec2 random_normal(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> angle(0, 2 * std::numbers::pi), decade(-3.0, 3.0);
  const double t = angle(rng), length = std::pow(10.0, decade(rng));
  return {length * std::cos(t), length * std::sin(t)};
}

const double special_fractions[] = {0.0, 1e-16, 1e-15, 1.0 - 1e-15, 1.0};

template <class Generator>
double worst_error_over_random_cases(const char* label, Generator&& polygon_of, int cases) {
  std::mt19937_64 rng(2015);
  std::uniform_real_distribution<double> fraction(0.0, 1.0);
  double worst = 0.0;
  for (int k = 0; k < cases; ++k) {
    const std::vector<Vec2> p = polygon_of(rng, k);
    const Vec2 n = random_normal(rng);
    std::vector<double> fs(std::begin(special_fractions), std::end(special_fractions));
    for (int j = 0; j < 4; ++j) fs.push_back(fraction(rng));
    for (double f : fs) {
      const double d = vof::line_constant(p, n, f);
      const double err = relative_volume_error(p, n, f, d);
      worst = std::max(worst, err);
      EXPECT_LE(err, 1e-14) << label << " case " << k << " f=" << f;
    }
  }
  std::printf("[ worst    ] %s: relative volume error %.3g over %d polygons\n", label, worst, cases);
  return worst;
}

}  // namespace

TEST(LineConstant, UnitSquareWithAxisNormalGivesTheFraction) {
  for (double f : {0.0, 0.1, 0.25, 0.3, 0.5, 0.7, 0.9, 1.0}) {
    EXPECT_EQ(vof::line_constant(unit_square, {1, 0}, f), f) << f;
    EXPECT_EQ(vof::line_constant(unit_square, {0, 1}, f), f) << f;
    EXPECT_DOUBLE_EQ(vof::line_constant(unit_square, {-1, 0}, f), f - 1.0) << f;  // material x >= 1 - f
    EXPECT_DOUBLE_EQ(vof::line_constant(unit_square, {0, 2}, f), 2 * f) << f;     // d refers to n as given
  }
}

// A rectangle aligned with the normal: the chord is constant, the quadratic
// degenerates to the linear case.
TEST(LineConstant, AlignedRectangleIsTheLinearCase) {
  const std::vector<Vec2> rect{{2, 1}, {5, 1}, {5, 1.5}, {2, 1.5}};
  for (double f : {0.125, 0.4, 0.6, 0.875}) {
    EXPECT_NEAR(vof::line_constant(rect, {0, 1}, f), 1.0 + 0.5 * f, 4 * eps) << f;
    EXPECT_NEAR(vof::line_constant(rect, {1, 0}, f), 2.0 + 3.0 * f, 8 * eps) << f;
  }
}

// n = (1, 1): a corner triangle d^2 / 2 = f below the diagonal, the
// complementary one 1 - (2 - d)^2 / 2 = f above it.
TEST(LineConstant, UnitSquareWithDiagonalNormalMatchesClosedForm) {
  for (int i = 0; i <= 100; ++i) {
    const double f = i / 100.0;
    const double exact = f <= 0.5 ? std::sqrt(2 * f) : 2.0 - std::sqrt(2 * (1 - f));
    EXPECT_NEAR(vof::line_constant(unit_square, {1, 1}, f), exact, 4 * eps) << f;
    EXPECT_NEAR(vof::line_constant(unit_square, {-1, -1}, f), -(2.0 - exact), 4 * eps) << f;
  }
}

// Triangle (0,0), (2,0), (0,1): the chord at height y is 2 (1 - y), so the
// area below y = d is 2d - d^2 and the area above it (1 - d)^2.
TEST(LineConstant, TriangleMatchesClosedForm) {
  const std::vector<Vec2> tri{{0, 0}, {2, 0}, {0, 1}};
  for (double f : {1e-12, 0.1, 0.36, 0.75, 0.99, 1.0 - 1e-12}) {
    EXPECT_NEAR(vof::line_constant(tri, {0, 1}, f), 1.0 - std::sqrt(1.0 - f), 4 * eps) << f;
    EXPECT_NEAR(vof::line_constant(tri, {0, -1}, f), -(1.0 - std::sqrt(f)), 4 * eps) << f;
  }
  EXPECT_EQ(vof::line_constant(tri, {0, 1}, 0.75), 0.5);
  EXPECT_EQ(vof::line_constant(tri, {0, 1}, 0.0), 0.0);  // the lowest vertex projection
  EXPECT_EQ(vof::line_constant(tri, {0, 1}, 1.0), 1.0);  // the highest
}

// Near f = 0 and f = 1 the interface approaches a vertex, d = y_tip (1 -
// sqrt(f)) is ill-conditioned in the area, yet it must come out to rounding:
// the slab is solved from its end nearer in area, and the area above the
// interface is taken from 1 - f rather than from total - f total.
TEST(LineConstant, NearlyEmptyAndNearlyFullElementsAreAccurateInD) {
  const std::vector<Vec2> tri{{0, 0}, {3, 0}, {0.7, 1.3}};  // chord 3 (1 - y / 1.3)
  const double tip = tri[2].y;
  for (double f : {1e-15, 1e-12, 1e-6, 1.0 - 1e-6, 1.0 - 1e-12, 1.0 - 1e-15}) {
    EXPECT_NEAR(vof::line_constant(tri, {0, 1}, f), tip * (1.0 - std::sqrt(1.0 - f)), 4 * eps * tip) << f;
    EXPECT_NEAR(vof::line_constant(tri, {0, -1}, f), -tip * (1.0 - std::sqrt(f)), 4 * eps * tip) << f;
  }
}

// Fig. 6: the material 5x + 4y <= 20 on the 5 x 5 mesh of unit squares.
// The volume fractions of the exact interface, positioned back with its own
// normal, must give back the line 5x + 4y = 20 in every mixed element.
TEST(LineConstant, PaperFig6RecoversTheInterfaceInEveryMixedElement) {
  const Vec2 n{5, 4};
  int mixed = 0;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) {
      const double x = i, y = j;
      const std::vector<Vec2> element{{x, y}, {x + 1, y}, {x + 1, y + 1}, {x, y + 1}};
      const double f = vof::clip_halfplane_area(element, n, 20.0);
      const double d = vof::line_constant(element, n, f);
      if (f > 0.0 && f < 1.0) {
        ++mixed;
        EXPECT_NEAR(d, 20.0, 1e-13) << "element (" << i << ", " << j << "), f = " << f;
      } else if (f == 0.0) {
        EXPECT_EQ(d, 5 * x + 4 * y);  // lowest corner
        EXPECT_GE(d, 20.0);
      } else {
        EXPECT_EQ(d, 5 * x + 4 * y + 9);  // highest corner
        EXPECT_LE(d, 20.0);
      }
    }
  }
  EXPECT_EQ(mixed, 8);  // elements 4, 8, 9, 12, 13, 16, 17, 21 of Tab. 1
}

TEST(LineConstant, RandomPolygonsMatchTheVolumeFraction) {
  std::printf("[ worst    ] (10 fractions per polygon, incl. 0, 1e-16, 1e-15, 1-1e-15, 1)\n");
  worst_error_over_random_cases("triangles", [](std::mt19937_64& rng, int) { return random_triangle(rng); }, 20000);
  worst_error_over_random_cases("distorted quads", [](std::mt19937_64& rng, int) { return random_distorted_quad(rng); },
                                20000);
  worst_error_over_random_cases("convex 5..32", [](std::mt19937_64& rng, int k) { return random_convex(rng, 5 + k % 28); },
                                20000);
  worst_error_over_random_cases("star 5..32 (non-convex)",
                                [](std::mt19937_64& rng, int k) { return random_star(rng, 5 + k % 28); }, 20000);
  worst_error_over_random_cases("star 33..200 (heap path)",
                                [](std::mt19937_64& rng, int k) { return random_star(rng, 33 + k % 168); }, 2000);
}

// A normal perpendicular to an edge makes two projections coincide (a slab
// of zero width); a normal along an edge is the other special direction.
TEST(LineConstant, NormalsPerpendicularOrParallelToAnEdge) {
  std::mt19937_64 rng(62);
  std::uniform_real_distribution<double> fraction(0.0, 1.0);
  double worst = 0.0;
  for (int k = 0; k < 5000; ++k) {
    const std::vector<Vec2> p = k % 2 ? random_star(rng, 4 + k % 12) : random_distorted_quad(rng);
    const std::size_t e = static_cast<std::size_t>(k) % p.size();
    const Vec2 edge = p[(e + 1) % p.size()] - p[e];
    for (const Vec2 n : {Vec2{-edge.y, edge.x}, Vec2{edge.y, -edge.x}, edge}) {
      for (double f : {fraction(rng), 1e-15, 1.0 - 1e-15}) {
        const double err = relative_volume_error(p, n, f, vof::line_constant(p, n, f));
        worst = std::max(worst, err);
        ASSERT_LE(err, 1e-14) << k;
      }
    }
  }
  std::printf("[ worst    ] edge-aligned normals: relative volume error %.3g\n", worst);
  // Exactly coinciding projections, in pairs: a hexagon of area 6 whose chord
  // is 2 + 2y below y = 1, so the area below y = d <= 1 is 2d + d^2.
  const std::vector<Vec2> hexagon{{0, 0}, {2, 0}, {3, 1}, {2, 2}, {0, 2}, {-1, 1}};
  EXPECT_NEAR(vof::line_constant(hexagon, {0, 1}, 0.5), 1.0, 4 * eps);
  EXPECT_NEAR(vof::line_constant(hexagon, {0, 1}, 0.25), std::sqrt(2.5) - 1.0, 4 * eps);
  EXPECT_NEAR(vof::line_constant(hexagon, {0, -1}, 0.25), -(3.0 - std::sqrt(2.5)), 4 * eps);
}

// A comb: several vertices at each of the heights 1 and 3, and a material
// region that falls apart into the teeth above y = 1.
TEST(LineConstant, NonConvexCombWithPlateausOfEqualProjections) {
  std::vector<Vec2> comb{{0, 0}, {7, 0}, {7, 3}};
  for (int tooth = 3; tooth >= 1; --tooth) {
    const double x = 2.0 * tooth;
    comb.insert(comb.end(), {{x, 3}, {x, 1}, {x - 1, 1}, {x - 1, 3}});
  }
  comb.push_back({0, 3});
  const double area = vof::signed_area(comb);
  ASSERT_EQ(area, 15.0);
  EXPECT_NEAR(vof::line_constant(comb, {0, 1}, 7.0 / 15.0), 1.0, 4 * eps);  // base only
  EXPECT_NEAR(vof::line_constant(comb, {0, 1}, 11.0 / 15.0), 2.0, 4 * eps);  // 7 + 4 teeth x 1
  EXPECT_NEAR(vof::line_constant(comb, {0, -1}, 8.0 / 15.0), -1.0, 4 * eps);  // 4 teeth x 2 above y = 1
  EXPECT_NEAR(vof::line_constant(comb, {0, -1}, 2.0 / 15.0), -2.5, 4 * eps);  // 4 teeth x 0.5
}

TEST(LineConstant, MonotoneInTheVolumeFraction) {
  std::mt19937_64 rng(7);
  for (int k = 0; k < 200; ++k) {
    const std::vector<Vec2> p = k % 2 ? random_star(rng, 5 + k % 20) : random_distorted_quad(rng);
    const Vec2 n = random_normal(rng);
    double previous = vof::line_constant(p, n, 0.0);
    // f = 0 and 1 give the extreme vertex projections, up to the rounding of n.x
    double lowest = std::numeric_limits<double>::infinity(), highest = -lowest, scale = 0.0;
    for (const Vec2& v : p) {
      lowest = std::min(lowest, dot(n, v));
      highest = std::max(highest, dot(n, v));
      scale = std::max(scale, std::abs(n.x * v.x) + std::abs(n.y * v.y));
    }
    EXPECT_NEAR(previous, lowest, 4 * eps * scale);
    for (int i = 1; i <= 1000; ++i) {
      const double d = vof::line_constant(p, n, i / 1000.0);
      ASSERT_GE(d, previous) << "polygon " << k << ", f = " << i / 1000.0;
      previous = d;
    }
    EXPECT_NEAR(previous, highest, 4 * eps * scale);
  }
}

// Elements far from the origin (1e3 .. 1e6, size ~1). Representing d itself
// costs up to ulp(d), i.e. a volume error of ulp(d) chord / (|n| V): that is
// the bound (plus 1e-14) and, independently, d must be the translate of d for
// the same element at the origin.
TEST(LineConstant, FarFromTheOriginKeepsItsAccuracy) {
  std::mt19937_64 rng(1000);
  std::uniform_real_distribution<double> fraction(0.0, 1.0), decade(3.0, 6.0), angle(0, 2 * std::numbers::pi);
  double worst_ratio = 0.0;
  for (int k = 0; k < 5000; ++k) {
    const std::vector<Vec2> near = k % 2 ? random_star(rng, 5 + k % 20) : random_distorted_quad(rng);
    const double r = std::pow(10.0, decade(rng)), t = angle(rng);
    const Vec2 offset{r * std::cos(t), r * std::sin(t)};
    std::vector<Vec2> far = near;
    for (Vec2& v : far) v = v + offset;
    const Vec2 n = random_normal(rng);
    const double f = fraction(rng);
    const double d_far = vof::line_constant(far, n, f);
    const double length = std::hypot(n.x, n.y);
    const double d_unit_error = 4 * eps * (std::abs(d_far) / length + r);  // rounding of d in distance units
    const double bound = 1e-14 + d_unit_error * diameter(far) / vof::signed_area(far);
    const double err = relative_volume_error(far, n, f, d_far);
    worst_ratio = std::max(worst_ratio, err / bound);
    ASSERT_LE(err, bound) << k;
    const double d_near = vof::line_constant(near, n, f);
    ASSERT_NEAR((d_far - dot(n, offset)) / length, d_near / length, d_unit_error + 1e-14) << k;
  }
  std::printf("[ worst    ] far from the origin: error / bound = %.3g\n", worst_ratio);
}

TEST(LineConstant, ExtremeNormalLengthsScaleExactly) {
  const std::vector<Vec2> quad{{0, 0}, {1.1, 0.05}, {1.0, 0.95}, {-0.05, 1.0}};
  for (double f : {1e-15, 0.2, 0.5, 0.8}) {
    const double d = vof::line_constant(quad, {0.6, 0.8}, f);
    for (double scale : {1e-300, 1e-30, 1e30, 1e300}) {
      const double d_scaled = vof::line_constant(quad, {0.6 * scale, 0.8 * scale}, f);
      EXPECT_NEAR(d_scaled / scale, d, 1e-14) << scale;
    }
  }
}

TEST(LineConstant, InvalidArgumentsThrow) {
  auto status_of = [](auto&& call) {
    try {
      call();
    } catch (const vof::Error& e) {
      return e.status();
    }
    return VOF_SUCCESS;
  };
  const std::vector<Vec2> two{{0, 0}, {1, 0}};
  const std::vector<Vec2> clockwise(unit_square.rbegin(), unit_square.rend());
  EXPECT_EQ(status_of([&] { vof::line_constant(two, {1, 0}, 0.5); }), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(status_of([&] { vof::line_constant(clockwise, {1, 0}, 0.5); }), VOF_ERROR_DEGENERATE_GEOMETRY);
  EXPECT_EQ(status_of([&] { vof::line_constant(unit_square, {0, 0}, 0.5); }), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(status_of([&] { vof::line_constant(unit_square, {NAN, 1}, 0.5); }), VOF_ERROR_NOT_FINITE);
  EXPECT_EQ(status_of([&] { vof::line_constant(unit_square, {1, 0}, -1e-300); }), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(status_of([&] { vof::line_constant(unit_square, {1, 0}, 1.0 + eps); }), VOF_ERROR_INVALID_ARGUMENT);
  const std::vector<Vec2> with_inf{{0, 0}, {INFINITY, 0}, {1, 1}};
  EXPECT_EQ(status_of([&] { vof::line_constant(with_inf, {1, 0}, 0.5); }), VOF_ERROR_NOT_FINITE);
}

TEST(LineConstant, CApiMatchesKernelAndReportsErrors) {
  const double quad[8] = {0.0, 0.0, 1.1, 0.05, 1.0, 0.95, -0.05, 1.0};
  const std::vector<Vec2> quad_v{{0.0, 0.0}, {1.1, 0.05}, {1.0, 0.95}, {-0.05, 1.0}};
  const double n[2] = {0.3, -0.7}, zero[2] = {0, 0}, nan_normal[2] = {NAN, 1};
  double d = -7.0;
  ASSERT_EQ(vof_line_constant(4, quad, n, 0.37, &d), VOF_SUCCESS);
  EXPECT_EQ(d, vof::line_constant(quad_v, {0.3, -0.7}, 0.37));
  EXPECT_STREQ(vof_last_error_message(), "");

  auto expect_failure = [&](vof_status got, vof_status expected, const char* in_message) {
    EXPECT_EQ(got, expected);
    EXPECT_NE(std::string(vof_last_error_message()).find(in_message), std::string::npos) << vof_last_error_message();
  };
  d = -7.0;
  expect_failure(vof_line_constant(4, quad, n, 1.5, &d), VOF_ERROR_INVALID_ARGUMENT, "1.5");
  expect_failure(vof_line_constant(4, quad, n, -0.25, &d), VOF_ERROR_INVALID_ARGUMENT, "-0.25");
  expect_failure(vof_line_constant(4, quad, n, NAN, &d), VOF_ERROR_INVALID_ARGUMENT, "nan");
  expect_failure(vof_line_constant(4, quad, zero, 0.5, &d), VOF_ERROR_INVALID_ARGUMENT, "zero vector");
  expect_failure(vof_line_constant(4, quad, nan_normal, 0.5, &d), VOF_ERROR_NOT_FINITE, "normal");
  expect_failure(vof_line_constant(2, quad, n, 0.5, &d), VOF_ERROR_INVALID_ARGUMENT, "'n'");
  expect_failure(vof_line_constant(4, nullptr, n, 0.5, &d), VOF_ERROR_NULL_POINTER, "xy");
  expect_failure(vof_line_constant(4, quad, nullptr, 0.5, &d), VOF_ERROR_NULL_POINTER, "normal");
  expect_failure(vof_line_constant(4, quad, n, 0.5, nullptr), VOF_ERROR_NULL_POINTER, "'d'");
  const double with_nan[8] = {0, 0, 1, 0, NAN, 1, 0, 1};
  expect_failure(vof_line_constant(4, with_nan, n, 0.5, &d), VOF_ERROR_NOT_FINITE, "vertex 2");
  const double clockwise[8] = {0, 0, 0, 1, 1, 1, 1, 0};
  expect_failure(vof_line_constant(4, clockwise, n, 0.5, &d), VOF_ERROR_DEGENERATE_GEOMETRY, "non-positive area");
  const double collinear[6] = {0, 0, 1, 1, 2, 2};
  expect_failure(vof_line_constant(3, collinear, n, 0.5, &d), VOF_ERROR_DEGENERATE_GEOMETRY, "non-positive area");
  EXPECT_EQ(d, -7.0) << "output untouched on failure";

  // More than 32 vertices take the allocating path.
  std::vector<double> circle;
  std::vector<Vec2> circle_v;
  for (int i = 0; i < 100; ++i) {
    circle_v.push_back({std::cos(2 * M_PI * i / 100), std::sin(2 * M_PI * i / 100)});
    circle.insert(circle.end(), {circle_v.back().x, circle_v.back().y});
  }
  ASSERT_EQ(vof_line_constant(100, circle.data(), n, 0.5, &d), VOF_SUCCESS);
  EXPECT_LE(relative_volume_error(circle_v, {0.3, -0.7}, 0.5, d), 1e-14);
  EXPECT_NEAR(d, 0.0, 1e-15);  // a centrally symmetric polygon halves through its centre
}
