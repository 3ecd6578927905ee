// Element validation of a Mesh: one pass over the elements (node numbers in
// range and not repeated, shape: orientation, degeneracy and simplicity,
// see mesh.hpp), and, once Alg. 3 is built, no two elements with the same
// node set; the shape check alone for a moved mesh.
#include <algorithm>
#include <cmath>

#include "geometry/polygon_area.hpp"
#include "geometry/predicates.hpp"
#include "topology/mesh.hpp"
#include "topology/mesh_errors.hpp"
#include "topology/mesh_predicates.hpp"

namespace vof {
namespace {

using mesh_errors::element_label;
using mesh_errors::numbered;
using mesh_errors::throw_invalid_mesh;

bool lexicographically_less(Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }

// Does the edge b -> c turn back along the edge a -> b (collinear, opposite)?
bool folds_back(Vec2 a, Vec2 b, Vec2 c) { return orient2d(a, b, c) == 0 && dot(b - a, c - b) < 0.0; }

// Throws unless the polygon of element e is counter-clockwise and proper.
void check_shape(std::span<const Vec2> polygon, std::int64_t e, int base) {
  const int n = static_cast<int>(polygon.size());
  auto element = [&] { return element_label(e, base); };
  for (int i = 0; i < n; ++i) {
    if (polygon[static_cast<std::size_t>(i)] == polygon[static_cast<std::size_t>((i + 1) % n)]) {
      throw_invalid_mesh(element() + " is degenerate: local edge " + numbered(i, base) +
                         " has zero length (its two nodes are at the same point)");
    }
  }
  int lowest = 0;
  for (int i = 1; i < n; ++i) {
    if (lexicographically_less(polygon[static_cast<std::size_t>(i)], polygon[static_cast<std::size_t>(lowest)])) {
      lowest = i;
    }
  }
  const int turn = orient2d(polygon[static_cast<std::size_t>((lowest + n - 1) % n)],
                            polygon[static_cast<std::size_t>(lowest)],
                            polygon[static_cast<std::size_t>((lowest + 1) % n)]);
  if (turn < 0) {
    throw_invalid_mesh(element() + " is inverted: its nodes run clockwise (exact orientation at local node " +
                       numbered(lowest, base) + ")");
  }
  if (turn == 0) {
    throw_invalid_mesh(element() + " is degenerate (zero area): its edges at local node " +
                       numbered(lowest, base) + " are collinear (exact orientation)");
  }
  // A simple polygon: edges that are not neighbours do not meet, and
  // neighbours meet only at their common node (exact predicates). A bow-tie
  // quadrilateral can have a positive signed area and pass the tests above.
  if (n >= 4) {
    auto point = [&](int i) { return polygon[static_cast<std::size_t>(i % n)]; };
    for (int i = 0; i < n; ++i) {
      if (folds_back(point(i), point(i + 1), point(i + 2))) {
        throw_invalid_mesh(element() + " is self-intersecting: its local edges " + numbered(i, base) + " and " +
                           numbered((i + 1) % n, base) + " overlap");
      }
      for (int j = i + 2; j < n; ++j) {
        if (i == 0 && j == n - 1) continue;  // neighbours
        if (segments_meet(point(i), point(i + 1), point(j), point(j + 1))) {
          throw_invalid_mesh(element() + " is self-intersecting: its local edges " + numbered(i, base) + " and " +
                             numbered(j, base) + " meet");
        }
      }
    }
    const double area = signed_area(polygon);
    if (area <= 0.0) {
      throw_invalid_mesh(element() + " is self-intersecting: its signed area is " + std::to_string(area) +
                         (area < 0.0 ? " (inverted)" : " (degenerate)"));
    }
  }
}

}  // namespace

bool segments_meet(Vec2 p0, Vec2 p1, Vec2 q0, Vec2 q1) {
  const int a = orient2d(p0, p1, q0), b = orient2d(p0, p1, q1);
  const int c = orient2d(q0, q1, p0), d = orient2d(q0, q1, p1);
  if (a * b > 0 || c * d > 0) return false;
  if (a != 0 || b != 0 || c != 0 || d != 0) return true;
  // Collinear: the projections on the line overlap.
  const bool along_x = std::abs(p1.x - p0.x) + std::abs(q1.x - q0.x) >= std::abs(p1.y - p0.y) + std::abs(q1.y - q0.y);
  const auto [p_lo, p_hi] = std::minmax(along_x ? p0.x : p0.y, along_x ? p1.x : p1.y);
  const auto [q_lo, q_hi] = std::minmax(along_x ? q0.x : q0.y, along_x ? q1.x : q1.y);
  return p_lo <= q_hi && q_lo <= p_hi;
}

void Mesh::validate_elements(std::span<const std::int64_t> element_nodes) {
  const std::int64_t n_np = n_nodes();
  element_nodes_ = IndexArray(element_nodes.size(), n_np - 1);

  // latest_element[X]: the last element seen containing node X, which marks
  // the nodes of the current element.
  std::vector<std::int64_t> latest_element(static_cast<std::size_t>(n_np), -1);
  std::vector<Vec2> polygon;

  for (std::int64_t e = 0; e < n_elements(); ++e) {
    const std::int64_t begin = element_begin(e);
    const int size = element_size(e);
    polygon.clear();
    for (int i = 0; i < size; ++i) {
      const std::int64_t x = element_nodes[static_cast<std::size_t>(begin + i)] - index_base_;
      if (x < 0 || x >= n_np) {
        throw_invalid_mesh(element_label(e, index_base_) + ": local node " + numbered(i, index_base_) +
                           " is node " + numbered(x, index_base_) + ", outside " +
                           numbered(0, index_base_) + " .. " + numbered(n_np - 1, index_base_));
      }
      if (latest_element[static_cast<std::size_t>(x)] == e) {
        int first = 0;
        while (global_node(e, first) != x) ++first;
        throw_invalid_mesh(element_label(e, index_base_) + ": node " + numbered(x, index_base_) +
                           " is repeated (local nodes " + numbered(first, index_base_) + " and " +
                           numbered(i, index_base_) + ")");
      }
      latest_element[static_cast<std::size_t>(x)] = e;
      element_nodes_.set(static_cast<std::size_t>(begin + i), x);
      polygon.push_back(nodes_[static_cast<std::size_t>(x)]);
    }
    check_shape(polygon, e, index_base_);
  }
}

// The shape rule alone, for a mesh whose topology is already valid (a moved
// copy): the same check_shape as validate_elements, element by element.
void Mesh::validate_shapes() const {
  std::vector<Vec2> polygon;
  for (std::int64_t e = 0; e < n_elements(); ++e) {
    polygon.clear();
    for (int i = 0; i < element_size(e); ++i) polygon.push_back(node(global_node(e, i)));
    check_shape(polygon, e, index_base_);
  }
}

// A duplicate f of element e contains every node of e, so it is in the
// Alg. 3 list of the node X of e with the fewest elements; only earlier
// elements (f < e, the list is ascending) need comparing. Choosing the
// least-connected node bounds the work by O(N) on planar meshes
// (sum over edges of the smaller valence, Chiba & Nishizeki 1985).
void Mesh::check_duplicates() const {
  std::vector<std::int64_t> latest_element(static_cast<std::size_t>(n_nodes()), -1);
  for (std::int64_t e = 0; e < n_elements(); ++e) {
    const int size = element_size(e);
    std::int64_t least_connected = global_node(e, 0);
    for (int i = 0; i < size; ++i) {
      const std::int64_t x = global_node(e, i);
      latest_element[static_cast<std::size_t>(x)] = e;
      if (node_elements(x).size() < node_elements(least_connected).size()) least_connected = x;
    }
    for (const std::int64_t f : node_elements(least_connected)) {
      if (f >= e) break;
      if (element_size(f) != size) continue;
      bool same_nodes = true;
      for (int i = 0; i < size && same_nodes; ++i) {
        same_nodes = latest_element[static_cast<std::size_t>(global_node(f, i))] == e;
      }
      if (same_nodes) {
        throw_invalid_mesh(element_label(e, index_base_) + " duplicates " + element_label(f, index_base_) +
                           " (the same node set)");
      }
    }
  }
}

}  // namespace vof
