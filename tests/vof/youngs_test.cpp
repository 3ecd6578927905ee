// Youngs' interface reconstruction, Sect. 5.3: the paper-exact method on a
// Cartesian block (stencil (63), angle (64), Fig. 5, Alg. 5) and the
// least-squares variant on general meshes. Every reconstructed line is
// checked by recomputing the truncated area independently with
// clip_halfplane_area.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "capi/mesh_handle.hpp"
#include "geometry/halfplane_clip.hpp"
#include "geometry/polygon_area.hpp"
#include "reconstruct/line_constant.hpp"
#include "reconstruct/youngs_cartesian.hpp"
#include "reconstruct/youngs_mesh.hpp"
#include "topology/mesh.hpp"
#include "vof/vof.h"

using vof::Vec2;

namespace {

constexpr double pi = std::numbers::pi;

struct Block {
  std::int64_t nx, ny;
  double dx, dy;
  Vec2 origin;
  std::vector<Vec2> rect(std::int64_t i, std::int64_t j) const {
    const double x0 = origin.x + static_cast<double>(i) * dx, y0 = origin.y + static_cast<double>(j) * dy;
    return {{x0, y0}, {x0 + dx, y0}, {x0 + dx, y0 + dy}, {x0, y0 + dy}};
  }
  // Exact fractions of the half-plane n . x <= d.
  std::vector<double> fractions(Vec2 n, double d) const {
    std::vector<double> f;
    for (std::int64_t j = 0; j < ny; ++j)
      for (std::int64_t i = 0; i < nx; ++i)
        f.push_back(std::clamp(vof::clip_halfplane_area(rect(i, j), n, d) / (dx * dy), 0.0, 1.0));
    return f;
  }
};

struct Result {
  std::vector<double> normals, d, segments, sides;
  Vec2 n(std::size_t e) const { return {normals[2 * e], normals[2 * e + 1]}; }
  Vec2 p0(std::size_t e) const { return {segments[4 * e], segments[4 * e + 1]}; }
  Vec2 p1(std::size_t e) const { return {segments[4 * e + 2], segments[4 * e + 3]}; }
  std::array<double, 4> side(std::size_t e) const {
    return {sides[4 * e], sides[4 * e + 1], sides[4 * e + 2], sides[4 * e + 3]};
  }
};

Result reconstruct(const Block& b, const std::vector<double>& f) {
  const auto n = static_cast<std::size_t>(b.nx * b.ny);
  Result r{std::vector<double>(2 * n), std::vector<double>(n), std::vector<double>(4 * n),
           std::vector<double>(4 * n)};
  const double origin[2] = {b.origin.x, b.origin.y};
  EXPECT_EQ(vof_reconstruct_youngs_cartesian(b.nx, b.ny, b.dx, b.dy, origin, f.data(), r.normals.data(),
                                             r.d.data(), r.segments.data(), r.sides.data()),
            VOF_SUCCESS)
      << vof_last_error_message();
  return r;
}

// Fraction of the edge a -> b in { n . x <= d }.
double edge_fraction(Vec2 a, Vec2 b, Vec2 n, double d) {
  const double sa = vof::dot(n, a) - d, sb = vof::dot(n, b) - d;
  if (sa <= 0 && sb <= 0) return 1.0;
  if (sa > 0 && sb > 0) return 0.0;
  const double t = sa / (sa - sb);
  return sa <= 0 ? t : 1.0 - t;
}

// Every check of one reconstructed Cartesian element (i, j).
void check_cartesian_element(const Block& b, const std::vector<double>& f, const Result& r, std::int64_t i,
                             std::int64_t j) {
  const auto e = static_cast<std::size_t>(i + b.nx * j);
  const std::vector<Vec2> rect = b.rect(i, j);
  SCOPED_TRACE("element i=" + std::to_string(i) + " j=" + std::to_string(j) + " f=" + std::to_string(f[e]));
  const auto s = r.side(e);
  if (f[e] == 0.0 || f[e] == 1.0) {
    EXPECT_EQ(r.n(e).x, 0.0);
    EXPECT_EQ(r.n(e).y, 0.0);
    EXPECT_EQ(r.d[e], 0.0);
    EXPECT_TRUE(r.p0(e) == rect[0] && r.p1(e) == rect[0]);
    for (double sf : s) EXPECT_EQ(sf, f[e]);
    return;
  }
  const Vec2 n = r.n(e);
  EXPECT_NEAR(std::hypot(n.x, n.y), 1.0, 1e-15);
  const double area = b.dx * b.dy;
  EXPECT_NEAR(vof::clip_halfplane_area(rect, n, r.d[e]), f[e] * area, 1e-14 * area);
  // The segment lies on the line, has the material on its right, and its
  // ends reproduce the side fractions.
  const double scale = std::abs(b.origin.x) + std::abs(b.origin.y) + (b.nx * b.dx + b.ny * b.dy);
  EXPECT_NEAR(vof::dot(n, r.p0(e)), r.d[e], 1e-14 * scale);
  EXPECT_NEAR(vof::dot(n, r.p1(e)), r.d[e], 1e-14 * scale);
  const Vec2 t = r.p1(e) - r.p0(e);
  EXPECT_GT(vof::dot(n, Vec2{-t.y, t.x}), 0.0);
  for (int k = 0; k < 4; ++k) {
    EXPECT_GE(s[k], 0.0);
    EXPECT_LE(s[k], 1.0);
    // An edge on the line (up to rounding) has no well-defined fraction.
    const Vec2 a = rect[k], b2 = rect[(k + 1) % 4];
    if (std::abs(vof::dot(n, a) - r.d[e]) < 1e-14 * scale && std::abs(vof::dot(n, b2) - r.d[e]) < 1e-14 * scale)
      continue;
    EXPECT_NEAR(s[k], edge_fraction(rect[k], rect[(k + 1) % 4], n, r.d[e]), 1e-13) << "side " << k;
  }
}

// ---------------------------------------------------------------------------
// Fig. 6: 5 x 5 unit squares, dark material 5x + 4y <= 20.

const Block fig6{5, 5, 1.0, 1.0, {0.0, 0.0}};

TEST(YoungsFig6, ExactFractionsMatchHandValues) {
  const std::vector<double> f = fig6.fractions({5, 4}, 20);
  // Rows from the top (j = 4) down, integrated by hand.
  const double hand[5][5] = {{2. / 5, 0, 0, 0, 0},
                             {39. / 40, 9. / 40, 0, 0, 0},
                             {1, 9. / 10, 1. / 10, 0, 0},
                             {1, 1, 31. / 40, 1. / 40, 0},
                             {1, 1, 1, 3. / 5, 0}};
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 5; ++i) EXPECT_NEAR(f[static_cast<std::size_t>(i + 5 * j)], hand[4 - j][i], 1e-15);
}

