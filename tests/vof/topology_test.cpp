// Mesh topology (Sect. 5.2, Alg. 3 and Alg. 4) through the C API and the C++
// class: every mesh is checked against a brute-force O(N^2) oracle computed
// straight from the definitions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <numbers>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "geometry/polygon_area.hpp"
#include "topology/index_array.hpp"
#include "topology/mesh.hpp"
#include "vof/vof.h"

namespace {

// ------------------------------------------------------------------ inputs

// CSR arrays as a caller passes them (0-based unless shifted).
struct MeshArrays {
  std::vector<double> xy;
  std::vector<std::int64_t> offsets{0};
  std::vector<std::int64_t> nodes;

  std::int64_t n_nodes() const { return static_cast<std::int64_t>(xy.size() / 2); }
  std::int64_t n_elements() const { return static_cast<std::int64_t>(offsets.size()) - 1; }
  std::int64_t add_node(double x, double y) {
    xy.push_back(x);
    xy.push_back(y);
    return n_nodes() - 1;
  }
  void add_element(const std::vector<std::int64_t>& element) {
    nodes.insert(nodes.end(), element.begin(), element.end());
    offsets.push_back(static_cast<std::int64_t>(nodes.size()));
  }
  std::vector<std::int64_t> element(std::int64_t e) const {
    return {nodes.begin() + offsets[static_cast<std::size_t>(e)],
            nodes.begin() + offsets[static_cast<std::size_t>(e) + 1]};
  }
  // The same mesh with every index (node numbers and offsets) plus one.
  MeshArrays one_based() const {
    MeshArrays m = *this;
    for (auto& o : m.offsets) ++o;
    for (auto& x : m.nodes) ++x;
    return m;
  }
};

// nx x ny quadrilaterals on the grid xs x ys, row by row, counter-clockwise.
MeshArrays structured_quads(const std::vector<double>& xs, const std::vector<double>& ys) {
  MeshArrays m;
  for (double y : ys) {
    for (double x : xs) m.add_node(x, y);
  }
  const auto row = static_cast<std::int64_t>(xs.size());
  for (std::int64_t j = 0; j + 1 < static_cast<std::int64_t>(ys.size()); ++j) {
    for (std::int64_t i = 0; i + 1 < row; ++i) {
      const std::int64_t x = j * row + i;
      m.add_element({x, x + 1, x + row + 1, x + row});
    }
  }
  return m;
}

std::vector<double> uniform(int n) {
  std::vector<double> v(static_cast<std::size_t>(n) + 1);
  std::iota(v.begin(), v.end(), 0.0);
  return v;
}

// A perturbed nx x ny grid split into triangles by random diagonals, with the
// nodes renumbered at random, the elements shuffled and each element's
// starting node rotated at random.
MeshArrays random_triangles(int nx, int ny, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.25, 0.25);
  const int n_np = (nx + 1) * (ny + 1);
  std::vector<std::int64_t> number(static_cast<std::size_t>(n_np));
  std::iota(number.begin(), number.end(), 0);
  std::shuffle(number.begin(), number.end(), rng);
  std::vector<double> xy(2 * static_cast<std::size_t>(n_np));
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      const auto x = static_cast<std::size_t>(number[static_cast<std::size_t>(j * (nx + 1) + i)]);
      const bool inner_x = i > 0 && i < nx, inner_y = j > 0 && j < ny;
      xy[2 * x] = i + (inner_x ? jitter(rng) : 0.0);
      xy[2 * x + 1] = j + (inner_y ? jitter(rng) : 0.0);
    }
  }
  std::vector<std::vector<std::int64_t>> triangles;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      auto n = [&](int di, int dj) { return number[static_cast<std::size_t>((j + dj) * (nx + 1) + i + di)]; };
      if (rng() % 2 == 0) {
        triangles.push_back({n(0, 0), n(1, 0), n(1, 1)});
        triangles.push_back({n(0, 0), n(1, 1), n(0, 1)});
      } else {
        triangles.push_back({n(0, 0), n(1, 0), n(0, 1)});
        triangles.push_back({n(1, 0), n(1, 1), n(0, 1)});
      }
    }
  }
  std::shuffle(triangles.begin(), triangles.end(), rng);
  MeshArrays m;
  m.xy = xy;
  for (auto& t : triangles) {
    std::rotate(t.begin(), t.begin() + rng() % 3, t.end());
    m.add_element(t);
  }
  return m;
}

// Reads the libvof mesh text format described in data/meshes/README.md.
MeshArrays read_mesh_file(const std::string& path) {
  std::ifstream file(path);
  EXPECT_TRUE(file.good()) << "cannot open " << path;
  std::stringstream content;
  for (std::string line; std::getline(file, line);) {
    if (!line.empty() && line[0] != '#') content << line << '\n';
  }
  MeshArrays m;
  std::string keyword;
  std::int64_t n = 0;
  content >> keyword >> n;
  EXPECT_EQ(keyword, "nodes");
  for (std::int64_t i = 0; i < n; ++i) {
    double x = 0, y = 0;
    content >> x >> y;
    m.add_node(x, y);
  }
  content >> keyword >> n;
  EXPECT_EQ(keyword, "elements");
  for (std::int64_t e = 0; e < n; ++e) {
    std::int64_t size = 0;
    content >> size;
    std::vector<std::int64_t> element(static_cast<std::size_t>(size));
    for (auto& x : element) content >> x;
    m.add_element(element);
  }
  EXPECT_FALSE(content.fail()) << "malformed mesh file " << path;
  return m;
}

// ------------------------------------------------------------------ oracle

// The topology straight from the definitions, 0-based, by O(N^2) searches.
struct Topology {
  std::vector<std::vector<std::int64_t>> node_elements;
  std::vector<std::int64_t> adjacent;  // laid out like the element nodes
  std::vector<std::vector<std::int64_t>> corner_neighbours;
  std::vector<std::int64_t> boundary_elements;
  std::vector<std::int32_t> boundary_local_edges;
};

