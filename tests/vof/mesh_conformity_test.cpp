// Conformity of a mesh (libvof/src/topology/mesh_conformity.cpp): hanging
// nodes, duplicate nodes, crossing boundaries, elements inside others and
// folds are refused naming the nodes and elements in the caller's index
// base; conforming meshes of every kind -- holes, islands, separate parts,
// pinched nodes, non-convex elements, halos -- still pass.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "remap_test_meshes.hpp"
#include "vof/vof.h"

namespace {

using vof::test::MeshHandle;

// CSR arrays as a caller passes them, 0-based.
struct Arrays {
  std::vector<double> xy;
  std::vector<std::int64_t> offsets{0};
  std::vector<std::int64_t> nodes;

  std::int64_t n_nodes() const { return static_cast<std::int64_t>(xy.size() / 2); }
  std::int64_t n_elements() const { return static_cast<std::int64_t>(offsets.size()) - 1; }
  std::int64_t node(double x, double y) {
    xy.push_back(x);
    xy.push_back(y);
    return n_nodes() - 1;
  }
  void element(const std::vector<std::int64_t>& element) {
    nodes.insert(nodes.end(), element.begin(), element.end());
    offsets.push_back(static_cast<std::int64_t>(nodes.size()));
  }
  // Another mesh's nodes and elements added to this one (renumbered).
  void append(const Arrays& other) {
    const std::int64_t shift = n_nodes();
    xy.insert(xy.end(), other.xy.begin(), other.xy.end());
    for (std::size_t e = 0; e + 1 < other.offsets.size(); ++e) {
      std::vector<std::int64_t> element_nodes;
      for (auto k = other.offsets[e]; k < other.offsets[e + 1]; ++k) {
        element_nodes.push_back(other.nodes[static_cast<std::size_t>(k)] + shift);
      }
      element(element_nodes);
    }
  }
  Arrays one_based() const {
    Arrays m = *this;
    for (auto& o : m.offsets) ++o;
    for (auto& x : m.nodes) ++x;
    return m;
  }
};

// nx x ny quadrilaterals of size h from (x0, y0), row by row.
Arrays block(int nx, int ny, double h = 1.0, double x0 = 0.0, double y0 = 0.0) {
  Arrays m;
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) m.node(x0 + i * h, y0 + j * h);
  }
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const std::int64_t x = j * (nx + 1) + i;
      m.element({x, x + 1, x + nx + 2, x + nx + 1});
    }
  }
  return m;
}

// The message of vof_mesh_create, "" if the mesh is accepted.
std::string refusal(const Arrays& m, int base = 0, std::int64_t n_owned = -1) {
  const Arrays a = base == 1 ? m.one_based() : m;
  vof_mesh* mesh = nullptr;
  const vof_status status = vof_mesh_create(a.n_nodes(), a.xy.data(), a.n_elements(),
                                            n_owned < 0 ? a.n_elements() : n_owned, a.offsets.data(),
                                            a.nodes.data(), base, &mesh);
  const std::string message = vof_last_error_message();  // before vof_mesh_destroy clears it
  vof_mesh_destroy(&mesh);
  EXPECT_TRUE(status == VOF_SUCCESS || status == VOF_ERROR_INVALID_MESH) << message;
  return message;
}

MeshHandle create(const Arrays& m) {
  vof_mesh* mesh = nullptr;
  EXPECT_EQ(vof_mesh_create(m.n_nodes(), m.xy.data(), m.n_elements(), m.n_elements(), m.offsets.data(),
                            m.nodes.data(), 0, &mesh),
            VOF_SUCCESS)
      << vof_last_error_message();
  return MeshHandle(mesh);
}

// The message of vof_mesh_create_moved with the nodes at xy, "" if accepted.
std::string moved_refusal(const Arrays& m, const std::vector<double>& xy) {
  const MeshHandle mesh = create(m);
  vof_mesh* moved = nullptr;
  const vof_status status = vof_mesh_create_moved(mesh.mesh, xy.data(), &moved);
  const std::string message = vof_last_error_message();
  vof_mesh_destroy(&moved);
  EXPECT_TRUE(status == VOF_SUCCESS || status == VOF_ERROR_INVALID_MESH) << message;
  return message;
}

