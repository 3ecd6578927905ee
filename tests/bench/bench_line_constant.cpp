// Interface positioning (Sect. 5.3) on a distorted quadrilateral, the inner
// operation of the reconstruction, run once per mixed element and step.
// Reference in the same run: bisection on d with clip_halfplane_area to the
// same volume tolerance (1e-14 of the element volume) the closed form meets.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <span>
#include <vector>

#include "geometry/halfplane_clip.hpp"
#include "geometry/polygon_area.hpp"
#include "reconstruct/line_constant.hpp"
#include "vof/vof.h"

namespace {

struct Case {
  vof::Vec2 normal;
  double fraction;
};

// 1024 random normals (lengths 0.5 .. 2) and volume fractions, so that the
// bracketing interval, and with it the branches, are not predictable.
std::vector<Case> random_cases() {
  std::mt19937_64 rng(53);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI), length(0.5, 2.0), fraction(0.0, 1.0);
  std::vector<Case> cases(1024);
  for (Case& c : cases) {
    const double t = angle(rng), l = length(rng);
    c.normal = {l * std::cos(t), l * std::sin(t)};
    c.fraction = fraction(rng);
  }
  return cases;
}

constexpr double volume_tolerance = 1e-14;

// Bisection on d between the extreme vertex projections until the truncated
// area matches the volume fraction to volume_tolerance (or d stops moving).
double bisection_line_constant(std::span<const vof::Vec2> polygon, vof::Vec2 normal, double fraction,
                               double volume) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const vof::Vec2& v : polygon) {
    lo = std::min(lo, dot(normal, v));
    hi = std::max(hi, dot(normal, v));
  }
  const double target = fraction * volume, tolerance = volume_tolerance * volume;
  for (;;) {
    const double d = 0.5 * (lo + hi);
    const double area = vof::clip_halfplane_area(polygon, normal, d);
    if (std::abs(area - target) <= tolerance || d == lo || d == hi) return d;
    (area < target ? lo : hi) = d;
  }
}

}  // namespace

TEST_CASE("interface positioning on a distorted quadrilateral", "[line_constant]") {
  const vof::Vec2 quad[4] = {{0.0, 0.0}, {1.1, 0.05}, {1.0, 0.95}, {-0.05, 1.0}};
  const double quad_xy[8] = {0.0, 0.0, 1.1, 0.05, 1.0, 0.95, -0.05, 1.0};
  const std::span<const vof::Vec2> polygon(quad, 4);
  const double volume = vof::signed_area(polygon);
  const std::vector<Case> cases = random_cases();

  // Both positioners meet the tolerance on every case before being timed.
  for (const Case& c : cases) {
    const double closed = vof::line_constant(polygon, c.normal, c.fraction);
    const double bisected = bisection_line_constant(polygon, c.normal, c.fraction, volume);
    REQUIRE(std::abs(vof::clip_halfplane_area(polygon, c.normal, closed) - c.fraction * volume) <=
            volume_tolerance * volume);
    REQUIRE(std::abs(vof::clip_halfplane_area(polygon, c.normal, bisected) - c.fraction * volume) <=
            volume_tolerance * volume);
  }

  std::size_t i = 0;
  BENCHMARK("reference: bisection on clip_halfplane_area to 1e-14 volume") {
    i = (i + 1) & 1023;
    return bisection_line_constant(polygon, cases[i].normal, cases[i].fraction, volume);
  };
  BENCHMARK("line_constant (C++ kernel, closed form)") {
    i = (i + 1) & 1023;
    return vof::line_constant(polygon, cases[i].normal, cases[i].fraction);
  };
  BENCHMARK("vof_line_constant (C API, validated)") {
    i = (i + 1) & 1023;
    const double normal[2] = {cases[i].normal.x, cases[i].normal.y};
    double d = 0.0;
    vof_line_constant(4, quad_xy, normal, cases[i].fraction, &d);
    return d;
  };
}