Topology brute_force_topology(const MeshArrays& m, std::int64_t n_owned) {
  Topology t;
  for (std::int64_t x = 0; x < m.n_nodes(); ++x) {
    t.node_elements.emplace_back();
    for (std::int64_t e = 0; e < m.n_elements(); ++e) {
      const auto element = m.element(e);
      if (std::find(element.begin(), element.end(), x) != element.end()) t.node_elements.back().push_back(e);
    }
  }
  for (std::int64_t e = 0; e < m.n_elements(); ++e) {
    const auto element = m.element(e);
    const auto n = element.size();
    for (std::size_t i = 0; i < n; ++i) {
      std::int64_t found = e < n_owned ? VOF_NO_ELEMENT : VOF_HALO_FRONTIER;
      for (std::int64_t f = 0; f < m.n_elements(); ++f) {
        const auto other = m.element(f);
        for (std::size_t j = 0; j < other.size() && f != e; ++j) {
          if (other[j] == element[(i + 1) % n] && other[(j + 1) % other.size()] == element[i]) found = f;
        }
      }
      t.adjacent.push_back(found);
      if (found == VOF_NO_ELEMENT) {
        t.boundary_elements.push_back(e);
        t.boundary_local_edges.push_back(static_cast<std::int32_t>(i));
      }
    }
  }
  for (std::int64_t e = 0; e < m.n_elements(); ++e) {
    const auto element = m.element(e);
    const auto begin = t.adjacent.begin() + m.offsets[static_cast<std::size_t>(e)];
    const auto end = t.adjacent.begin() + m.offsets[static_cast<std::size_t>(e) + 1];
    t.corner_neighbours.emplace_back();
    for (std::int64_t f = 0; f < m.n_elements(); ++f) {
      const auto other = m.element(f);
      const bool shares_node = std::any_of(element.begin(), element.end(), [&](std::int64_t x) {
        return std::find(other.begin(), other.end(), x) != other.end();
      });
      if (f != e && shares_node && std::find(begin, end, f) == end) t.corner_neighbours.back().push_back(f);
    }
  }
  return t;
}

// ------------------------------------------------------------------ C API helpers

vof_mesh* create(const MeshArrays& m, std::int64_t n_owned, int base) {
  vof_mesh* mesh = nullptr;
  const vof_status status = vof_mesh_create(m.n_nodes(), m.xy.data(), m.n_elements(), n_owned,
                                            m.offsets.data(), m.nodes.data(), base, &mesh);
  EXPECT_EQ(status, VOF_SUCCESS) << vof_last_error_message();
  EXPECT_STREQ(vof_last_error_message(), "");
  return mesh;
}

struct MeshDeleter {
  void operator()(vof_mesh* mesh) const { vof_mesh_destroy(&mesh); }
};
using MeshHandle = std::unique_ptr<vof_mesh, MeshDeleter>;

// Everything the C API reports about a mesh, as returned (in index base).
struct Reported {
  std::int64_t n_nodes = 0, n_elements = 0, n_owned = 0, n_connectivity = 0, n_boundary = 0;
  std::vector<std::int64_t> node_element_offsets, node_elements, adjacent;
  std::vector<std::int64_t> corner_offsets, corners;
  std::vector<std::int64_t> boundary_elements;
  std::vector<std::int32_t> boundary_local_edges;
};

Reported report(const vof_mesh* mesh) {
  Reported r;
  EXPECT_EQ(vof_mesh_sizes(mesh, &r.n_nodes, &r.n_elements, &r.n_owned, &r.n_connectivity, &r.n_boundary),
            VOF_SUCCESS);
  r.node_element_offsets.resize(static_cast<std::size_t>(r.n_nodes) + 1);
  r.node_elements.resize(static_cast<std::size_t>(r.n_connectivity));
  EXPECT_EQ(vof_mesh_node_elements(mesh, r.node_element_offsets.data(), r.node_elements.data()), VOF_SUCCESS);
  r.adjacent.resize(static_cast<std::size_t>(r.n_connectivity));
  EXPECT_EQ(vof_mesh_edge_neighbours(mesh, r.adjacent.data()), VOF_SUCCESS);
  std::int64_t n_corners = -1;
  const vof_status query = vof_mesh_corner_neighbours(mesh, 0, nullptr, nullptr, &n_corners);
  EXPECT_EQ(query, n_corners > 0 ? VOF_ERROR_BUFFER_TOO_SMALL : VOF_SUCCESS);
  r.corner_offsets.resize(static_cast<std::size_t>(r.n_elements) + 1);
  r.corners.resize(static_cast<std::size_t>(n_corners));
  std::int64_t written = -1;
  EXPECT_EQ(vof_mesh_corner_neighbours(mesh, n_corners, r.corner_offsets.data(), r.corners.data(), &written),
            VOF_SUCCESS);
  EXPECT_EQ(written, n_corners);
  r.boundary_elements.resize(static_cast<std::size_t>(r.n_boundary));
  r.boundary_local_edges.resize(static_cast<std::size_t>(r.n_boundary));
  EXPECT_EQ(vof_mesh_boundary_edges(mesh, r.boundary_elements.data(), r.boundary_local_edges.data()),
            VOF_SUCCESS);
  return r;
}

// The oracle in CSR form, shifted to the index base.
void expect_matches_oracle(const vof_mesh* mesh, const MeshArrays& m, std::int64_t n_owned, int base) {
  const Topology t = brute_force_topology(m, n_owned);
  const Reported r = report(mesh);
  EXPECT_EQ(r.n_nodes, m.n_nodes());
  EXPECT_EQ(r.n_elements, m.n_elements());
  EXPECT_EQ(r.n_owned, n_owned);
  EXPECT_EQ(r.n_connectivity, static_cast<std::int64_t>(m.nodes.size()));

  std::vector<std::int64_t> offsets{base}, entries;
  for (const auto& list : t.node_elements) {
    for (auto e : list) entries.push_back(e + base);
    offsets.push_back(static_cast<std::int64_t>(entries.size()) + base);
  }
  EXPECT_EQ(r.node_element_offsets, offsets);
  EXPECT_EQ(r.node_elements, entries);

  std::vector<std::int64_t> adjacent = t.adjacent;
  for (auto& a : adjacent) a = a >= 0 ? a + base : a;
  EXPECT_EQ(r.adjacent, adjacent);

  offsets = {base};
  entries.clear();
  for (const auto& list : t.corner_neighbours) {
    for (auto e : list) entries.push_back(e + base);
    offsets.push_back(static_cast<std::int64_t>(entries.size()) + base);
  }
  EXPECT_EQ(r.corner_offsets, offsets);
  EXPECT_EQ(r.corners, entries);

  std::vector<std::int64_t> boundary_elements = t.boundary_elements;
  std::vector<std::int32_t> boundary_local_edges = t.boundary_local_edges;
  for (auto& e : boundary_elements) e += base;
  for (auto& i : boundary_local_edges) i += base;
  EXPECT_EQ(r.n_boundary, static_cast<std::int64_t>(boundary_elements.size()));
  EXPECT_EQ(r.boundary_elements, boundary_elements);
  EXPECT_EQ(r.boundary_local_edges, boundary_local_edges);
}