TEST(YoungsFig6, ReconstructionMatchesEveryFractionAndPrintsTable1) {
  const std::vector<double> f = fig6.fractions({5, 4}, 20);
  const Result r = reconstruct(fig6, f);
  for (std::int64_t j = 0; j < 5; ++j)
    for (std::int64_t i = 0; i < 5; ++i) check_cartesian_element(fig6, f, r, i, j);

  // Exact unit normal (65) and its slope angle.
  const Vec2 n_exact{5 / std::hypot(5.0, 4.0), 4 / std::hypot(5.0, 4.0)};
  // (65) prints 0.780871, 0.624697; 5/sqrt(41) = 0.7808688..., 4/sqrt(41) =
  // 0.6246950...: the printed digits are off by about 2e-6.
  EXPECT_NEAR(n_exact.x, 0.780871, 3e-6);
  EXPECT_NEAR(n_exact.y, 0.624697, 3e-6);
  EXPECT_NEAR(n_exact.x, 0.7808688094, 1e-10);
  EXPECT_NEAR(n_exact.y, 0.6246950476, 1e-10);
  const double beta_exact = std::atan(-n_exact.x / n_exact.y);
  EXPECT_DOUBLE_EQ(beta_exact, std::atan(-5.0 / 4.0));

  const std::vector<int> mixed{4, 8, 9, 12, 13, 16, 17, 21};  // Tab. 1 numbering (1-based)
  std::printf("Fig. 6 / Tab. 1: Youngs' method, 5x + 4y <= 20 on 5 x 5 unit squares\n");
  std::printf("%8s %10s %14s %14s %10s\n", "element", "f", "beta_recon", "beta_exact", "E_beta[%]");
  for (int no = 1; no <= 25; ++no) {
    const auto e = static_cast<std::size_t>(no - 1);
    const bool is_mixed = f[e] > 0 && f[e] < 1;
    EXPECT_EQ(is_mixed, std::find(mixed.begin(), mixed.end(), no) != mixed.end()) << "element " << no;
    if (!is_mixed) continue;
    const double beta = std::atan(-r.n(e).x / r.n(e).y);
    const double e_beta = 2 / pi * std::abs(std::abs(beta) - std::abs(beta_exact));
    std::printf("%8d %10.6f %14.9f %14.9f %10.4f\n", no, f[e], beta, beta_exact, 100 * e_beta);
  }
}