::testing::AssertionResult says(const std::string& message, const std::string& part) {
  if (message.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << message << "' does not say '" << part << "'";
}

// Two unit quads on the left (nodes 0-5) and a 1 x 2 quad on the right whose
// left edge, from node 5 (1, 2) to node 1 (1, 0), passes through node 3 (1, 1).
Arrays hanging_node(double middle_x = 1.0) {
  Arrays m;
  m.node(0, 0), m.node(1, 0), m.node(0, 1), m.node(middle_x, 1), m.node(0, 2), m.node(1, 2);
  m.node(2, 0), m.node(2, 2);
  m.element({0, 1, 3, 2});
  m.element({2, 3, 5, 4});
  m.element({1, 6, 7, 5});
  return m;
}

// n triangles around node 0 whose link nodes turn by `step` radians each,
// at radii growing by 10 % a node (so that no two coincide).
std::vector<double> fan_nodes(int n_link, double step) {
  std::vector<double> xy{0.0, 0.0};
  for (int i = 0; i < n_link; ++i) {
    const double r = 1.0 + 0.1 * i;
    xy.push_back(r * std::cos(step * i));
    xy.push_back(r * std::sin(step * i));
  }
  return xy;
}

Arrays fan(int n_triangles, bool closed, double step) {
  Arrays m;
  m.xy = fan_nodes(closed ? n_triangles : n_triangles + 1, step);
  const int n_link = closed ? n_triangles : n_triangles + 1;
  for (int i = 0; i < n_triangles; ++i) m.element({0, 1 + i, 1 + (i + 1) % n_link});
  return m;
}

// ------------------------------------------------------------------ refused

TEST(MeshConformity, HangingNodeIsRefusedNamingTheNodeAndTheEdge) {
  EXPECT_EQ(refusal(hanging_node()),
            "invalid mesh: node 3, at (1, 1), lies on the edge 5-1 of element 2: the mesh is not conforming "
            "(hanging node)");
  EXPECT_EQ(refusal(hanging_node(), 1),
            "invalid mesh: node 4, at (1, 1), lies on the edge 6-2 of element 3: the mesh is not conforming "
            "(hanging node)");
}

TEST(MeshConformity, BlockStandingOnTheMiddleOfAnEdgeIsAHangingNode) {
  Arrays m;
  m.node(0, 0), m.node(2, 0), m.node(2, 1), m.node(0, 1);
  m.node(0.5, 1), m.node(1.5, 1), m.node(1.5, 2), m.node(0.5, 2);
  m.element({0, 1, 2, 3});
  m.element({4, 5, 6, 7});
  const std::string message = refusal(m);
  EXPECT_TRUE(says(message, "lies on the edge 2-3 of element 0"));
  EXPECT_TRUE(says(message, "(hanging node)"));
}

TEST(MeshConformity, HangingNodeOneUlpOffTheEdgeIsAGapOrAnOverlapExactly) {
  // One ulp to the left: a sliver of a hole between the parts, which touch
  // at nodes 1 and 5 only (pinched nodes).
  EXPECT_TRUE(says(refusal(hanging_node(std::nextafter(1.0, 0.0))), "touches itself at node 1: its elements 0, 2"));
  // One ulp to the right: node 3 is inside element 2, and elements 0 and 2
  // overlap in a sliver of directions from node 1.
  const std::string message = refusal(hanging_node(std::nextafter(1.0, 2.0)), 1);
  EXPECT_TRUE(says(message, "the elements 1, 3 at boundary node 2 overlap"));
}

TEST(MeshConformity, DuplicateNodesAlongACommonSideAreRefused) {
  Arrays m;
  m.node(0, 0), m.node(1, 0), m.node(2, 0), m.node(0, 1), m.node(1, 1), m.node(2, 1);
  m.node(1, 0), m.node(1, 1);  // nodes 6 and 7: copies of 1 and 4
  m.element({0, 1, 4, 3});
  m.element({6, 2, 5, 7});
  const std::string message = refusal(m);
  EXPECT_TRUE(says(message, "node 1, at (1, 0), and node 6 are at the same point on the mesh boundary"));
  EXPECT_TRUE(says(message, "duplicate nodes"));
}

TEST(MeshConformity, CrossingTrianglesAreRefused) {
  Arrays m;
  m.node(0, 0), m.node(2, 0), m.node(0, 2);
  m.node(0.5, 0.5), m.node(3, 0.5), m.node(0.5, 3);
  m.element({0, 1, 2});
  m.element({3, 4, 5});
  EXPECT_EQ(refusal(m),
            "invalid mesh: the boundary edge 1-2 of element 0 crosses the boundary edge 3-4 of element 1: the "
            "elements overlap");
}

TEST(MeshConformity, TriangleInsideAnotherIsRefused) {
  Arrays m;
  m.node(0, 0), m.node(4, 0), m.node(0, 4);
  m.node(0.5, 0.5), m.node(1.5, 0.5), m.node(0.5, 1.5);
  m.element({0, 1, 2});
  m.element({3, 4, 5});
  EXPECT_EQ(refusal(m),
            "invalid mesh: boundary node 3, at (0.5, 0.5), lies inside element 0: the elements overlap (a part of "
            "the mesh lies inside another)");
  // Listed the other way round, the small triangle's loop is traced first.
  Arrays swapped;
  swapped.xy = m.xy;
  swapped.element({3, 4, 5});
  swapped.element({0, 1, 2});
  EXPECT_TRUE(says(refusal(swapped, 1), "boundary node 4, at (0.5, 0.5), lies inside element 2"));
}

TEST(MeshConformity, BlockInsideABlockIsRefused) {
  Arrays m = block(6, 6);
  m.append(block(2, 2, 0.5, 2.25, 2.25));
  EXPECT_TRUE(says(refusal(m), "lies inside element 14"));  // the block's element [2, 3] x [2, 3]
}

TEST(MeshConformity, TriangleInsideAnotherAtACommonNodeIsRefused) {
  Arrays m;
  m.node(0, 0), m.node(4, 0), m.node(0, 4), m.node(1, 0.5), m.node(0.5, 1);
  m.element({0, 1, 2});
  m.element({0, 3, 4});
  EXPECT_EQ(refusal(m),
            "invalid mesh: the elements 0, 1 at boundary node 0 overlap: some directions from the node lie in two of "
            "them (the mesh folds over itself there, or two of its parts overlap)");
}

TEST(MeshConformity, FanTurningTwiceIsRefused) {
  // Six triangles of 120 degrees around node 0 wind around it twice; their
  // outer edges cross.
  const std::string closed = refusal(fan(6, true, 2.0 * std::numbers::pi / 3.0));
  EXPECT_TRUE(says(closed, "crosses the boundary edge")) << closed;
  // Three triangles of 150 degrees at a boundary node: 450 degrees.
  const std::string open = refusal(fan(3, false, 5.0 * std::numbers::pi / 6.0));
  EXPECT_FALSE(open.empty());
}

TEST(MeshConformity, MovedMeshFoldingAroundANodeIsRefused) {
  // A hexagon of six triangles around node 0, moved so that its ring winds
  // twice around it: every triangle stays counter-clockwise (120 degrees).
  const Arrays hexagon = fan(6, true, std::numbers::pi / 3.0);
  EXPECT_EQ(refusal(hexagon), "");
  EXPECT_EQ(moved_refusal(hexagon, fan_nodes(6, 2.0 * std::numbers::pi / 3.0)),
            "invalid mesh: the elements 0, 1, 2, 3, 4, 5 around node 0 turn around it 2 times instead of once "
            "(winding number): the mesh folds over itself there");
  // Three triangles at a boundary node, 90 degrees each, moved to 150.
  const Arrays open = fan(3, false, std::numbers::pi / 2.0);
  EXPECT_EQ(refusal(open), "");
  EXPECT_TRUE(says(moved_refusal(open, fan_nodes(4, 5.0 * std::numbers::pi / 6.0)),
                   "the elements 0, 1, 2 at boundary node 0 overlap"));
  // Turned by half a turn as a whole, the mesh is still conforming.
  std::vector<double> turned = hexagon.xy;
  for (double& c : turned) c = -c;
  EXPECT_EQ(moved_refusal(hexagon, turned), "");
}

TEST(MeshConformity, HighValenceNodeWindingTwiceIsNamedWithAShortList) {
  const Arrays ring = fan(20, true, 2.0 * std::numbers::pi / 20.0);
  EXPECT_TRUE(says(moved_refusal(ring, fan_nodes(20, 4.0 * std::numbers::pi / 20.0)),
                   "the elements 0, 1, 2, 3, 4, 5, 6, 7, ... (20 in all) around node 0 turn around it 2 times"));
}

// ------------------------------------------------------------------ accepted

TEST(MeshConformity, CartesianPerturbedAndTriangleMeshesPass) {
  EXPECT_EQ(refusal(block(12, 7, 0.25)), "");
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  Arrays perturbed = block(9, 9);
  for (int j = 1; j < 9; ++j) {
    for (int i = 1; i < 9; ++i) {
      const auto x = static_cast<std::size_t>(j * 10 + i);
      perturbed.xy[2 * x] += jitter(rng);
      perturbed.xy[2 * x + 1] += jitter(rng);
    }
  }
  EXPECT_EQ(refusal(perturbed), "");
  Arrays triangles;
  triangles.xy = perturbed.xy;
  for (std::size_t e = 0; e + 1 < perturbed.offsets.size(); ++e) {
    const std::int64_t* q = &perturbed.nodes[static_cast<std::size_t>(perturbed.offsets[e])];
    if (e % 2 == 0) triangles.element({q[0], q[1], q[2]}), triangles.element({q[0], q[2], q[3]});
    else triangles.element({q[0], q[1], q[3]}), triangles.element({q[1], q[2], q[3]});
  }
  EXPECT_EQ(refusal(triangles), "");
  EXPECT_EQ(refusal(fan(2000, true, 2.0 * std::numbers::pi / 2000.0)), "");
}

// nr x nt quadrilaterals between radii 1 and 2 around (cx, cy).
Arrays annulus(int nr, int nt, double cx = 0.0, double cy = 0.0) {
  Arrays m;
  for (int j = 0; j <= nr; ++j) {
    for (int i = 0; i < nt; ++i) {
      const double r = 1.0 + static_cast<double>(j) / nr, angle = 2.0 * std::numbers::pi * i / nt;
      m.node(cx + r * std::cos(angle), cy + r * std::sin(angle));
    }
  }
  for (int j = 0; j < nr; ++j) {
    for (int i = 0; i < nt; ++i) {
      const std::int64_t a = j * nt + i, b = j * nt + (i + 1) % nt;
      m.element({a, a + nt, b + nt, b});
    }
  }
  return m;
}

TEST(MeshConformity, HolesIslandsAndSeparatePartsPass) {
  EXPECT_EQ(refusal(annulus(3, 24)), "");
  Arrays island = annulus(3, 24);
  island.append(block(2, 2, 0.4, -0.4, -0.4));  // inside the hole, touching nothing
  EXPECT_EQ(refusal(island), "");
  Arrays two = block(3, 3);
  two.append(block(2, 4, 0.5, 5.0, -1.0));
  EXPECT_EQ(refusal(two), "");
  Arrays far = block(2, 2);
  far.append(block(2, 2, 1.0, 1e12, 3e11));  // parts far apart for their edges: a coarser grid
  EXPECT_EQ(refusal(far), "");
}

// Blocks A = [0, 3]^2 and B = [3, 6]^2 touching at their corner (3, 3), the
// node they share (node 15 of A, node 0 of B).
Arrays pinched_blocks() {
  Arrays m = block(3, 3);
  const Arrays b = block(3, 3, 1.0, 3.0, 3.0);
  const std::int64_t shift = m.n_nodes() - 1;  // B's node 0 is A's node 15
  for (std::size_t k = 2; k < b.xy.size(); ++k) m.xy.push_back(b.xy[k]);
  for (std::size_t e = 0; e + 1 < b.offsets.size(); ++e) {
    std::vector<std::int64_t> element_nodes;
    for (auto k = b.offsets[e]; k < b.offsets[e + 1]; ++k) {
      const std::int64_t x = b.nodes[static_cast<std::size_t>(k)];
      element_nodes.push_back(x == 0 ? 15 : x + shift);
    }
    m.element(element_nodes);
  }
  return m;
}

// A pinched node is refused: the remap would cover the outside next to it
// with the boundary ghosts of both blocks (the corner transport takes the
// elements around the node and their ghosts), so that the material of B
// would enter A's corner element across A's own boundary edges.
TEST(MeshConformity, PinchedNodesOnTheDomainBoundaryAreRefused) {
  EXPECT_EQ(refusal(pinched_blocks(), 1),
            "invalid mesh: the mesh boundary touches itself at node 16: its elements 9, 10 form 2 groups meeting only "
            "at the node (a pinched node), where the remap would take the outside of one group for the other's; join "
            "the groups by elements around the node, or move them apart");
  // A 3 x 3 block without its centre and its top right element: the hole
  // touches the notch at node 10 (2, 2), where one boundary loop meets itself.
  Arrays notched;
  const Arrays full = block(3, 3);
  notched.xy = full.xy;
  for (std::int64_t e : {0, 1, 2, 3, 5, 6, 7}) {
    notched.element({full.nodes.begin() + full.offsets[static_cast<std::size_t>(e)],
                     full.nodes.begin() + full.offsets[static_cast<std::size_t>(e) + 1]});
  }
  EXPECT_TRUE(says(refusal(notched), "touches itself at node 10: its elements 4, 6"));
  // Four triangles meeting at their apex, each its own group.
  Arrays star;
  star.node(0, 0);
  for (int k = 0; k < 4; ++k) {
    const double a = std::numbers::pi / 2.0 * k;
    const std::int64_t p = star.node(std::cos(a), std::sin(a));
    const std::int64_t q = star.node(std::cos(a + 0.5), std::sin(a + 0.5));
    star.element({0, p, q});
  }
  EXPECT_TRUE(says(refusal(star), "touches itself at node 0: its elements 0, 1, 2, 3 form 4 groups"));
  // Apart by a gap, the blocks are two parts of one mesh.
  Arrays apart = block(3, 3);
  apart.append(block(3, 3, 1.0, 3.0 + 1e-9, 3.0));
  EXPECT_EQ(refusal(apart), "");
}

TEST(MeshConformity, NonConvexElementsPass) {
  // A square cut along (0, 0) - (1.5, 1) - (2, 2): a non-convex quadrilateral
  // (reflex at (1.5, 1)) and a convex one.
  Arrays dart;
  dart.node(0, 0), dart.node(2, 0), dart.node(2, 2), dart.node(0, 2), dart.node(1.5, 1);
  dart.element({0, 1, 2, 4});
  dart.element({0, 4, 2, 3});
  EXPECT_EQ(refusal(dart), "");
  // An L-shaped hexagon and the square in its notch: the corners at the
  // interior node (1, 1) are 270 (reflex) and 90 degrees.
  Arrays l_shape;
  l_shape.node(0, 0), l_shape.node(2, 0), l_shape.node(2, 1), l_shape.node(1, 1), l_shape.node(1, 2);
  l_shape.node(0, 2), l_shape.node(2, 2);
  l_shape.element({0, 1, 2, 3, 4, 5});
  l_shape.element({3, 2, 6, 4});
  EXPECT_EQ(refusal(l_shape), "");
  Arrays arrows;  // chevron rows: every element has a reflex corner
  for (int j = 0; j <= 3; ++j) {
    for (int i = 0; i <= 4; ++i) arrows.node(i, j + (i % 2 == 1 ? 0.6 : 0.0));
  }
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i + 2 <= 4; i += 2) {
      const std::int64_t x = j * 5 + i;
      arrows.element({x, x + 1, x + 2, x + 7, x + 6, x + 5});
    }
  }
  EXPECT_EQ(refusal(arrows), "");
}