vof::Mesh make_mesh(const MeshArrays& m, std::int64_t n_owned, int base = 0) {
  std::vector<vof::Vec2> points;
  points.reserve(m.xy.size() / 2);
  for (std::size_t i = 0; i < m.xy.size(); i += 2) points.push_back({m.xy[i], m.xy[i + 1]});
  return vof::Mesh(points, n_owned, m.offsets, m.nodes, base);
}

std::vector<double> ghost_polygon(const vof_mesh* mesh, std::int64_t ghost) {
  std::int64_t n = 0;
  EXPECT_EQ(vof_mesh_ghost_polygon(mesh, ghost, 0, nullptr, &n), VOF_ERROR_BUFFER_TOO_SMALL);
  std::vector<double> xy(2 * static_cast<std::size_t>(n));
  EXPECT_EQ(vof_mesh_ghost_polygon(mesh, ghost, n, xy.data(), &n), VOF_SUCCESS) << vof_last_error_message();
  return xy;
}

double area_of(const std::vector<double>& xy) {
  std::vector<vof::Vec2> polygon;
  for (std::size_t i = 0; i < xy.size(); i += 2) polygon.push_back({xy[i], xy[i + 1]});
  return vof::signed_area(polygon);
}

std::vector<double> element_polygon(const MeshArrays& m, std::int64_t e) {
  std::vector<double> xy;
  for (auto x : m.element(e)) {
    xy.push_back(m.xy[2 * static_cast<std::size_t>(x)]);
    xy.push_back(m.xy[2 * static_cast<std::size_t>(x) + 1]);
  }
  return xy;
}

// ------------------------------------------------------------------ storage

TEST(IndexArray, UsesFourBytesWhileValuesFitInInt32) {
  vof::IndexArray a(3, std::numeric_limits<std::int32_t>::max());
  EXPECT_FALSE(a.wide());
  a.set(0, std::numeric_limits<std::int32_t>::max());
  a.set(1, VOF_HALO_FRONTIER);
  EXPECT_EQ(a[0], std::numeric_limits<std::int32_t>::max());
  EXPECT_EQ(a[1], VOF_HALO_FRONTIER);
  EXPECT_EQ(a[2], 0);
  EXPECT_EQ(a.memory_bytes(), 3 * sizeof(std::int32_t));
}

TEST(IndexArray, UsesEightBytesBeyondInt32) {
  vof::IndexArray a(2, std::int64_t{1} << 40);
  EXPECT_TRUE(a.wide());
  a.set(0, std::int64_t{1} << 40);
  a.set(1, VOF_NO_ELEMENT);
  EXPECT_EQ(a[0], std::int64_t{1} << 40);
  EXPECT_EQ(a[1], VOF_NO_ELEMENT);
  EXPECT_EQ(a.memory_bytes(), 2 * sizeof(std::int64_t));
  vof::IndexRange range(a, 1, 1);
  EXPECT_EQ(range.size(), 1u);
  EXPECT_EQ(*range.begin(), VOF_NO_ELEMENT);
}

TEST(MeshStorage, QuadMeshTakesFourByteIndices) {
  const MeshArrays m = structured_quads(uniform(100), uniform(100));
  const vof::Mesh mesh = make_mesh(m, m.n_elements());
  const std::size_t n_np = 101 * 101, n_el = 100 * 100, n_conn = 4 * n_el, n_boundary = 400;
  const std::size_t expected = sizeof(vof::Mesh) + 16 * n_np                  // coordinates
                               + 4 * (n_el + 1) + 4 * n_conn                   // element CSR
                               + 4 * (n_np + 1) + 4 * n_conn                   // Alg. 3 CSR
                               + 4 * n_conn                                    // adj(e, I)
                               + 4 * n_boundary + 4 * n_boundary;              // boundary edges
  EXPECT_EQ(mesh.memory_bytes(), expected);
  EXPECT_LT(static_cast<double>(mesh.memory_bytes()) / n_el, 74.0);
}

// ------------------------------------------------------------------ topology

TEST(MeshTopology, StructuredQuadsMatchTheGridNumbering) {
  const int nx = 7, ny = 5;
  const MeshArrays m = structured_quads(uniform(nx), uniform(ny));
  const MeshHandle mesh(create(m, m.n_elements(), 0));
  expect_matches_oracle(mesh.get(), m, m.n_elements(), 0);

  // The grid gives adj(e, I) in closed form: edges 0..3 = bottom, right,
  // top, left.
  const vof::Mesh cxx = make_mesh(m, m.n_elements());
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const std::int64_t e = j * nx + i;
      EXPECT_EQ(cxx.adj(e, 0), j > 0 ? e - nx : VOF_NO_ELEMENT);
      EXPECT_EQ(cxx.adj(e, 1), i < nx - 1 ? e + 1 : VOF_NO_ELEMENT);
      EXPECT_EQ(cxx.adj(e, 2), j < ny - 1 ? e + nx : VOF_NO_ELEMENT);
      EXPECT_EQ(cxx.adj(e, 3), i > 0 ? e - 1 : VOF_NO_ELEMENT);
      std::vector<std::int64_t> corners;
      cxx.corner_neighbours(e, corners);
      std::vector<std::int64_t> expected;
      if (i > 0 && j > 0) expected.push_back(e - nx - 1);
      if (i < nx - 1 && j > 0) expected.push_back(e - nx + 1);
      if (i > 0 && j < ny - 1) expected.push_back(e + nx - 1);
      if (i < nx - 1 && j < ny - 1) expected.push_back(e + nx + 1);
      EXPECT_EQ(corners, expected) << "element " << e;
    }
  }
  EXPECT_EQ(cxx.n_boundary_edges(), 2 * (nx + ny));
}