// Eq. (63) by hand for two interior elements (numbers from the hand values of
// the fractions above).
TEST(YoungsFig6, InteriorNormalsMatchHandStencil) {
  const std::vector<double> f = fig6.fractions({5, 4}, 20);
  const vof::CartesianBlock block{5, 5, 1.0, 1.0, {0, 0}};
  const Result r = reconstruct(fig6, f);
  struct Hand {
    int no;
    double mx, my;
  };
  // Element 13 (i=2, j=2): m_x = 1/40 - 9/40 - 2(9/10) - 1 = -3,
  //   m_y = 9/40 - 1/40 - 2(31/40) - 1 = -2.35.
  // Element 9 (i=3, j=1): m_x = -1/10 - 2(31/40) - 1 = -2.65,
  //   m_y = 1/10 - 2(3/5) - 1 = -2.1.
  for (const Hand h : {Hand{13, -3.0, -2.35}, Hand{9, -2.65, -2.1}}) {
    const std::int64_t e = h.no - 1;
    const Vec2 m = vof::youngs_stencil(block, f, e % 5, e / 5);
    EXPECT_NEAR(m.x, h.mx, 1e-15) << h.no;
    EXPECT_NEAR(m.y, h.my, 1e-15) << h.no;
    const double norm = std::hypot(h.mx, h.my);
    EXPECT_NEAR(r.n(static_cast<std::size_t>(e)).x, -h.mx / norm, 1e-15) << h.no;
    EXPECT_NEAR(r.n(static_cast<std::size_t>(e)).y, -h.my / norm, 1e-15) << h.no;
  }
}

// (4) The ghost rule at the block boundary, by hand.
TEST(YoungsGhosts, CornerAndEdgeElementsUseMirroredValues) {
  const std::vector<double> f = fig6.fractions({5, 4}, 20);
  const vof::CartesianBlock block{5, 5, 1.0, 1.0, {0, 0}};
  // Element 21 (i=0, j=4, top-left corner, f = 2/5): N, W and the diagonal
  // NW ghost mirror the element itself (2/5); NE mirrors E (0), SW mirrors S
  // (39/40). m_x = 9/40 - 2/5 - 2(2/5) - 39/40 = -1.95,
  //         m_y = 2(2/5) + 2/5 - 9/40 - 2(39/40) - 39/40 = -1.95.
  // (Copying f into every ghost, as the paper does, would give (-0.975, -0.975).)
  Vec2 m = vof::youngs_stencil(block, f, 0, 4);
  EXPECT_NEAR(m.x, -1.95, 1e-15);
  EXPECT_NEAR(m.y, -1.95, 1e-15);
  // Element 4 (i=3, j=0, bottom edge, f = 3/5): S mirrors itself, SW mirrors
  // W (1), SE mirrors E (0). m_x = -31/40 - 2(1) - 1 = -3.775,
  //                          m_y = 2(1/40) + 31/40 - 2(3/5) - 1 = -1.375.
  m = vof::youngs_stencil(block, f, 3, 0);
  EXPECT_NEAR(m.x, -3.775, 1e-15);
  EXPECT_NEAR(m.y, -1.375, 1e-15);
}

TEST(YoungsGhosts, SingleElementHasNoGradientAndLiesFlat) {
  const Block one{1, 1, 2.0, 0.5, {1.0, -3.0}};
  const std::vector<double> f{0.3};
  const Result r = reconstruct(one, f);
  EXPECT_EQ(r.n(0).x, 0.0);
  EXPECT_EQ(r.n(0).y, 1.0);
  EXPECT_NEAR(r.d[0], -3.0 + 0.3 * 0.5, 1e-15);
  check_cartesian_element(one, f, r, 0, 0);
}

// ---------------------------------------------------------------------------
// (2) Alg. 5 itself: all four cases by hand, and volume matching everywhere.

TEST(YoungsAlg5, HandValuesOfTheFourCases) {
  // tan(alpha) = 1/2 (rise 1, run 2).
  auto s = vof::side_fractions_alg5(0.1, 1, 2);  // Case I
  EXPECT_NEAR(s.bottom, std::sqrt(0.4), 1e-16);
  EXPECT_NEAR(s.right, std::sqrt(0.1), 1e-16);
  EXPECT_EQ(s.top, 0.0);
  EXPECT_EQ(s.left, 0.0);
  s = vof::side_fractions_alg5(0.5, 1, 2);  // Case II
  EXPECT_EQ(s.bottom, 1.0);
  EXPECT_EQ(s.right, 0.75);
  EXPECT_EQ(s.top, 0.0);
  EXPECT_EQ(s.left, 0.25);
  s = vof::side_fractions_alg5(0.9, 1, 2);  // Case IV, with 1 - f
  EXPECT_EQ(s.bottom, 1.0);
  EXPECT_EQ(s.right, 1.0);
  EXPECT_NEAR(s.top, 1 - std::sqrt(0.4), 1e-15);
  EXPECT_NEAR(s.left, 1 - std::sqrt(0.1), 1e-15);
  // cot(alpha) = 1/2 (rise 2, run 1).
  s = vof::side_fractions_alg5(0.5, 2, 1);  // Case III
  EXPECT_EQ(s.bottom, 0.75);
  EXPECT_EQ(s.right, 1.0);
  EXPECT_EQ(s.top, 0.25);
  EXPECT_EQ(s.left, 0.0);
  s = vof::side_fractions_alg5(0.05, 2, 1);  // Case I, alpha > pi/4
  EXPECT_NEAR(s.bottom, std::sqrt(0.05), 1e-16);
  EXPECT_NEAR(s.right, std::sqrt(0.2), 1e-16);
  // alpha = 0 and alpha = pi/2.
  s = vof::side_fractions_alg5(0.3, 0, 1);
  EXPECT_EQ(s.left, 0.3);
  EXPECT_EQ(s.right, 0.3);
  s = vof::side_fractions_alg5(0.3, 1, 0);
  EXPECT_EQ(s.bottom, 0.3);
  EXPECT_EQ(s.top, 0.3);
}

