// Property test of polygon_boolean (Greiner & Hormann / Kim & Kim) against
// CGAL's exact Boolean set operations on random polygon pairs: convex,
// non-convex, self-intersecting, and (60% of the cases) forced degeneracies
// on a coarse integer grid: coinciding vertices, vertices on edges,
// overlapping and shared edges, identical, shifted and touching polygons.
//
// The oracle region of a polygon is its even-odd region, built exactly: the
// polygon itself when CGAL finds it simple, otherwise the symmetric
// difference of the fan triangles (v0, v_i, v_{i+1}), whose parity at any
// point equals the crossing parity of the polygon. CGAL computes A and B
// exactly; the union and difference areas follow exactly from
// |A u B| = |A| + |B| - |A n B| and |A \ B| = |A| - |A n B|.
//
// Tolerance: |area(ours) - area(oracle)| <= 1e-12 (|A| + |B| + 1e-3 L^2),
// L the largest coordinate magnitude. The scale |A| + |B| bounds every result
// area, and our rounding error (crossing points rounded to double, areas
// summed in double) is a few ulps of it; the floor 1e-15 L^2, a few ulps of
// L^2, is the rounding scale of constructed points and matters only for
// inputs of (nearly) zero area.
//
// Every output polygon must be valid: at least three vertices, no repeated
// or collinear consecutive vertices, non-zero area, and simple (exact
// predicates on the output coordinates). For the near-degenerate cases (grid
// scaled by 0.1) simplicity holds only up to the rounding of constructed
// points: polygons that touch or cross themselves within rounding are
// counted and reported, not failed.
//
// The intersection is checked twice: through polygon_boolean, which takes the
// convex fast path when it applies, and through the general GH path alone.
//
// VOF_ORACLE_CASES sets the number of cases (default 100000), VOF_ORACLE_FIRST
// the index of the first one; a failure prints the case index, the seed and
// the input coordinates (the first 10 failures, all with VOF_ORACLE_VERBOSE).
#include <gtest/gtest.h>

// GCC 12 at -O1 (the sanitizer preset) reports a false maybe-uninitialized
// inside CGAL's Epic_converter, inlined into this file.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/polygon_area.hpp"
#include "geometry/polygon_boolean.hpp"
#include "geometry/predicates.hpp"

using vof::BooleanOp;
using vof::Vec2;
using Polygon = std::vector<Vec2>;

namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using CgalPolygon = CGAL::Polygon_2<Kernel>;
using CgalPolygonSet = CGAL::Polygon_set_2<Kernel>;
using CgalPolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;

constexpr std::uint64_t seed = 20150615;
constexpr double relative_tolerance = 1e-12;

std::int64_t env_count(const char* name, std::int64_t fallback) {
  const char* text = std::getenv(name);
  return text != nullptr ? std::atoll(text) : fallback;
}

// ------------------------------------------------------------ oracle

CgalPolygon to_cgal(const Polygon& p) {
  CgalPolygon q;
  for (const Vec2& v : p) q.push_back(Kernel::Point_2(v.x, v.y));
  return q;
}

// The even-odd region of p, exactly.
CgalPolygonSet even_odd_region(const Polygon& p) {
  CgalPolygon polygon = to_cgal(p);
  if (polygon.is_simple()) {
    if (polygon.orientation() == CGAL::CLOCKWISE) polygon.reverse_orientation();
    return CgalPolygonSet(polygon);
  }
  std::vector<CgalPolygon> fan;
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    CgalPolygon triangle = to_cgal({p[0], p[i], p[i + 1]});
    const CGAL::Orientation o = CGAL::orientation(triangle[0], triangle[1], triangle[2]);
    if (o == CGAL::COLLINEAR) continue;
    if (o == CGAL::CLOCKWISE) triangle.reverse_orientation();
    fan.push_back(triangle);
  }
  CgalPolygonSet region;
  region.symmetric_difference(fan.begin(), fan.end());
  return region;
}

Kernel::FT exact_area(const CgalPolygonSet& set) {
  std::vector<CgalPolygonWithHoles> pieces;
  set.polygons_with_holes(std::back_inserter(pieces));
  Kernel::FT area = 0;
  for (const CgalPolygonWithHoles& piece : pieces) {
    area += piece.outer_boundary().area();
    for (auto hole = piece.holes_begin(); hole != piece.holes_end(); ++hole) area += hole->area();  // CW: < 0
  }
  return area;
}

