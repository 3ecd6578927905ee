// Construction of a Mesh: argument checks, element validation and the
// duplicate check (mesh_validate.cpp), Alg. 3, Alg. 4, the boundary edges and
// the conformity check (mesh_conformity.cpp). Every step is a fixed number of
// passes over the connectivity: O(N) time and memory (the conformity check
// adds a sort of the B boundary edges, O(B log B)).
#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "common/limits.hpp"
#include "topology/mesh.hpp"
#include "topology/mesh_errors.hpp"

namespace vof {
namespace {

using mesh_errors::element_label;
using mesh_errors::numbered;
using mesh_errors::throw_invalid_mesh;

// Local node numbers are int32_t in the C API, also after adding the base.
constexpr std::int64_t max_element_size = std::numeric_limits<std::int32_t>::max() - 1;

// Finite coordinates within the range of common/limits.hpp.
void check_coordinates(const std::vector<Vec2>& nodes, int index_base) {
  for (std::size_t x = 0; x < nodes.size(); ++x) {
    if (!std::isfinite(nodes[x].x) || !std::isfinite(nodes[x].y)) {
      throw Error(VOF_ERROR_NOT_FINITE, "node " + numbered(static_cast<std::int64_t>(x), index_base) +
                                            " has a NaN or infinite coordinate");
    }
    for (const double c : {nodes[x].x, nodes[x].y}) {
      if (!within_coordinate_range(c)) {
        throw Error(VOF_ERROR_INVALID_ARGUMENT, "node " + numbered(static_cast<std::int64_t>(x), index_base) +
                                                    " has a coordinate " + coordinate_range_reason(c));
      }
    }
  }
}

void check_arguments(const std::vector<Vec2>& nodes, std::int64_t n_owned_elements,
                     std::span<const std::int64_t> element_offsets, int index_base) {
  Mesh::check_index_base(index_base);
  if (element_offsets.empty()) {
    throw Error(VOF_ERROR_INVALID_ARGUMENT, "element_offsets must have n_elements + 1 entries");
  }
  const auto n_elements = static_cast<std::int64_t>(element_offsets.size()) - 1;
  if (n_owned_elements < 0 || n_owned_elements > n_elements) {
    throw Error(VOF_ERROR_INVALID_ARGUMENT,
                "n_owned_elements is " + std::to_string(n_owned_elements) +
                    ", must lie between 0 and n_elements = " + std::to_string(n_elements));
  }
  check_coordinates(nodes, index_base);
}

// Offsets must start at the base and give every element 3 or more nodes.
void check_offsets(std::span<const std::int64_t> offsets, std::size_t n_entries, int index_base) {
  if (offsets[0] != index_base) {
    throw_invalid_mesh("element_offsets[0] is " + std::to_string(offsets[0]) +
                       ", must equal the index base " + std::to_string(index_base));
  }
  for (std::size_t e = 0; e + 1 < offsets.size(); ++e) {
    const std::int64_t size = offsets[e + 1] - offsets[e];
    auto element = [&] { return element_label(static_cast<std::int64_t>(e), index_base); };
    if (size < 0) {
      throw_invalid_mesh(element() + ": element_offsets decrease (" + std::to_string(offsets[e]) +
                         " then " + std::to_string(offsets[e + 1]) + ")");
    }
    if (size < 3) {
      throw_invalid_mesh(element() + " has " + std::to_string(size) + " nodes, fewer than 3");
    }
    if (size > max_element_size) {
      throw_invalid_mesh(element() + " has " + std::to_string(size) + " nodes, more than " +
                         std::to_string(max_element_size));
    }
  }
  if (static_cast<std::uint64_t>(offsets.back() - index_base) != n_entries) {
    throw Error(VOF_ERROR_INVALID_ARGUMENT,
                "element_nodes has " + std::to_string(n_entries) +
                    " entries, element_offsets end at " + std::to_string(offsets.back()));
  }
}

}  // namespace

void Mesh::check_index_base(int index_base) {
  if (index_base != 0 && index_base != 1) {
    throw Error(VOF_ERROR_INVALID_ARGUMENT,
                "index_base is " + std::to_string(index_base) + ", must be 0 or 1");
  }
}

Mesh::Mesh(std::vector<Vec2> nodes, std::int64_t n_owned_elements,
           std::span<const std::int64_t> element_offsets,
           std::span<const std::int64_t> element_nodes, int index_base)
    : index_base_(index_base),
      n_owned_elements_(n_owned_elements),
      nodes_(std::move(nodes)),
      topology_identity_(std::make_shared<const int>(0)) {
  check_arguments(nodes_, n_owned_elements, element_offsets, index_base);
  check_offsets(element_offsets, element_nodes.size(), index_base);

  const auto n_connectivity = static_cast<std::int64_t>(element_nodes.size());
  element_offsets_ = IndexArray(element_offsets.size(), n_connectivity);
  for (std::size_t e = 0; e < element_offsets.size(); ++e) {
    element_offsets_.set(e, element_offsets[e] - index_base);
  }
  validate_elements(element_nodes);

  IndexArray incidence_position(element_nodes.size(), n_connectivity);
  build_node_elements(incidence_position);
  check_duplicates();
  build_edge_neighbours(incidence_position);
  collect_boundary_edges();
  check_conformity();
}

// The moved mesh (x+ of Sect. 5.4) reruns the shape rule and, of the
// conformity check, the corners around every node (check_folds): node
// coordinates given anew can fold the mesh around a node without inverting
// any element (a ring of counter-clockwise elements winding twice around
// it), and the remap is local -- the swept region of an edge is cut by the
// elements around its two nodes (corner transport) -- so it needs the
// corners around each node to tile it once. The free-edge checks are not
// rerun: the topology, copied, has no new hanging or pinched node, and a
// boundary that meets itself away from the edge's nodes (self-contact of the
// body) is beyond the elements the remap looks at: each part is remapped
// consistently, as if apart. The corner pass costs about a fifth of this
// constructor on a perturbed 1024^2 quadrilateral mesh.
Mesh::Mesh(const Mesh& topology, std::vector<Vec2> nodes)
    : index_base_(topology.index_base_),
      n_owned_elements_(topology.n_owned_elements_),
      nodes_(std::move(nodes)),
      element_offsets_(topology.element_offsets_),
      element_nodes_(topology.element_nodes_),
      node_element_offsets_(topology.node_element_offsets_),
      node_elements_(topology.node_elements_),
      adjacent_(topology.adjacent_),
      boundary_elements_(topology.boundary_elements_),
      boundary_local_edges_(topology.boundary_local_edges_),
      topology_identity_(topology.topology_identity_) {
  if (nodes_.size() != topology.nodes_.size()) {
    throw Error(VOF_ERROR_INVALID_ARGUMENT, "the moved mesh has " + std::to_string(nodes_.size()) +
                                                " nodes, the mesh " + std::to_string(topology.nodes_.size()));
  }
  check_coordinates(nodes_, index_base_);
  validate_shapes();
  check_folds();
}

// Alg. 3: the list of elements connected to each node, as a counting sort of
// the element-node entries by node. Elements are visited in ascending order,
// so every list comes out ascending. incidence_position[p] records which
// element-node entry produced entry p of the lists (Alg. 4 needs it).
void Mesh::build_node_elements(IndexArray& incidence_position) {
  const auto n_np = static_cast<std::size_t>(n_nodes());
  node_element_offsets_ = IndexArray(n_np + 1, n_connectivity());
  for (std::size_t k = 0; k < element_nodes_.size(); ++k) {
    const auto x = static_cast<std::size_t>(element_nodes_[k]);
    node_element_offsets_.set(x + 1, node_element_offsets_[x + 1] + 1);
  }
  for (std::size_t x = 0; x < n_np; ++x) {
    node_element_offsets_.set(x + 1, node_element_offsets_[x + 1] + node_element_offsets_[x]);
  }

  node_elements_ = IndexArray(element_nodes_.size(), n_elements() - 1);
  std::vector<std::int64_t> fill(n_np);
  for (std::size_t x = 0; x < n_np; ++x) fill[x] = node_element_offsets_[x];
  for (std::int64_t e = 0; e < n_elements(); ++e) {
    for (std::int64_t k = element_begin(e); k < element_begin(e + 1); ++k) {
      const auto p = static_cast<std::size_t>(fill[static_cast<std::size_t>(element_nodes_[static_cast<std::size_t>(k)])]++);
      node_elements_.set(p, e);
      incidence_position.set(p, k);
    }
  }
}

// Alg. 4: adj(e, I) is the other element containing both nodes of edge I.
// The search over the Alg. 3 lists is organised by node: every edge {X, Y}
// is met exactly once from its lower-numbered node X, as the edge leaving X or
// entering X in one of the elements connected to X; a marker indexed by the
// other node Y pairs the two half-edges. This is O(N) whatever the valence,
// and finds the non-manifold edges on the way: a third element on {X, Y}, or
// two elements traversing X -> Y in the same direction (inconsistent
// orientation or overlap).
void Mesh::build_edge_neighbours(const IndexArray& incidence_position) {
  struct EdgeMarker {
    std::int64_t lower_node = -1;  // X for which this marker is current
    std::int64_t half_edge = 0;    // element-node position k of edge k -> next(k)
    std::int64_t element = 0;
    bool leaves_lower_node = false;
    std::int64_t partner = -1;     // the second element, once paired
  };
  std::vector<EdgeMarker> marker(static_cast<std::size_t>(n_nodes()));
  adjacent_ = IndexArray(element_nodes_.size(), n_elements() - 1);
  for (std::size_t k = 0; k < adjacent_.size(); ++k) adjacent_.set(k, VOF_NO_ELEMENT);

  auto describe = [this](std::int64_t e, std::int64_t k) {
    const int edge = static_cast<int>(k - element_begin(e));
    return element_label(e, index_base_) + " local edge " + numbered(edge, index_base_) +
           " (nodes " + numbered(global_node(e, edge), index_base_) + "-" +
           numbered(global_node(e, next(e, edge)), index_base_) + ")";
  };
  auto meet = [&](std::int64_t x, std::int64_t y, std::int64_t e, std::int64_t k, bool leaves_x) {
    EdgeMarker& m = marker[static_cast<std::size_t>(y)];
    if (m.lower_node != x) {
      m = {x, k, e, leaves_x, -1};
      return;
    }
    if (m.partner >= 0) {
      throw_invalid_mesh(describe(e, k) + ": the edge is shared by more than two elements (also " +
                         element_label(m.element, index_base_) + " and " +
                         element_label(m.partner, index_base_) + "), non-manifold");
    }
    if (m.leaves_lower_node == leaves_x) {
      throw_invalid_mesh(describe(e, k) + " runs in the same direction as " +
                         describe(m.element, m.half_edge) +
                         ": non-manifold (inconsistent orientation or overlapping elements)");
    }
    adjacent_.set(static_cast<std::size_t>(k), m.element);
    adjacent_.set(static_cast<std::size_t>(m.half_edge), e);
    m.partner = e;
  };

  for (std::int64_t x = 0; x < n_nodes(); ++x) {
    for (std::int64_t p = node_elements_begin(x); p < node_elements_begin(x + 1); ++p) {
      const std::int64_t e = node_elements_[static_cast<std::size_t>(p)];
      const std::int64_t k = incidence_position[static_cast<std::size_t>(p)];
      const int local = static_cast<int>(k - element_begin(e));
      const std::int64_t y_next = global_node(e, next(e, local));
      const std::int64_t y_prev = global_node(e, prev(e, local));
      if (y_next > x) meet(x, y_next, e, k, true);
      if (y_prev > x) meet(x, y_prev, e, element_begin(e) + prev(e, local), false);
    }
  }
}

// Free edges: boundary edges (and ghosts) of owned elements, in element then
// local edge order; the halo frontier of halo elements.
void Mesh::collect_boundary_edges() {
  std::int64_t n_boundary = 0;
  for (std::int64_t k = 0; k < element_begin(n_owned_elements_); ++k) {
    n_boundary += adjacent_[static_cast<std::size_t>(k)] == VOF_NO_ELEMENT;
  }
  boundary_elements_ = IndexArray(static_cast<std::size_t>(n_boundary), n_elements() - 1);
  boundary_local_edges_.resize(static_cast<std::size_t>(n_boundary));
  std::size_t g = 0;
  for (std::int64_t e = 0; e < n_elements(); ++e) {
    for (int edge = 0; edge < element_size(e); ++edge) {
      const auto k = static_cast<std::size_t>(element_begin(e) + edge);
      if (adjacent_[k] != VOF_NO_ELEMENT) continue;
      if (is_owned(e)) {
        boundary_elements_.set(g, e);
        boundary_local_edges_[g] = edge;
        ++g;
      } else {
        adjacent_.set(k, VOF_HALO_FRONTIER);
      }
    }
  }
}

}  // namespace vof