// The eight symmetries of the square acting on (i, j) in a 3 x 3 block and on
// vectors: quarter turns k = 0..3, optionally preceded by x -> -x.
struct Symmetry {
  int turns;
  bool reflect;
  Vec2 apply(Vec2 v) const {
    if (reflect) v.x = -v.x;
    for (int k = 0; k < turns; ++k) v = {-v.y, v.x};
    return v;
  }
  // Cell (i, j) of a 3 x 3 block, about the centre (1, 1).
  std::pair<int, int> apply(int i, int j) const {
    const Vec2 v = apply(Vec2{static_cast<double>(i - 1), static_cast<double>(j - 1)});
    return {static_cast<int>(v.x) + 1, static_cast<int>(v.y) + 1};
  }
};

// Side k (0 bottom, 1 right, 2 top, 3 left) has outward normal u_k; it maps to
// the side whose outward normal is apply(u_k).
int map_side(const Symmetry& s, int k) {
  const Vec2 u[4] = {{0, -1}, {1, 0}, {0, 1}, {-1, 0}};
  const Vec2 v = s.apply(u[k]);
  for (int q = 0; q < 4; ++q)
    if (std::abs(v.x - u[q].x) + std::abs(v.y - u[q].y) < 0.5) return q;
  return -1;
}

TEST(YoungsSymmetry, EveryOctantCaseAndOrientation) {
  const Block b{3, 3, 1.0, 1.0, {0.0, 0.0}};
  int cases_seen[4] = {0, 0, 0, 0};
  for (const double theta : {0.0, 0.13, 0.4, 0.61, pi / 4, 0.95, 1.2, 1.45, pi / 2}) {
    for (const double f_centre : {1e-3, 0.02, 0.1, 0.3, 0.5, 0.7, 0.9, 0.98, 0.999}) {
      // Base configuration: line through the block with normal at angle
      // theta, positioned so that the centre element has fraction f_centre.
      const Vec2 n0{std::cos(theta + 0.5 * pi), std::sin(theta + 0.5 * pi)};
      const double d0 = vof::line_constant(b.rect(1, 1), n0, f_centre);
      const std::vector<double> f0 = b.fractions(n0, d0);
      const Result r0 = reconstruct(b, f0);
      const auto s0 = r0.side(4);
      // Case of the centre element in the base orientation (Fig. 5).
      const int c = (s0[2] == 0 && s0[3] == 0) ? 0 : s0[2] == 0 ? 1 : s0[3] == 0 ? 2 : 3;
      ++cases_seen[c];
      for (int turns = 0; turns < 4; ++turns) {
        for (const bool reflect : {false, true}) {
          const Symmetry sym{turns, reflect};
          SCOPED_TRACE("theta=" + std::to_string(theta) + " f=" + std::to_string(f_centre) +
                       " turns=" + std::to_string(turns) + " reflect=" + std::to_string(reflect));
          // The mirrored/rotated block.
          std::vector<double> f(9);
          for (int j = 0; j < 3; ++j) {
            for (int i = 0; i < 3; ++i) {
              const auto [si, sj] = sym.apply(i, j);
              f[static_cast<std::size_t>(si + 3 * sj)] = f0[static_cast<std::size_t>(i + 3 * j)];
            }
          }
          const Result r = reconstruct(b, f);
          for (int j = 0; j < 3; ++j)
            for (int i = 0; i < 3; ++i) check_cartesian_element(b, f, r, i, j);
          // The centre's reconstruction is the image of the base one.
          EXPECT_NEAR(r.n(4).x, sym.apply(r0.n(4)).x, 1e-15);
          EXPECT_NEAR(r.n(4).y, sym.apply(r0.n(4)).y, 1e-15);
          const auto s = r.side(4);
          for (int k = 0; k < 4; ++k) EXPECT_NEAR(s[map_side(sym, k)], s0[k], 1e-15) << "side " << k;
        }
      }
    }
  }
  for (int c = 0; c < 4; ++c) EXPECT_GT(cases_seen[c], 0) << "case " << c + 1 << " never reached";
}