TEST(MeshTopology, RandomTriangleMeshesMatchTheOracle) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const MeshArrays m = random_triangles(9, 7, seed);
    const MeshHandle mesh(create(m, m.n_elements(), 0));
    expect_matches_oracle(mesh.get(), m, m.n_elements(), 0);
  }
}

TEST(MeshTopology, MixedMeshFromFileMatchesTheOracle) {
  const MeshArrays m = read_mesh_file(std::string(VOF_TEST_DATA_DIR) + "/meshes/mixed_tri_quad_pentagon.mesh");
  ASSERT_EQ(m.n_elements(), 18);
  std::vector<int> sizes;
  double area = 0.0;
  for (std::int64_t e = 0; e < m.n_elements(); ++e) {
    sizes.push_back(static_cast<int>(m.element(e).size()));
    area += area_of(element_polygon(m, e));
  }
  for (int n : {3, 4, 5, 6}) EXPECT_NE(std::find(sizes.begin(), sizes.end(), n), sizes.end()) << n << "-gon";
  EXPECT_EQ(area, 18.5);  // no gaps, no overlaps (dyadic coordinates: exact)

  const MeshHandle mesh(create(m, m.n_elements(), 0));
  expect_matches_oracle(mesh.get(), m, m.n_elements(), 0);
  // Element 14 contains both nodes of edge 10-20 (not consecutively): it is
  // a corner neighbour of element 12, whose edge 3 is shared with 13 only.
  const vof::Mesh cxx = make_mesh(m, m.n_elements());
  EXPECT_EQ(cxx.adj(12, 3), 13);
  EXPECT_EQ(cxx.adj(13, 0), 12);
  std::vector<std::int64_t> corners;
  cxx.corner_neighbours(12, corners);
  EXPECT_NE(std::find(corners.begin(), corners.end(), 14), corners.end());
}

TEST(MeshTopology, HighValenceFanIsMatchedExactly) {
  // 2000 triangles around node 0: Alg. 4 must not depend on the valence.
  const int n = 2000;
  MeshArrays m;
  m.add_node(0.0, 0.0);
  for (int i = 0; i < n; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / n;
    m.add_node(std::cos(angle), std::sin(angle));
  }
  for (int i = 0; i < n; ++i) m.add_element({0, 1 + i, 1 + (i + 1) % n});
  const vof::Mesh mesh = make_mesh(m, m.n_elements());
  for (int e = 0; e < n; ++e) {
    EXPECT_EQ(mesh.adj(e, 0), (e + n - 1) % n);
    EXPECT_EQ(mesh.adj(e, 1), VOF_NO_ELEMENT);
    EXPECT_EQ(mesh.adj(e, 2), (e + 1) % n);
  }
  EXPECT_EQ(mesh.node_elements(0).size(), static_cast<std::size_t>(n));
  std::vector<std::int64_t> corners;
  mesh.corner_neighbours(0, corners);
  EXPECT_EQ(corners.size(), static_cast<std::size_t>(n - 3));
}

TEST(MeshTopology, OneBasedInputGivesTheSameTopologyShiftedByOne) {
  const MeshArrays m = random_triangles(6, 5, 42);
  const MeshHandle zero(create(m, m.n_elements(), 0));
  const MeshHandle one(create(m.one_based(), m.n_elements(), 1));
  expect_matches_oracle(one.get(), m, m.n_elements(), 1);
  const Reported r0 = report(zero.get()), r1 = report(one.get());
  auto shifted = [](std::vector<std::int64_t> v) {
    for (auto& x : v) x = x >= 0 ? x + 1 : x;
    return v;
  };
  EXPECT_EQ(r1.node_element_offsets, shifted(r0.node_element_offsets));
  EXPECT_EQ(r1.node_elements, shifted(r0.node_elements));
  EXPECT_EQ(r1.adjacent, shifted(r0.adjacent));
  EXPECT_EQ(r1.corner_offsets, shifted(r0.corner_offsets));
  EXPECT_EQ(r1.corners, shifted(r0.corners));
  EXPECT_EQ(r1.boundary_elements, shifted(r0.boundary_elements));
  for (std::size_t g = 0; g < r0.boundary_local_edges.size(); ++g) {
    EXPECT_EQ(r1.boundary_local_edges[g], r0.boundary_local_edges[g] + 1);
    EXPECT_EQ(ghost_polygon(one.get(), static_cast<std::int64_t>(g) + 1),
              ghost_polygon(zero.get(), static_cast<std::int64_t>(g)));
  }
}

TEST(MeshTopology, HaloElementsCompleteTheNeighbourhoodAndEndInTheFrontier) {
  // A 4 x 3 block: columns 0-2 owned, column 3 the halo (listed last); the
  // domain continues to the right beyond the halo.
  const int nx = 4, ny = 3;
  const MeshArrays grid = structured_quads(uniform(nx), uniform(ny));
  MeshArrays m;
  m.xy = grid.xy;
  std::vector<std::int64_t> halo;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      if (i < nx - 1) m.add_element(grid.element(j * nx + i));
    }
    halo.push_back(j * nx + nx - 1);
  }
  for (auto e : halo) m.add_element(grid.element(e));
  const std::int64_t n_owned = (nx - 1) * ny;
  const MeshHandle mesh(create(m, n_owned, 0));
  expect_matches_oracle(mesh.get(), m, n_owned, 0);

  const vof::Mesh cxx = make_mesh(m, n_owned);
  for (int j = 0; j < ny; ++j) {
    const std::int64_t owned_at_cut = j * (nx - 1) + nx - 2;
    const std::int64_t h = n_owned + j;
    EXPECT_EQ(cxx.adj(owned_at_cut, 1), h);
    EXPECT_EQ(cxx.adj(h, 3), owned_at_cut);
    EXPECT_EQ(cxx.adj(h, 1), VOF_HALO_FRONTIER);
    EXPECT_EQ(cxx.adj(h, 0), j > 0 ? h - 1 : VOF_HALO_FRONTIER);
    EXPECT_EQ(cxx.adj(h, 2), j < ny - 1 ? h + 1 : VOF_HALO_FRONTIER);
  }
  // Ghosts only on the physical boundary of owned elements: left 3, bottom 3, top 3.
  EXPECT_EQ(cxx.n_boundary_edges(), 9);
}

