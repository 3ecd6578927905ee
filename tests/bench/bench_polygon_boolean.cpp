// Intersection of two partially overlapping octagons (the subzone of Sect. 5.2
// "Clipped Polygon Collection"): Greiner & Hormann / Kim & Kim (libvof)
// against CGAL's exact Boolean intersection, same inputs, same run. Both
// start from double coordinates and end with the area of the intersection.
// Run e.g. build/tests/bench/bench_polygon_boolean --benchmark-samples 200
#include <catch2/catch.hpp>

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <numbers>
#include <random>
#include <vector>

#include "geometry/polygon_area.hpp"
#include "geometry/polygon_boolean.hpp"

namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using CgalPolygon = CGAL::Polygon_2<Kernel>;
using CgalPolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;
using Octagon = std::vector<vof::Vec2>;

// 64 pairs: a regular octagon and a rotated, scaled, perturbed octagon whose
// centre is offset so that the two overlap partially.
std::vector<std::pair<Octagon, Octagon>> octagon_pairs() {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05), shift(0.4, 0.9), turn(0.0, 2 * std::numbers::pi);
  std::vector<std::pair<Octagon, Octagon>> pairs;
  for (int k = 0; k < 64; ++k) {
    Octagon a, b;
    const double phase = turn(rng), direction = turn(rng), distance = shift(rng);
    for (int i = 0; i < 8; ++i) {
      const double t = 2 * std::numbers::pi * i / 8;
      a.push_back({std::cos(t), std::sin(t)});
      const double r = 1.1 + jitter(rng);
      b.push_back({distance * std::cos(direction) + r * std::cos(t + phase),
                   distance * std::sin(direction) + r * std::sin(t + phase)});
    }
    pairs.emplace_back(a, b);
  }
  return pairs;
}

double area_of(const vof::PolygonSet& result) {
  double area = 0.0;
  for (std::int64_t k = 0; k < result.size(); ++k) area += vof::signed_area(result.polygon(k));
  return area;
}

// polygon_boolean: for two convex octagons, the convex fast path.
double libvof_intersection_area(const Octagon& a, const Octagon& b) {
  return area_of(vof::polygon_boolean(vof::BooleanOp::intersection, a, b));
}

// The general Greiner-Hormann / Kim-Kim path on the same input.
double libvof_general_intersection_area(const Octagon& a, const Octagon& b) {
  return area_of(vof::polygon_boolean_general(vof::BooleanOp::intersection, a, b));
}

double cgal_intersection_area(const Octagon& a, const Octagon& b) {
  CgalPolygon pa, pb;
  for (const vof::Vec2& v : a) pa.push_back(Kernel::Point_2(v.x, v.y));
  for (const vof::Vec2& v : b) pb.push_back(Kernel::Point_2(v.x, v.y));
  std::vector<CgalPolygonWithHoles> pieces;
  CGAL::intersection(pa, pb, std::back_inserter(pieces));
  Kernel::FT area = 0;
  for (const CgalPolygonWithHoles& piece : pieces) {
    area += piece.outer_boundary().area();
    for (auto hole = piece.holes_begin(); hole != piece.holes_end(); ++hole) area += hole->area();
  }
  return CGAL::to_double(area);
}

// Mean time per call over `rounds` passes through all pairs, in ns.
template <class Intersect>
double nanoseconds_per_call(const std::vector<std::pair<Octagon, Octagon>>& pairs, int rounds, Intersect&& intersect) {
  double sink = 0.0;
  const auto start = std::chrono::steady_clock::now();
  for (int r = 0; r < rounds; ++r) {
    for (const auto& [a, b] : pairs) sink += intersect(a, b);
  }
  const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count();
  REQUIRE(sink > 0.0);
  return ns / (static_cast<double>(rounds) * static_cast<double>(pairs.size()));
}

}  // namespace

TEST_CASE("intersection of two octagons: Greiner-Hormann vs CGAL", "[boolean]") {
  const auto pairs = octagon_pairs();
  for (const auto& [a, b] : pairs) {
    const double exact = cgal_intersection_area(a, b), scale = vof::signed_area(a) + vof::signed_area(b);
    REQUIRE(exact > 0.0);
    REQUIRE(std::abs(libvof_intersection_area(a, b) - exact) <= 1e-12 * scale);
    REQUIRE(std::abs(libvof_general_intersection_area(a, b) - exact) <= 1e-12 * scale);
  }

  std::size_t i = 0;
  BENCHMARK("libvof polygon_boolean (convex fast path) intersection + area") {
    i = (i + 1) & 63;
    return libvof_intersection_area(pairs[i].first, pairs[i].second);
  };
  BENCHMARK("libvof general Greiner-Hormann / Kim-Kim intersection + area") {
    i = (i + 1) & 63;
    return libvof_general_intersection_area(pairs[i].first, pairs[i].second);
  };
  BENCHMARK("CGAL Boolean intersection (Epeck) + area") {
    i = (i + 1) & 63;
    return cgal_intersection_area(pairs[i].first, pairs[i].second);
  };

  const double fast = nanoseconds_per_call(pairs, 4000, libvof_intersection_area);
  const double general = nanoseconds_per_call(pairs, 1000, libvof_general_intersection_area);
  const double cgal = nanoseconds_per_call(pairs, 100, cgal_intersection_area);
  std::printf("octagon intersection, ns/call: libvof polygon_boolean %.0f, libvof general GH %.0f, CGAL %.0f; "
              "CGAL / polygon_boolean = %.1f, CGAL / general GH = %.1f\n",
              fast, general, cgal, cgal / fast, cgal / general);
}