// (3) Rectangles dx != dy: volume matching of every element of random lines.
TEST(YoungsRectangles, VolumeMatchingWithDxNotDy) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> angle(0.0, 2 * pi), u(0.0, 1.0);
  for (const auto& [dx, dy] : {std::pair{0.7, 1.9}, std::pair{3.0, 0.25}, std::pair{1e-3, 4e-3}}) {
    const Block b{6, 5, dx, dy, {-3.1 * dx, 2.4 * dy}};
    for (int trial = 0; trial < 200; ++trial) {
      const double a = angle(rng);
      const Vec2 n{std::cos(a), std::sin(a)};
      const Vec2 p{b.origin.x + u(rng) * 6 * dx, b.origin.y + u(rng) * 5 * dy};
      const std::vector<double> f = b.fractions(n, vof::dot(n, p));
      const Result r = reconstruct(b, f);
      const vof::CartesianBlock cb{b.nx, b.ny, dx, dy, b.origin};
      for (std::int64_t j = 0; j < b.ny; ++j) {
        for (std::int64_t i = 0; i < b.nx; ++i) {
          check_cartesian_element(b, f, r, i, j);
          const auto e = static_cast<std::size_t>(i + b.nx * j);
          if (f[e] == 0 || f[e] == 1) continue;
          // n = -m / |m| with m = stencil sums / (dx, dy), eq. (63).
          const Vec2 m = vof::youngs_stencil(cb, f, i, j);
          if (m.x == 0 && m.y == 0) continue;
          const double norm = std::hypot(m.x / dx, m.y / dy);
          EXPECT_NEAR(r.n(e).x, -m.x / dx / norm, 1e-15);
          EXPECT_NEAR(r.n(e).y, -m.y / dy / norm, 1e-15);
        }
      }
    }
  }
}

// ---------------------------------------------------------------------------
// (5) General meshes.

struct TestMesh {
  std::vector<double> xy;
  std::vector<std::int64_t> offsets{0}, nodes;
  vof_mesh* handle = nullptr;
  ~TestMesh() { vof_mesh_destroy(&handle); }
  std::int64_t n_elements() const { return static_cast<std::int64_t>(offsets.size()) - 1; }
  std::vector<Vec2> polygon(std::int64_t e) const {
    std::vector<Vec2> p;
    for (auto k = offsets[static_cast<std::size_t>(e)]; k < offsets[static_cast<std::size_t>(e) + 1]; ++k) {
      const auto x = static_cast<std::size_t>(nodes[static_cast<std::size_t>(k)]);
      p.push_back({xy[2 * x], xy[2 * x + 1]});
    }
    return p;
  }
  void create(std::int64_t n_owned = -1) {
    ASSERT_EQ(vof_mesh_create(static_cast<std::int64_t>(xy.size() / 2), xy.data(), n_elements(),
                              n_owned < 0 ? n_elements() : n_owned,
                              offsets.data(), nodes.data(), 0, &handle),
              VOF_SUCCESS)
        << vof_last_error_message();
  }
};

// n x n grid on [0, 1]^2, interior nodes moved by up to `jitter` cells; quads
// or (split along alternating diagonals) triangles.
void grid_mesh(TestMesh& m, int n, double jitter, bool triangles, std::mt19937_64& rng,
               std::int64_t n_owned = -1) {
  std::uniform_real_distribution<double> u(-jitter, jitter);
  const double h = 1.0 / n;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const bool interior = i > 0 && i < n && j > 0 && j < n;
      m.xy.push_back(i * h + (interior ? u(rng) * h : 0.0));
      m.xy.push_back(j * h + (interior ? u(rng) * h : 0.0));
    }
  }
  auto node = [n](int i, int j) { return static_cast<std::int64_t>(i + (n + 1) * j); };
  auto add = [&m](std::initializer_list<std::int64_t> element) {
    m.nodes.insert(m.nodes.end(), element);
    m.offsets.push_back(static_cast<std::int64_t>(m.nodes.size()));
  };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const auto a = node(i, j), b = node(i + 1, j), c = node(i + 1, j + 1), d = node(i, j + 1);
      if (!triangles) {
        add({a, b, c, d});
      } else if ((i + j) % 2 == 0) {
        add({a, b, c});
        add({a, c, d});
      } else {
        add({a, b, d});
        add({b, c, d});
      }
    }
  }
  m.create(n_owned);
}

struct MeshResult {
  std::vector<double> normals, d, segments;
};

MeshResult reconstruct_mesh(const TestMesh& m, const std::vector<double>& f) {
  const auto n = static_cast<std::size_t>(m.n_elements());
  MeshResult r{std::vector<double>(2 * n), std::vector<double>(n), std::vector<double>(4 * n)};
  EXPECT_EQ(vof_reconstruct_youngs(m.handle, f.data(), r.normals.data(), r.d.data(), r.segments.data()),
            VOF_SUCCESS)
      << vof_last_error_message();
  return r;
}

