// Half-plane clip + area of a quadrilateral, the inner operation of VOF
// volume matching and truncation volumes. Reference in the same run: the
// plain eq. (61) area of the same quadrilateral (the floor for any clip).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "geometry/halfplane_clip.hpp"
#include "geometry/polygon_area.hpp"
#include "vof/vof.h"

namespace {

struct Line {
  vof::Vec2 normal;
  double d;
};

// 1024 random lines through a distorted unit quadrilateral: most of them cut
// it, so the branches are not predictable.
std::vector<Line> random_lines() {
  std::mt19937_64 rng(30);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI), offset(-0.2, 1.2);
  std::vector<Line> lines(1024);
  for (Line& l : lines) {
    const double t = angle(rng);
    l.normal = {std::cos(t), std::sin(t)};
    l.d = dot(l.normal, vof::Vec2{offset(rng), offset(rng)});
  }
  return lines;
}

}  // namespace

TEST_CASE("half-plane clip + area of a quadrilateral", "[clip]") {
  const vof::Vec2 quad[4] = {{0.0, 0.0}, {1.1, 0.05}, {1.0, 0.95}, {-0.05, 1.0}};
  const double quad_xy[8] = {0.0, 0.0, 1.1, 0.05, 1.0, 0.95, -0.05, 1.0};
  const std::vector<Line> lines = random_lines();
  const std::span<const vof::Vec2> polygon(quad, 4);

  double check = 0.0;
  for (const Line& l : lines) check += vof::clip_halfplane_area(polygon, l.normal, l.d);
  REQUIRE(check > 0.0);

  std::size_t i = 0;
  BENCHMARK("reference: eq. (61) area of the quadrilateral") {
    i = (i + 1) & 1023;
    return vof::signed_area(polygon) + lines[i].d;
  };
  BENCHMARK("clip_halfplane_area (C++ kernel)") {
    i = (i + 1) & 1023;
    return vof::clip_halfplane_area(polygon, lines[i].normal, lines[i].d);
  };
  BENCHMARK("vof_clip_halfplane_area (C API, validated)") {
    i = (i + 1) & 1023;
    const double normal[2] = {lines[i].normal.x, lines[i].normal.y};
    double area = 0.0;
    vof_clip_halfplane_area(4, quad_xy, normal, lines[i].d, &area);
    return area;
  };
}