TEST(MeshConformity, HaloFrontierCountsAsBoundary) {
  // Columns 0-1 owned, column 2 the halo: the frontier closes the loop.
  const Arrays m = block(3, 2);
  Arrays ordered;
  ordered.xy = m.xy;
  for (std::int64_t e : {0, 1, 3, 4, 2, 5}) {
    ordered.element({m.nodes.begin() + m.offsets[static_cast<std::size_t>(e)],
                     m.nodes.begin() + m.offsets[static_cast<std::size_t>(e) + 1]});
  }
  EXPECT_EQ(refusal(ordered, 0, 4), "");
  // Halo elements 2 and 3 meet at node 7 (3, 1) only, on the frontier: no
  // boundary ghosts there, the pinch is allowed; owned, it is refused.
  Arrays pinched_halo;
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{
           {0, 0}, {1, 0}, {2, 0}, {3, 0}, {0, 1}, {1, 1}, {2, 1}, {3, 1}, {4, 1}, {4, 2}, {3, 2}}) {
    pinched_halo.node(x, y);
  }
  for (const std::vector<std::int64_t>& e : {std::vector<std::int64_t>{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6},
                                             {7, 8, 9, 10}}) {
    pinched_halo.element(e);
  }
  EXPECT_EQ(refusal(pinched_halo, 0, 2), "");
  EXPECT_TRUE(says(refusal(pinched_halo, 0, 4), "touches itself at node 7: its elements 2, 3"));
  // A halo element inside an owned one is refused like any other.
  Arrays inside = block(1, 1, 4.0);
  inside.append(block(1, 1, 1.0, 1.0, 1.0));
  EXPECT_TRUE(says(refusal(inside, 1, 1), "boundary node 5, at (1, 1), lies inside element 1"));
}

}  // namespace