// True if element e has a boundary edge (and so a boundary ghost).
bool has_boundary_edge(const vof::Mesh& mesh, std::int64_t e) {
  for (int I = 0; I < mesh.element_size(e); ++I)
    if (mesh.adj(e, I) < 0) return true;
  return false;
}

// Volume matching, chord on the line and the element boundary, material on
// the right of the chord; returns the largest angle (degrees) between the
// reconstructed normal and n_exact over the mixed elements off the boundary
// (at the boundary the zero-gradient ghosts pull the normal towards the
// boundary normal, by up to 30 degrees on these meshes).
struct AngleError {
  double worst = 0.0, mean = 0.0;
};

AngleError check_mesh(const TestMesh& m, const std::vector<double>& f, const MeshResult& r, Vec2 n_exact) {
  AngleError err;
  int count = 0;
  for (std::int64_t e = 0; e < m.n_elements(); ++e) {
    const auto k = static_cast<std::size_t>(e);
    const std::vector<Vec2> p = m.polygon(e);
    const Vec2 n{r.normals[2 * k], r.normals[2 * k + 1]};
    const Vec2 p0{r.segments[4 * k], r.segments[4 * k + 1]}, p1{r.segments[4 * k + 2], r.segments[4 * k + 3]};
    SCOPED_TRACE("element " + std::to_string(e) + " f=" + std::to_string(f[k]));
    if (f[k] == 0.0 || f[k] == 1.0) {
      EXPECT_TRUE(n.x == 0.0 && n.y == 0.0 && r.d[k] == 0.0 && p0 == p[0] && p1 == p[0]);
      continue;
    }
    const double area = vof::signed_area(p);
    EXPECT_NEAR(std::hypot(n.x, n.y), 1.0, 1e-15);
    EXPECT_NEAR(vof::clip_halfplane_area(p, n, r.d[k]), f[k] * area, 1e-14 * area);
    EXPECT_NEAR(vof::dot(n, p0), r.d[k], 1e-14);
    EXPECT_NEAR(vof::dot(n, p1), r.d[k], 1e-14);
    const Vec2 t = p1 - p0;
    EXPECT_GE(vof::dot(n, Vec2{-t.y, t.x}), 0.0);
    // Each end lies on an edge of the element.
    for (const Vec2 q : {p0, p1}) {
      double dist = 1e300;
      for (std::size_t I = 0; I < p.size(); ++I) {
        const Vec2 a = p[I], b = p[(I + 1) % p.size()];
        dist = std::min(dist, std::abs(vof::cross(b - a, q - a)) / std::hypot(b.x - a.x, b.y - a.y));
      }
      EXPECT_LT(dist, 1e-14);
    }
    if (has_boundary_edge(m.handle->mesh, e)) continue;
    const double angle = std::acos(std::clamp(vof::dot(n, n_exact), -1.0, 1.0)) * 180 / pi;
    err.worst = std::max(err.worst, angle);
    err.mean += angle;
    ++count;
  }
  if (count > 0) err.mean /= count;
  return err;
}

std::vector<double> mesh_fractions(const TestMesh& m, Vec2 n, double d) {
  std::vector<double> f;
  for (std::int64_t e = 0; e < m.n_elements(); ++e) {
    const std::vector<Vec2> p = m.polygon(e);
    f.push_back(std::clamp(vof::clip_halfplane_area(p, n, d) / vof::signed_area(p), 0.0, 1.0));
  }
  return f;
}

TEST(YoungsMesh, CartesianMeshStraightLine) {
  std::mt19937_64 rng(1);
  TestMesh m;
  grid_mesh(m, 10, 0.0, false, rng);
  for (const double a : {0.3, 0.9, 2.0, 3.5, 4.4, 5.9}) {
    const Vec2 n{std::cos(a), std::sin(a)};
    const std::vector<double> f = mesh_fractions(m, n, vof::dot(n, {0.52, 0.47}));
    const AngleError err = check_mesh(m, f, reconstruct_mesh(m, f), n);
    EXPECT_LT(err.worst, 5.0) << "angle " << a;  // observed up to 3.5
    EXPECT_LT(err.mean, 3.0) << "angle " << a;   // observed up to 2.0
  }
}