TEST(MeshTopology, NextAndPrevArePermutationsInTheIndexBase) {
  MeshArrays m;
  for (int i = 0; i < 5; ++i) m.add_node(std::cos(2 * std::numbers::pi * i / 5), std::sin(2 * std::numbers::pi * i / 5));
  m.add_element({0, 1, 2, 3, 4});
  for (int base : {0, 1}) {
    const MeshHandle mesh(create(base ? m.one_based() : m, 1, base));
    for (int i = 0; i < 5; ++i) {
      std::int32_t next = -9, prev = -9;
      ASSERT_EQ(vof_mesh_local_next_prev(mesh.get(), base, i + base, &next, &prev), VOF_SUCCESS);
      EXPECT_EQ(next, (i + 1) % 5 + base);
      EXPECT_EQ(prev, (i + 4) % 5 + base);
    }
    std::int32_t next = -9, prev = -9;
    EXPECT_EQ(vof_mesh_local_next_prev(mesh.get(), base, 5 + base, &next, &prev), VOF_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(vof_mesh_local_next_prev(mesh.get(), base - 1, base, &next, &prev), VOF_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(vof_mesh_local_next_prev(mesh.get(), 1 + base, base, &next, &prev), VOF_ERROR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(vof_last_error_message()).find("element"), std::string::npos);
    EXPECT_EQ(next, -9);
  }
}

TEST(MeshTopology, EmptyMeshIsValid) {
  const std::int64_t offsets[1] = {0};
  vof_mesh* mesh = nullptr;
  ASSERT_EQ(vof_mesh_create(0, nullptr, 0, 0, offsets, nullptr, 0, &mesh), VOF_SUCCESS);
  std::int64_t sizes[5] = {-1, -1, -1, -1, -1};
  EXPECT_EQ(vof_mesh_sizes(mesh, &sizes[0], &sizes[1], &sizes[2], &sizes[3], &sizes[4]), VOF_SUCCESS);
  for (auto s : sizes) EXPECT_EQ(s, 0);
  std::int64_t n_total = -1;
  EXPECT_EQ(vof_mesh_corner_neighbours(mesh, 0, nullptr, nullptr, &n_total), VOF_SUCCESS);
  EXPECT_EQ(n_total, 0);
  EXPECT_EQ(vof_mesh_destroy(&mesh), VOF_SUCCESS);
}

// ------------------------------------------------------------------ ghosts

TEST(BoundaryGhosts, CarryTheValueOfTheElementTheyMirror) {
  const MeshArrays m = random_triangles(5, 4, 7);
  const MeshHandle mesh(create(m, m.n_elements(), 0));
  const Reported r = report(mesh.get());
  std::vector<double> values(static_cast<std::size_t>(m.n_elements()));
  for (std::size_t e = 0; e < values.size(); ++e) values[e] = 0.25 + 1.5 * static_cast<double>(e);
  std::vector<double> ghosts(static_cast<std::size_t>(r.n_boundary), -1.0);
  ASSERT_EQ(vof_mesh_ghost_values(mesh.get(), values.data(), ghosts.data()), VOF_SUCCESS);
  ASSERT_EQ(r.n_boundary, 2 * (5 + 4));
  for (std::size_t g = 0; g < ghosts.size(); ++g) {
    EXPECT_EQ(ghosts[g], values[static_cast<std::size_t>(r.boundary_elements[g])]);
  }
}

TEST(BoundaryGhosts, AxisAlignedEdgesMirrorExactly) {
  const std::vector<double> xs{0.0, 0.5, 1.25, 3.0}, ys{-1.0, 0.75, 2.0};
  const MeshArrays m = structured_quads(xs, ys);
  const MeshHandle mesh(create(m, m.n_elements(), 0));
  const Reported r = report(mesh.get());
  ASSERT_EQ(r.n_boundary, 10);

  // Element 0, bottom edge (ghost 0) and left edge (ghost 1), literally.
  ASSERT_EQ(r.boundary_elements[0], 0);
  ASSERT_EQ(r.boundary_local_edges[0], 0);
  EXPECT_EQ(ghost_polygon(mesh.get(), 0), (std::vector<double>{0.5, -1, 0, -1, 0, -2.75, 0.5, -2.75}));
  ASSERT_EQ(r.boundary_elements[1], 0);
  ASSERT_EQ(r.boundary_local_edges[1], 3);
  EXPECT_EQ(ghost_polygon(mesh.get(), 1), (std::vector<double>{0, -1, 0, 0.75, -0.5, 0.75, -0.5, -1}));

  for (std::int64_t g = 0; g < r.n_boundary; ++g) {
    const std::int64_t e = r.boundary_elements[static_cast<std::size_t>(g)];
    const int edge = r.boundary_local_edges[static_cast<std::size_t>(g)];
    const std::vector<double> element = element_polygon(m, e);
    const std::vector<double> ghost = ghost_polygon(mesh.get(), g);
    ASSERT_EQ(ghost.size(), 8u);
    EXPECT_EQ(area_of(ghost), area_of(element));  // counter-clockwise, congruent
    const std::size_t a = 2 * static_cast<std::size_t>(edge), b = 2 * ((static_cast<std::size_t>(edge) + 1) % 4);
    const bool horizontal = element[a + 1] == element[b + 1];
    for (int j = 0; j < 4; ++j) {
      const std::size_t source = 2 * static_cast<std::size_t>((edge + 1 - j + 4) % 4);
      const double mirrored_x = horizontal ? element[source] : 2 * element[a] - element[source];
      const double mirrored_y = horizontal ? 2 * element[a + 1] - element[source + 1] : element[source + 1];
      EXPECT_EQ(ghost[2 * static_cast<std::size_t>(j)], mirrored_x) << "ghost " << g << " vertex " << j;
      EXPECT_EQ(ghost[2 * static_cast<std::size_t>(j) + 1], mirrored_y) << "ghost " << g << " vertex " << j;
    }
  }
}

TEST(BoundaryGhosts, SlantedEdgesMirrorAcrossTheEdgeLine) {
  MeshArrays m;
  m.add_node(0, 0);
  m.add_node(2, 0);
  m.add_node(0, 2);
  m.add_element({0, 1, 2});
  const MeshHandle mesh(create(m, 1, 0));
  // Ghost 1 mirrors across edge 1, the line x + y = 2: (0, 0) -> (2, 2).
  EXPECT_EQ(ghost_polygon(mesh.get(), 1), (std::vector<double>{0, 2, 2, 0, 2, 2}));

  const MeshArrays t = random_triangles(4, 3, 11);
  const MeshHandle random(create(t, t.n_elements(), 0));
  const Reported r = report(random.get());
  for (std::int64_t g = 0; g < r.n_boundary; ++g) {
    const std::vector<double> element = element_polygon(t, r.boundary_elements[static_cast<std::size_t>(g)]);
    const std::vector<double> ghost = ghost_polygon(random.get(), g);
    EXPECT_NEAR(area_of(ghost), area_of(element), 1e-14);
  }

  // A general line: the midpoint of p and its image is on the edge line, and
  // p' - p is normal to it.
  MeshArrays s;
  s.add_node(0.1, 0.2);
  s.add_node(3.0, 1.1);
  s.add_node(0.3, 2.2);
  s.add_element({0, 1, 2});
  const MeshHandle slanted(create(s, 1, 0));
  const std::vector<double> ghost = ghost_polygon(slanted.get(), 0);  // edge 0: nodes 0 -> 1
  EXPECT_EQ(ghost[0], 3.0);
  EXPECT_EQ(ghost[1], 1.1);
  EXPECT_EQ(ghost[2], 0.1);
  EXPECT_EQ(ghost[3], 0.2);
  const double dx = 3.0 - 0.1, dy = 1.1 - 0.2;
  const double mx = 0.5 * (ghost[4] + 0.3), my = 0.5 * (ghost[5] + 2.2);
  EXPECT_NEAR(dx * (my - 0.2) - dy * (mx - 0.1), 0.0, 1e-14);
  EXPECT_NEAR(dx * (ghost[4] - 0.3) + dy * (ghost[5] - 2.2), 0.0, 1e-14);
  EXPECT_GT(area_of(ghost), 0.0);
}

// ------------------------------------------------------------------ validation

struct InvalidCase {
  std::string name;
  MeshArrays mesh;
  vof_status status;
  std::int64_t element;              // named element (0-based), -1 if none
  std::vector<std::string> phrases;  // further text the message must contain
};

MeshArrays unit_square_pair() {  // two quads side by side, nodes 0..5
  MeshArrays m;
  for (double y : {0.0, 1.0}) {
    for (double x : {0.0, 1.0, 2.0}) m.add_node(x, y);
  }
  m.add_element({0, 1, 4, 3});
  m.add_element({1, 2, 5, 4});
  return m;
}

std::vector<InvalidCase> invalid_cases() {
  std::vector<InvalidCase> cases;
  auto with = [](std::vector<std::vector<std::int64_t>> elements) {
    MeshArrays m = unit_square_pair();
    m.offsets = {0};
    m.nodes.clear();
    for (const auto& e : elements) m.add_element(e);
    return m;
  };
  const auto mesh_error = VOF_ERROR_INVALID_MESH;
  cases.push_back({"two nodes", with({{0, 1, 4, 3}, {1, 2}}), mesh_error, 1, {"2 nodes, fewer than 3"}});
  MeshArrays decreasing = with({{0, 1, 4, 3}, {1, 2, 5, 4}, {2, 5, 4}});
  decreasing.offsets = {0, 4, 3, 11};
  cases.push_back({"offsets decrease", decreasing, mesh_error, 1, {"element_offsets decrease"}});
  MeshArrays late_start = unit_square_pair();
  late_start.offsets[0] = 1;
  cases.push_back({"offsets start", late_start, mesh_error, -1, {"element_offsets[0]"}});
  cases.push_back({"node too large", with({{0, 1, 4, 3}, {1, 2, 6, 4}}), mesh_error, 1, {"outside"}});
  cases.push_back({"negative node", with({{0, 1, 4, -1}}), mesh_error, 0, {"outside"}});
  cases.push_back({"repeated node", with({{0, 1, 4, 3}, {1, 2, 1, 4}}), mesh_error, 1, {"is repeated"}});
  cases.push_back({"clockwise", with({{0, 1, 4, 3}, {1, 4, 5, 2}}), mesh_error, 1, {"inverted", "clockwise"}});
  cases.push_back({"collinear triangle", with({{0, 1, 2}}), mesh_error, 0, {"degenerate", "collinear"}});
  MeshArrays coincident = unit_square_pair();
  coincident.add_node(2.0, 1.0);  // node 6 on top of node 5
  coincident.offsets = {0};
  coincident.nodes.clear();
  coincident.add_element({1, 2, 5, 6, 4});
  cases.push_back({"zero-length edge", coincident, mesh_error, 0, {"degenerate", "zero length"}});
  cases.push_back({"bowtie", with({{0, 4, 1, 3}}), mesh_error, 0, {"self-intersecting"}});
  // Edges (2,0)-(0,1) and (1,1)-(0,0) cross at (2/3, 2/3); the lobes have
  // areas 2/3 and 1/6: signed area +1/2, counter-clockwise at the lowest node.
  cases.push_back({"bowtie of positive area", with({{0, 2, 3, 4}}), mesh_error, 0, {"self-intersecting", "meet"}});
  // (0,0) -> (2,0) -> (1,0) turns back on itself; signed area +1.
  cases.push_back({"edge folding back", with({{0, 2, 1, 4, 3}}), mesh_error, 0, {"self-intersecting", "overlap"}});
  MeshArrays three = unit_square_pair();
  three.add_node(0.5, -1.0);  // node 6 below edge 0-1
  three.add_node(0.5, 2.0);   // node 7 above
  three.offsets = {0};
  three.nodes.clear();
  three.add_element({0, 1, 4});
  three.add_element({1, 0, 6});
  three.add_element({0, 1, 7});
  cases.push_back({"edge of three elements", three, mesh_error, 2, {"more than two elements", "element"}});
  cases.push_back({"same direction", with({{0, 1, 4}, {0, 1, 5, 3}}), mesh_error, 1, {"same direction"}});
  cases.push_back({"duplicate", with({{0, 1, 4, 3}, {1, 2, 5, 4}, {4, 3, 0, 1}}), mesh_error, 2, {"duplicates"}});
  return cases;
}

TEST(MeshValidation, EveryRuleGivesItsStatusAndNamesTheElement) {
  for (const InvalidCase& c : invalid_cases()) {
    for (int base : {0, 1}) {
      SCOPED_TRACE(c.name + ", base " + std::to_string(base));
      const MeshArrays m = base ? c.mesh.one_based() : c.mesh;
      vof_mesh* untouched = reinterpret_cast<vof_mesh*>(&base);
      vof_mesh* mesh = untouched;
      const vof_status status = vof_mesh_create(m.n_nodes(), m.xy.data(), m.n_elements(), m.n_elements(),
                                                m.offsets.data(), m.nodes.data(), base, &mesh);
      EXPECT_EQ(status, c.status);
      EXPECT_EQ(mesh, untouched);
      const std::string message = vof_last_error_message();
      if (c.element >= 0) {
        const std::string name = "element " + std::to_string(c.element + base);
        const bool named = message.find(name + " ") != std::string::npos ||
                           message.find(name + ":") != std::string::npos;
        EXPECT_TRUE(named) << message;
      }
      for (const auto& phrase : c.phrases) EXPECT_NE(message.find(phrase), std::string::npos) << message;

      try {
        make_mesh(m, m.n_elements(), base);
        ADD_FAILURE() << "no exception";
      } catch (const vof::Error& e) {
        EXPECT_EQ(e.status(), c.status);
        EXPECT_EQ(e.what(), message);
      }
    }
  }
}

TEST(MeshValidation, MessagesNameTheEdgeAndBothElements) {
  MeshArrays m = unit_square_pair();
  m.offsets = {0};
  m.nodes.clear();
  m.add_element({0, 1, 4});
  m.add_element({0, 1, 5, 3});
  try {
    make_mesh(m, 2, 0);
    FAIL() << "no exception";
  } catch (const vof::Error& e) {
    EXPECT_STREQ(e.what(),
                 "invalid mesh: element 1 local edge 0 (nodes 0-1) runs in the same direction as element 0 "
                 "local edge 0 (nodes 0-1): non-manifold (inconsistent orientation or overlapping elements)");
  }
  m.offsets = {0};
  m.nodes.clear();
  m.add_element({0, 1, 4, 3});
  m.add_element({1, 2, 5, 4});
  m.add_element({4, 3, 0, 1});
  try {
    make_mesh(m.one_based(), 3, 1);
    FAIL() << "no exception";
  } catch (const vof::Error& e) {
    EXPECT_STREQ(e.what(), "invalid mesh: element 3 duplicates element 1 (the same node set)");
  }
}

TEST(MeshValidation, ArgumentsOutsideTheirRange) {
  const MeshArrays m = unit_square_pair();
  vof_mesh* mesh = nullptr;
  auto create_with = [&](std::int64_t n_nodes, std::int64_t n_elements, std::int64_t n_owned, int base) {
    return vof_mesh_create(n_nodes, m.xy.data(), n_elements, n_owned, m.offsets.data(), m.nodes.data(), base,
                           &mesh);
  };
  EXPECT_EQ(create_with(6, 2, 3, 0), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(vof_last_error_message()).find("n_owned_elements"), std::string::npos);
  EXPECT_EQ(create_with(6, 2, -1, 0), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(create_with(-1, 2, 2, 0), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(create_with(6, -1, 0, 0), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(create_with(6, 2, 2, 2), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(vof_last_error_message()).find("index_base"), std::string::npos);
  EXPECT_EQ(create_with(6, 2, 2, -1), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(mesh, nullptr);
  // One owned element and one halo element is a valid partition.
  ASSERT_EQ(create_with(6, 2, 1, 0), VOF_SUCCESS);
  EXPECT_EQ(vof_mesh_destroy(&mesh), VOF_SUCCESS);
}

TEST(MeshValidation, ConnectivityShorterThanTheOffsetsIsRejected) {
  const MeshArrays m = unit_square_pair();
  const std::vector<std::int64_t> short_nodes(m.nodes.begin(), m.nodes.end() - 1);
  std::vector<vof::Vec2> points(6);
  try {
    vof::Mesh(points, 2, m.offsets, short_nodes, 0);
    FAIL() << "no exception";
  } catch (const vof::Error& e) {
    EXPECT_EQ(e.status(), VOF_ERROR_INVALID_ARGUMENT);
    EXPECT_STREQ(e.what(), "element_nodes has 7 entries, element_offsets end at 8");
  }
}

TEST(MeshValidation, NonFiniteCoordinatesAreRejected) {
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    MeshArrays m = unit_square_pair();
    m.xy[7] = bad;  // y of node 3
    vof_mesh* mesh = nullptr;
    EXPECT_EQ(vof_mesh_create(m.n_nodes(), m.xy.data(), 2, 2, m.offsets.data(), m.nodes.data(), 0, &mesh),
              VOF_ERROR_NOT_FINITE);
    EXPECT_NE(std::string(vof_last_error_message()).find("vertex 3"), std::string::npos);
    EXPECT_EQ(mesh, nullptr);
    try {
      make_mesh(m, 2);
      ADD_FAILURE() << "no exception";
    } catch (const vof::Error& e) {
      EXPECT_EQ(e.status(), VOF_ERROR_NOT_FINITE);
      EXPECT_STREQ(e.what(), "node 3 has a NaN or infinite coordinate");
    }
  }
}

// ------------------------------------------------------------------ C API

TEST(MeshCApi, NullPointersAreReported) {
  const MeshArrays m = unit_square_pair();
  vof_mesh* mesh = nullptr;
  EXPECT_EQ(vof_mesh_create(6, nullptr, 2, 2, m.offsets.data(), m.nodes.data(), 0, &mesh), VOF_ERROR_NULL_POINTER);
  EXPECT_NE(std::string(vof_last_error_message()).find("node_xy"), std::string::npos);
  EXPECT_EQ(vof_mesh_create(6, m.xy.data(), 2, 2, nullptr, m.nodes.data(), 0, &mesh), VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_mesh_create(6, m.xy.data(), 2, 2, m.offsets.data(), nullptr, 0, &mesh), VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_mesh_create(6, m.xy.data(), 2, 2, m.offsets.data(), m.nodes.data(), 0, nullptr),
            VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(mesh, nullptr);

  std::int64_t i64[16] = {};
  std::int32_t i32[16] = {};
  double f64[16] = {};
  EXPECT_EQ(vof_mesh_sizes(nullptr, i64, i64, i64, i64, i64), VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_mesh_node_elements(nullptr, i64, i64), VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_mesh_edge_neighbours(nullptr, i64), VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_mesh_corner_neighbours(nullptr, 16, i64, i64, i64), VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_mesh_local_next_prev(nullptr, 0, 0, i32, i32), VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_mesh_boundary_edges(nullptr, i64, i32), VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_mesh_ghost_values(nullptr, f64, f64), VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_mesh_ghost_polygon(nullptr, 0, 16, f64, i64), VOF_ERROR_NULL_POINTER);
  EXPECT_NE(std::string(vof_last_error_message()).find("mesh"), std::string::npos);

  const MeshHandle handle(create(m, 2, 0));
  EXPECT_EQ(vof_mesh_sizes(handle.get(), nullptr, nullptr, nullptr, nullptr, nullptr), VOF_SUCCESS);
  EXPECT_EQ(vof_mesh_node_elements(handle.get(), nullptr, i64), VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_mesh_node_elements(handle.get(), i64, nullptr), VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_mesh_edge_neighbours(handle.get(), nullptr), VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_mesh_corner_neighbours(handle.get(), 16, i64, i64, nullptr), VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_mesh_local_next_prev(handle.get(), 0, 0, nullptr, i32), VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_mesh_boundary_edges(handle.get(), nullptr, i32), VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_mesh_ghost_values(handle.get(), nullptr, f64), VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_mesh_ghost_values(handle.get(), f64, nullptr), VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_mesh_ghost_polygon(handle.get(), 0, 16, nullptr, i64), VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_mesh_ghost_polygon(handle.get(), 0, 16, f64, nullptr), VOF_ERROR_NULL_POINTER);
}

TEST(MeshCApi, DestroyAcceptsNullAndClearsTheHandle) {
  EXPECT_EQ(vof_mesh_destroy(nullptr), VOF_SUCCESS);
  vof_mesh* mesh = nullptr;
  EXPECT_EQ(vof_mesh_destroy(&mesh), VOF_SUCCESS);
  mesh = create(unit_square_pair(), 2, 0);
  ASSERT_NE(mesh, nullptr);
  EXPECT_EQ(vof_mesh_destroy(&mesh), VOF_SUCCESS);
  EXPECT_EQ(mesh, nullptr);
  EXPECT_STREQ(vof_last_error_message(), "");
}

TEST(MeshCApi, SmallCapacitiesWriteNothingAndReportTheSize) {
  const MeshArrays m = structured_quads(uniform(3), uniform(3));  // 9 quads: 16 corner entries
  const MeshHandle mesh(create(m, m.n_elements(), 0));
  std::vector<std::int64_t> offsets(10, -7), elements(16, -7);
  std::int64_t n_total = -1;
  EXPECT_EQ(vof_mesh_corner_neighbours(mesh.get(), 15, offsets.data(), elements.data(), &n_total),
            VOF_ERROR_BUFFER_TOO_SMALL);
  EXPECT_EQ(n_total, 16);
  EXPECT_NE(std::string(vof_last_error_message()).find("16 required"), std::string::npos);
  EXPECT_EQ(offsets, std::vector<std::int64_t>(10, -7));
  EXPECT_EQ(elements, std::vector<std::int64_t>(16, -7));
  EXPECT_EQ(vof_mesh_corner_neighbours(mesh.get(), -1, offsets.data(), elements.data(), &n_total),
            VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(vof_mesh_corner_neighbours(mesh.get(), 16, nullptr, elements.data(), &n_total),
            VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(vof_mesh_corner_neighbours(mesh.get(), 16, offsets.data(), elements.data(), &n_total), VOF_SUCCESS);
  EXPECT_EQ(offsets.front(), 0);
  EXPECT_EQ(offsets.back(), 16);

  std::vector<double> xy(8, -7.0);
  std::int64_t n_vertices = -1;
  EXPECT_EQ(vof_mesh_ghost_polygon(mesh.get(), 0, 3, xy.data(), &n_vertices), VOF_ERROR_BUFFER_TOO_SMALL);
  EXPECT_EQ(n_vertices, 4);
  EXPECT_EQ(xy, std::vector<double>(8, -7.0));
  EXPECT_EQ(vof_mesh_ghost_polygon(mesh.get(), 12, 4, xy.data(), &n_vertices), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(vof_mesh_ghost_polygon(mesh.get(), -1, 4, xy.data(), &n_vertices), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(vof_mesh_ghost_polygon(mesh.get(), 11, 4, xy.data(), &n_vertices), VOF_SUCCESS);

  // A single element has no corner neighbours: the size query succeeds.
  MeshArrays single;
  single.xy = {0, 0, 1, 0, 0, 1};
  single.add_element({0, 1, 2});
  const MeshHandle one(create(single, 1, 0));
  n_total = -1;
  EXPECT_EQ(vof_mesh_corner_neighbours(one.get(), 0, nullptr, nullptr, &n_total), VOF_SUCCESS);
  EXPECT_EQ(n_total, 0);
}

}  // namespace