struct OracleAreas {
  double a, b, intersection, union_, difference;
};

OracleAreas oracle(const Polygon& a, const Polygon& b) {
  const CgalPolygonSet region_a = even_odd_region(a), region_b = even_odd_region(b);
  CgalPolygonSet common = region_a;
  common.intersection(region_b);
  const Kernel::FT area_a = exact_area(region_a), area_b = exact_area(region_b), area_ab = exact_area(common);
  return {CGAL::to_double(area_a), CGAL::to_double(area_b), CGAL::to_double(area_ab),
          CGAL::to_double(area_a + area_b - area_ab), CGAL::to_double(area_a - area_ab)};
}

// ------------------------------------------------------------ random input

struct Case {
  std::string kind;
  Polygon a, b;
};

double uniform(std::mt19937_64& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
int uniform_int(std::mt19937_64& rng, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }

// Vertices at sorted random angles around a random centre: convex if all
// radii are equal, star-shaped (simple, non-convex) otherwise.
Polygon random_star(std::mt19937_64& rng, int n, bool convex) {
  const Vec2 centre{uniform(rng, -0.5, 0.5), uniform(rng, -0.5, 0.5)};
  const double radius = uniform(rng, 0.3, 1.0);
  std::vector<double> angles(static_cast<std::size_t>(n));
  for (double& t : angles) t = uniform(rng, 0.0, 2 * std::numbers::pi);
  std::sort(angles.begin(), angles.end());
  Polygon p;
  for (const double t : angles) {
    const double r = convex ? radius : radius * uniform(rng, 0.2, 1.0);
    p.push_back({centre.x + r * std::cos(t), centre.y + r * std::sin(t)});
  }
  if (uniform_int(rng, 0, 1) == 1) std::reverse(p.begin(), p.end());  // clockwise input too
  return p;
}

// Vertices in random order: self-intersecting in general.
Polygon random_tangle(std::mt19937_64& rng, int n) {
  const Vec2 centre{uniform(rng, -0.5, 0.5), uniform(rng, -0.5, 0.5)};
  Polygon p;
  for (int i = 0; i < n; ++i) p.push_back({centre.x + uniform(rng, -1, 1), centre.y + uniform(rng, -1, 1)});
  return p;
}

// Vertices on the integer grid [0, g]^2: coinciding vertices, vertices on
// edges and collinear overlapping edges become frequent.
Polygon grid_polygon(std::mt19937_64& rng, int n, int g, bool star) {
  Polygon p;
  if (star) {
    const Polygon s = random_star(rng, n, false);
    for (const Vec2& v : s) p.push_back({std::round((v.x + 1.5) * g / 3.0), std::round((v.y + 1.5) * g / 3.0)});
  } else {
    for (int i = 0; i < n; ++i) p.push_back({double(uniform_int(rng, 0, g)), double(uniform_int(rng, 0, g))});
  }
  return p;
}

Case random_pair(std::int64_t index, std::mt19937_64& rng) {
  const int na = uniform_int(rng, 3, 12), nb = uniform_int(rng, 3, 12);
  const int g = uniform_int(rng, 2, 6);
  switch (index % 10) {
    case 0:
      return {"convex", random_star(rng, na, true), random_star(rng, nb, true)};
    case 1:
      return {"star-shaped", random_star(rng, na, false), random_star(rng, nb, false)};
    case 2:
      return {"self-intersecting", random_tangle(rng, na), random_tangle(rng, nb)};
    case 3:
      return {"convex and self-intersecting", random_star(rng, na, true), random_tangle(rng, nb)};
    case 4:
      return {"grid, self-intersecting", grid_polygon(rng, na, g, false), grid_polygon(rng, nb, g, false)};
    case 5:
      return {"grid, star-shaped", grid_polygon(rng, na, g, true), grid_polygon(rng, nb, g, true)};
    case 6: {  // B is A shifted by a grid vector: shared and overlapping edges
      Polygon a = grid_polygon(rng, na, g, uniform_int(rng, 0, 1) == 1), b = a;
      const int dx = uniform_int(rng, -2, 2), dy = uniform_int(rng, -2, 2);
      for (Vec2& v : b) v = {v.x + dx, v.y + dy};
      return {"grid, shifted copy", a, b};
    }
    case 7: {  // B is A itself, reversed and/or started at another vertex
      Polygon a = uniform_int(rng, 0, 1) == 1 ? grid_polygon(rng, na, g, uniform_int(rng, 0, 1) == 1)
                                              : random_star(rng, na, uniform_int(rng, 0, 1) == 1);
      Polygon b = a;
      std::rotate(b.begin(), b.begin() + uniform_int(rng, 0, na - 1), b.end());
      if (uniform_int(rng, 0, 1) == 1) std::reverse(b.begin(), b.end());
      return {"identical", a, b};
    }
    case 8: {  // B runs along a chain of A's vertices and closes through grid points
      Polygon a = grid_polygon(rng, na, g, uniform_int(rng, 0, 1) == 1), b;
      const int first = uniform_int(rng, 0, na - 1), chain = uniform_int(rng, 2, na);
      for (int i = 0; i < chain; ++i) b.push_back(a[static_cast<std::size_t>((first + i) % na)]);
      const int extra = uniform_int(rng, 1, 3);
      for (int i = 0; i < extra; ++i) b.push_back({double(uniform_int(rng, 0, g)), double(uniform_int(rng, 0, g))});
      return {"grid, shared edges", a, b};
    }
    default: {  // B is A reflected through one of its vertices or a grid point: touching
      Polygon a = grid_polygon(rng, na, g, uniform_int(rng, 0, 1) == 1), b;
      const Vec2 centre = uniform_int(rng, 0, 1) == 1 ? a[static_cast<std::size_t>(uniform_int(rng, 0, na - 1))]
                                                      : Vec2{double(uniform_int(rng, 0, g)), double(uniform_int(rng, 0, g))};
      for (const Vec2& v : a) b.push_back({2 * centre.x - v.x, 2 * centre.y - v.y});
      return {"grid, reflected (touching)", a, b};
    }
  }
}

// Every fourth grid case is scaled by 0.1, which no double represents:
// coinciding vertices stay coincident, but vertices on edges and collinear
// edges become nearly so, within rounding.
Case make_case(std::int64_t index) {
  std::mt19937_64 rng(seed + 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(index));
  Case c = random_pair(index, rng);
  if (index % 10 >= 4 && uniform_int(rng, 0, 3) == 0) {
    for (Polygon* p : {&c.a, &c.b}) {
      for (Vec2& v : *p) v = {0.1 * v.x, 0.1 * v.y};
    }
    c.kind += ", scaled to near-degenerate";
  }
  return c;
}

// ------------------------------------------------------------ checks

std::string describe(const Polygon& p) {
  std::ostringstream out;
  out.precision(17);
  out << "{";
  for (std::size_t i = 0; i < p.size(); ++i) out << (i ? ", " : "") << "{" << p[i].x << ", " << p[i].y << "}";
  out << "}";
  return out.str();
}

bool segments_meet(Vec2 p0, Vec2 p1, Vec2 q0, Vec2 q1) {
  const int a = vof::orient2d(q0, q1, p0), b = vof::orient2d(q0, q1, p1);
  const int c = vof::orient2d(p0, p1, q0), d = vof::orient2d(p0, p1, q1);
  if (a * b < 0 && c * d < 0) return true;
  return vof::on_segment(p0, q0, q1) || vof::on_segment(p1, q0, q1) || vof::on_segment(q0, p0, p1) ||
         vof::on_segment(q1, p0, p1);
}

// Why a result polygon is not a valid output polygon (closed, simple, no
// repeated or collinear consecutive vertices, non-zero area), or "".
std::string polygon_defect(std::span<const Vec2> p, bool require_simple) {
  const std::size_t m = p.size();
  if (m < 3) return "fewer than 3 vertices";
  for (std::size_t i = 0; i < m; ++i) {
    const Vec2 u = p[i], v = p[(i + 1) % m], w = p[(i + 2) % m];
    if (u == v) return "repeated vertex";
    if (vof::orient2d(u, v, w) == 0) return "collinear consecutive vertices";
  }
  if (vof::signed_area(p) == 0.0) return "zero area";
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = i + 2; j < m; ++j) {
      if (i == 0 && j == m - 1) continue;  // adjacent through the closing edge
      if (segments_meet(p[i], p[(i + 1) % m], p[j], p[(j + 1) % m])) return require_simple ? "not simple" : "";
    }
  }
  return "";
}