TEST(YoungsMesh, PerturbedQuadsAndTriangles) {
  std::mt19937_64 rng(7);
  for (const bool triangles : {false, true}) {
    TestMesh m;
    grid_mesh(m, 12, 0.3, triangles, rng);
    std::uniform_real_distribution<double> angle(0.0, 2 * pi), u(0.2, 0.8);
    for (int trial = 0; trial < 20; ++trial) {
      const double a = angle(rng);
      const Vec2 n{std::cos(a), std::sin(a)};
      const std::vector<double> f = mesh_fractions(m, n, vof::dot(n, {u(rng), u(rng)}));
      const AngleError err = check_mesh(m, f, reconstruct_mesh(m, f), n);
      // Observed: quads worst 8.3, mean 3.1; triangles worst 28.7, mean 7.0.
      EXPECT_LT(err.worst, triangles ? 35.0 : 12.0) << (triangles ? "triangles" : "quads");
      EXPECT_LT(err.mean, triangles ? 10.0 : 5.0) << (triangles ? "triangles" : "quads");
    }
    // A circle: volume matching only.
    std::vector<double> f(static_cast<std::size_t>(m.n_elements()));
    const double centre[2] = {0.45, 0.55};
    ASSERT_EQ(vof_mesh_volume_fractions_disk(m.handle, centre, 0.3, f.data()), VOF_SUCCESS);
    check_mesh(m, f, reconstruct_mesh(m, f), {1, 0});
  }
}

// A partitioned mesh: the halo elements (the upper half) are reconstructed
// too, their free edges counting like boundary edges.
TEST(YoungsMesh, HaloElements) {
  std::mt19937_64 rng(11);
  TestMesh m;
  grid_mesh(m, 6, 0.2, true, rng, 36);
  const Vec2 n{std::cos(1.1), std::sin(1.1)};
  const std::vector<double> f = mesh_fractions(m, n, vof::dot(n, {0.5, 0.5}));
  const AngleError err = check_mesh(m, f, reconstruct_mesh(m, f), n);
  EXPECT_LT(err.worst, 35.0);
}

// The weighted least-squares gradient is exact for a linear field on any
// mesh (away from the ghosts), and on a uniform Cartesian mesh it is stencil
// (63) / 8 wherever all eight neighbours are real.
TEST(YoungsMesh, LeastSquaresGradientExactForLinearField) {
  std::mt19937_64 rng(3);
  for (const bool triangles : {false, true}) {
    TestMesh m;
    grid_mesh(m, 8, 0.3, triangles, rng);
    const vof::Mesh& mesh = m.handle->mesh;
    std::vector<double> f;
    for (std::int64_t e = 0; e < m.n_elements(); ++e) {
      const vof::PolygonMoments pm = vof::polygon_moments(m.polygon(e));
      f.push_back(0.5 + 0.3 * pm.first_moment.x / pm.area - 0.2 * pm.first_moment.y / pm.area);
    }
    vof::YoungsScratch scratch;
    int interior = 0;
    for (std::int64_t e = 0; e < m.n_elements(); ++e) {
      if (has_boundary_edge(mesh, e)) continue;
      ++interior;
      const Vec2 g = vof::least_squares_gradient(mesh, f, e, scratch);
      EXPECT_NEAR(g.x, 0.3, 1e-12);
      EXPECT_NEAR(g.y, -0.2, 1e-12);
    }
    EXPECT_GT(interior, 30);
  }
}

TEST(YoungsMesh, LeastSquaresIsStencil63OnCartesianMesh) {
  std::mt19937_64 rng(5);
  TestMesh m;
  const int n = 7;
  grid_mesh(m, n, 0.0, false, rng);
  const double h = 1.0 / n;
  const vof::CartesianBlock block{n, n, h, h, {0, 0}};
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> f;
  for (int e = 0; e < n * n; ++e) f.push_back(u(rng));
  vof::YoungsScratch scratch;
  for (int j = 1; j < n - 1; ++j) {
    for (int i = 1; i < n - 1; ++i) {
      const Vec2 g = vof::least_squares_gradient(m.handle->mesh, f, i + n * j, scratch);
      const Vec2 s = vof::youngs_stencil(block, f, i, j);
      EXPECT_NEAR(g.x, s.x / (8 * h), 1e-12);
      EXPECT_NEAR(g.y, s.y / (8 * h), 1e-12);
    }
  }
  // Hence the same normals as the Cartesian method, off the boundary.
  const Vec2 nl{std::cos(2.2), std::sin(2.2)};
  const std::vector<double> fl = mesh_fractions(m, nl, vof::dot(nl, {0.4, 0.6}));
  const MeshResult rm = reconstruct_mesh(m, fl);
  const Result rc = reconstruct({n, n, h, h, {0, 0}}, fl);
  int compared = 0;
  for (int j = 1; j < n - 1; ++j) {
    for (int i = 1; i < n - 1; ++i) {
      const auto e = static_cast<std::size_t>(i + n * j);
      if (fl[e] == 0 || fl[e] == 1) continue;
      ++compared;
      EXPECT_NEAR(rm.normals[2 * e], rc.normals[2 * e], 1e-13);
      EXPECT_NEAR(rm.normals[2 * e + 1], rc.normals[2 * e + 1], 1e-13);
      EXPECT_NEAR(rm.d[e], rc.d[e], 1e-13);
    }
  }
  EXPECT_GT(compared, 3);
}

