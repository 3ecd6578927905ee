// Corner transport (remap/corner_transport.hpp): a straight interface with
// exact fractions, reconstructed exactly by LVIRA, is transported exactly by
// one remap step in any direction. The mesh x- is the mesh x+ translated by
// s = c h (cos t, sin t), so every swept region with a component of s along
// its edge reaches into the corner neighbours of its donor, and the regions
// of the outer elements reach beyond the domain of x- (the ghost). Before
// corner transport, the parts in the corner neighbours took the donor's
// material: 4.6e-2 for the issue's reproducer (c = 0.5 sqrt 2, t = 45 deg).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "reconstruct_test_support.hpp"
#include "reconstruction_test_meshes.hpp"
#include "vof/vof.h"

using vof::Vec2;
using vof::test::MeshKind;
using vof::test::TestMesh;

namespace {

constexpr int cells = 16;
constexpr double h = 1.0 / cells;

// Exact fractions of the half-plane { n . x <= d } (clipped to a box around
// the domain), through the C API.
std::vector<double> line_fractions(const vof_mesh* mesh, std::int64_t n_elements, Vec2 n, double d) {
  const std::vector<Vec2> box{{-2.0, -2.0}, {3.0, -2.0}, {3.0, 3.0}, {-2.0, 3.0}};
  std::vector<double> xy;
  for (const Vec2& v : vof::test::clip_convex(box, n, d)) xy.push_back(v.x), xy.push_back(v.y);
  std::vector<double> f(static_cast<std::size_t>(n_elements));
  EXPECT_EQ(vof_mesh_volume_fractions_polygon(mesh, static_cast<std::int64_t>(xy.size() / 2), xy.data(), f.data()),
            VOF_SUCCESS)
      << vof_last_error_message();
  return f;
}

std::vector<double> two_materials(const std::vector<double>& f) {
  std::vector<double> out;
  for (const double x : f) out.push_back(x), out.push_back(1.0 - x);
  return out;
}

// A straight line n . x = d through (0.5, 0.5), n = (cos angle, sin angle).
struct Line {
  double angle;
  /// Elements whose centroid lies within `margin` of the domain boundary
  /// are not compared: where the line meets the boundary, LVIRA's ghosts
  /// (zero-gradient) do not reproduce it unless it is normal to the boundary.
  double margin;
};

// max |f+ - f_exact| after one LVIRA remap from x0 + shift to x0, over the
// elements of x+ away from the boundary by the line's margin.
double translated_line_error(MeshKind kind, Vec2 shift, Line line) {
  TestMesh before, after;
  vof::test::make_mesh(before, kind, cells, h, 7, shift);
  vof::test::make_mesh(after, kind, cells, h, 7);
  vof_mesh* relocated = nullptr;
  EXPECT_EQ(vof_mesh_create_moved(before.handle, after.xy.data(), &relocated), VOF_SUCCESS)
      << vof_last_error_message();
  const Vec2 n{std::cos(line.angle), std::sin(line.angle)};
  const double d = vof::dot(n, {0.5, 0.5});
  const std::int64_t n_el = before.n_elements();
  const std::vector<double> f0 = two_materials(line_fractions(before.handle, n_el, n, d));
  const std::vector<double> exact = line_fractions(after.handle, n_el, n, d);
  vof_transport* transport = nullptr;
  EXPECT_EQ(vof_transport_create(before.handle, relocated, 1.0, &transport), VOF_SUCCESS)
      << vof_last_error_message();
  std::vector<double> f1(f0.size());
  double repaired = -1.0;
  EXPECT_EQ(vof_transport_materials(transport, 2, f0.data(), VOF_INTERFACE_LVIRA, nullptr, f1.data(), &repaired),
            VOF_SUCCESS)
      << vof_last_error_message();
  double worst = 0.0;
  for (std::int64_t e = 0; e < n_el; ++e) {
    Vec2 c;
    const std::vector<Vec2> p = after.polygon(e);
    for (const Vec2& v : p) c = c + (1.0 / static_cast<double>(p.size())) * v;
    const double lo = line.margin, hi = 1.0 - line.margin;
    if (c.x < lo || c.x > hi || c.y < lo || c.y > hi) continue;
    const auto i = static_cast<std::size_t>(e);
    worst = std::max(worst, std::abs(f1[2 * i] - exact[i]));
  }
  vof_transport_destroy(&transport);
  vof_mesh_destroy(&relocated);
  return worst;
}

struct Case {
  MeshKind kind;
  double courant;  ///< |s| / h
  /// LVIRA reconstructs the line to its angle tolerance of 1e-12 rad: exact
  /// to the last bits on squares, within a few 1e-13 in f elsewhere.
  double tolerance;
};

class TranslatedLine : public testing::TestWithParam<Case> {};

// The line of the issue (n at 0.3 rad) away from the boundary, and lines
// normal to the boundary (through the ghosts) everywhere, moved in 16
// directions.
TEST_P(TranslatedLine, IsExactInEveryDirection) {
  const Case c = GetParam();
  for (const Line line : {Line{0.3, 3 * h}, Line{0.0, 0.0}, Line{0.5 * std::numbers::pi, 0.0}}) {
    for (int i = 0; i < 16; ++i) {
      const double t = 2.0 * std::numbers::pi * i / 16.0 + 0.1;
      const Vec2 shift{c.courant * h * std::cos(t), c.courant * h * std::sin(t)};
      EXPECT_LE(translated_line_error(c.kind, shift, line), c.tolerance)
          << vof::test::kind_name(c.kind) << " line angle " << line.angle << " direction " << t << " courant "
          << c.courant;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Meshes, TranslatedLine,
                         testing::Values(Case{MeshKind::cartesian, 0.5, 1e-13}, Case{MeshKind::cartesian, 0.7, 1e-13},
                                         Case{MeshKind::perturbed, 0.4, 1e-12}, Case{MeshKind::triangles, 0.1, 1e-12},
                                         Case{MeshKind::darts, 0.1, 1e-12}),
                         [](const testing::TestParamInfo<Case>& info) {
                           return std::string(vof::test::kind_name(info.param.kind)) +
                                  std::to_string(static_cast<int>(100 * info.param.courant));
                         });

// The reproducer of the issue: 16 x 16 unit grid, shift (0.5, 0.5) h.
TEST(CornerTransport, DiagonalHalfCellShiftOfTheIssueIsExact) {
  EXPECT_LE(translated_line_error(MeshKind::cartesian, {0.5 * h, 0.5 * h}, {0.3, 3 * h}), 1e-13);
}

}  // namespace