bool is_simple(std::span<const Vec2> p) { return polygon_defect(p, true).empty(); }

double area_of(const vof::PolygonSet& set, bool require_simple, std::string& defect, int& not_simple) {
  double sum = 0.0;
  for (std::int64_t k = 0; k < set.size(); ++k) {
    const std::string d = polygon_defect(set.polygon(k), require_simple);
    if (d.empty() && !require_simple && !is_simple(set.polygon(k))) ++not_simple;
    if (!d.empty() && defect.empty()) defect = "polygon " + std::to_string(k) + ": " + d;
    sum += vof::signed_area(set.polygon(k));
  }
  return sum;
}

}  // namespace

TEST(PolygonBooleanOracle, AreasAgreeWithCgalOnRandomAndDegeneratePairs) {
  const std::int64_t first = env_count("VOF_ORACLE_FIRST", 0);
  const std::int64_t cases = env_count("VOF_ORACLE_CASES", 100000);
  const auto start = std::chrono::steady_clock::now();
  double max_relative_error[2] = {0.0, 0.0};  // exactly representable input, near-degenerate input
  int failures = 0, not_simple_within_rounding = 0;
  std::int64_t degenerate = 0;
  for (std::int64_t index = first; index < first + cases; ++index) {
    const Case c = make_case(index);
    if (index % 10 >= 4) ++degenerate;
    const OracleAreas exact = oracle(c.a, c.b);
    double largest_coordinate = 0.0;
    for (const Polygon* p : {&c.a, &c.b}) {
      for (const Vec2& v : *p) largest_coordinate = std::max({largest_coordinate, std::abs(v.x), std::abs(v.y)});
    }
    const double scale = exact.a + exact.b + 1e-3 * largest_coordinate * largest_coordinate;
    const bool near_degenerate = c.kind.find("near-degenerate") != std::string::npos;
    struct Check {
      BooleanOp op;
      bool general_path;  // bypass the convex fast path
      const char* name;
      double expected;
    };
    for (const Check& check : {Check{BooleanOp::intersection, false, "intersection", exact.intersection},
                               Check{BooleanOp::intersection, true, "intersection (general path)", exact.intersection},
                               Check{BooleanOp::union_, false, "union", exact.union_},
                               Check{BooleanOp::difference, false, "difference", exact.difference}}) {
      std::string defect, error;
      double area = 0.0;
      try {
        area = area_of(check.general_path ? vof::polygon_boolean_general(check.op, c.a, c.b)
                                          : vof::polygon_boolean(check.op, c.a, c.b),
                       !near_degenerate, defect, not_simple_within_rounding);
      } catch (const std::exception& e) {
        error = e.what();
      }
      const double relative = scale > 0 ? std::abs(area - check.expected) / scale : std::abs(area - check.expected);
      double& max_error = max_relative_error[near_degenerate ? 1 : 0];
      if (error.empty()) max_error = std::max(max_error, relative);
      if (error.empty() && defect.empty() && relative <= relative_tolerance) continue;
      if (++failures <= 10 || std::getenv("VOF_ORACLE_VERBOSE") != nullptr) {
        ADD_FAILURE() << "case " << index << " (seed " << seed << ", " << c.kind << "), " << check.name
                      << ": area " << area << ", oracle " << check.expected << ", relative error " << relative
                      << (defect.empty() ? "" : ", invalid output: " + defect)
                      << (error.empty() ? "" : ", exception: " + error) << "\n  A = " << describe(c.a)
                      << "\n  B = " << describe(c.b);
      }
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("[ oracle   ] %lld cases (%lld degenerate), %d failures, %.1f s; max relative error %.3g "
              "(near-degenerate cases: %.3g); %d near-degenerate output polygons simple only up to rounding\n",
              static_cast<long long>(cases), static_cast<long long>(degenerate), failures, seconds,
              max_relative_error[0], max_relative_error[1], not_simple_within_rounding);
  EXPECT_EQ(failures, 0);
}