// ---------------------------------------------------------------------------
// (6) C API errors.

TEST(YoungsCapi, CartesianErrors) {
  const double origin[2] = {0, 0};
  std::vector<double> f{0.5, 1.5, 0.0, 0.2};
  std::vector<double> nrm(8, 7.0), d(4, 7.0), seg(16, 7.0), sf(16, 7.0);
  auto call = [&](std::int64_t nx, std::int64_t ny, double dx, double dy, const double* o, const double* fr) {
    return vof_reconstruct_youngs_cartesian(nx, ny, dx, dy, o, fr, nrm.data(), d.data(), seg.data(), sf.data());
  };
  EXPECT_EQ(call(2, 2, 1, 1, origin, f.data()), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(vof_last_error_message()).find("fractions[1] (element i = 1, j = 0)"), std::string::npos)
      << vof_last_error_message();
  f[1] = NAN;
  EXPECT_EQ(call(2, 2, 1, 1, origin, f.data()), VOF_ERROR_NOT_FINITE);
  EXPECT_NE(std::string(vof_last_error_message()).find("fractions[1]"), std::string::npos);
  f[1] = -0.25;
  EXPECT_EQ(call(2, 2, 1, 1, origin, f.data()), VOF_ERROR_INVALID_ARGUMENT);
  f[1] = 1.0;
  EXPECT_EQ(call(0, 2, 1, 1, origin, f.data()), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(call(2, -1, 1, 1, origin, f.data()), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(call(2, 2, 0, 1, origin, f.data()), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(call(2, 2, 1, -1, origin, f.data()), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(call(2, 2, NAN, 1, origin, f.data()), VOF_ERROR_NOT_FINITE);
  EXPECT_EQ(call(2, 2, 1, INFINITY, origin, f.data()), VOF_ERROR_NOT_FINITE);
  const double bad_origin[2] = {0, INFINITY};
  EXPECT_EQ(call(2, 2, 1, 1, bad_origin, f.data()), VOF_ERROR_NOT_FINITE);
  EXPECT_EQ(call(std::int64_t{1} << 40, std::int64_t{1} << 40, 1, 1, origin, f.data()),
            VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(call(2, 2, 1, 1, nullptr, f.data()), VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(call(2, 2, 1, 1, origin, nullptr), VOF_ERROR_NULL_POINTER);
  for (const double v : nrm) EXPECT_EQ(v, 7.0);  // untouched on failure
  for (const double v : sf) EXPECT_EQ(v, 7.0);
  double* outputs[4] = {nrm.data(), d.data(), seg.data(), sf.data()};
  for (int k = 0; k < 4; ++k) {
    double* o[4] = {outputs[0], outputs[1], outputs[2], outputs[3]};
    o[k] = nullptr;
    EXPECT_EQ(vof_reconstruct_youngs_cartesian(2, 2, 1, 1, origin, f.data(), o[0], o[1], o[2], o[3]),
              VOF_ERROR_NULL_POINTER);
  }
  EXPECT_EQ(call(2, 2, 1, 1, origin, f.data()), VOF_SUCCESS);
  EXPECT_STREQ(vof_last_error_message(), "");
}

TEST(YoungsCapi, MeshErrors) {
  std::mt19937_64 rng(0);
  TestMesh m;
  grid_mesh(m, 2, 0.0, false, rng);
  std::vector<double> f{0.5, 0.5, 0.2, 2.0};
  std::vector<double> nrm(8, 7.0), d(4, 7.0), seg(16, 7.0);
  EXPECT_EQ(vof_reconstruct_youngs(m.handle, f.data(), nrm.data(), d.data(), seg.data()),
            VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(vof_last_error_message()).find("element 3"), std::string::npos)
      << vof_last_error_message();
  f[3] = INFINITY;
  EXPECT_EQ(vof_reconstruct_youngs(m.handle, f.data(), nrm.data(), d.data(), seg.data()), VOF_ERROR_NOT_FINITE);
  for (const double v : nrm) EXPECT_EQ(v, 7.0);
  f[3] = 1.0;
  EXPECT_EQ(vof_reconstruct_youngs(nullptr, f.data(), nrm.data(), d.data(), seg.data()), VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_reconstruct_youngs(m.handle, nullptr, nrm.data(), d.data(), seg.data()), VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_reconstruct_youngs(m.handle, f.data(), nullptr, d.data(), seg.data()), VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_reconstruct_youngs(m.handle, f.data(), nrm.data(), nullptr, seg.data()), VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_reconstruct_youngs(m.handle, f.data(), nrm.data(), d.data(), nullptr), VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_reconstruct_youngs(m.handle, f.data(), nrm.data(), d.data(), seg.data()), VOF_SUCCESS);
}

}  // namespace
