// Mesh topology of Sect. 5.2: nodes, polygonal elements in CSR form, the
// elements connected to each node (Alg. 3), the element adj(e, I) across each
// edge (Alg. 4), corner neighbours, the next/prev permutations of local nodes,
// boundary edges and their mirror-image ghost elements.
//
// Internally every index is 0-based: element e has the local nodes
// I = 0 .. n_en(e)-1, edge I joins node I to node next(I) = (I + 1) mod n_en.
// The index base of the caller is kept only to number things in messages.
//
// Storage (all CSR, see IndexArray: 4 bytes per index while the mesh has
// fewer than 2^31 nodes, elements and element-node entries, else 8):
//   nodes          n_np coordinates (16 bytes each)
//   element CSR    n_el + 1 offsets, n_conn node numbers X(I, e)
//   Alg. 3 CSR     n_np + 1 offsets, n_conn element numbers
//   adj(e, I)      n_conn entries, laid out like the element nodes
//   boundary edges element and local edge of each boundary edge (ghost)
// For a mesh of quadrilaterals that is about 72 bytes per element.
//
// A Mesh is immutable after construction; all queries are const and
// thread-safe.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "geometry/vec2.hpp"
#include "topology/index_array.hpp"

namespace vof {

class Mesh {
 public:
  /// Builds and validates the topology; throws vof::Error on invalid input
  /// (VOF_ERROR_INVALID_ARGUMENT for sizes/base, VOF_ERROR_NOT_FINITE for a
  /// NaN or infinite coordinate, VOF_ERROR_INVALID_MESH for the mesh rules of
  /// vof_mesh_create; each message names the element, and the local node or
  /// edge where relevant, in the caller's index base).
  ///
  /// Element shape rule (exact where it can be): the orientation of element e
  /// is the exact orient2d turn at its lexicographically lowest vertex (the
  /// orientation of any simple polygon): clockwise means inverted, collinear
  /// means degenerate. A zero-length edge is degenerate. An element of four or
  /// more nodes must also be simple: edges that are not neighbours do not
  /// meet and neighbours meet only at their common node (exact segment
  /// classification; a bow-tie is self-intersecting even where its signed
  /// area is positive), and have a positive signed area by eq. (61).
  ///
  /// Conformity rule (mesh_conformity.cpp): the elements cover every point
  /// of the plane at most once. Free edges (boundary edges and the halo
  /// frontier) meet only at common end nodes (a node on another one's edge
  /// is a hanging node, coincident nodes are duplicates, crossing edges
  /// overlapping elements); the element corners around every node cover
  /// each direction at most once, and all directions exactly once (winding
  /// number 1) around a node with no free edge (else the mesh folds); no
  /// free-edge loop lies inside another part of the mesh. The domain
  /// boundary must not touch itself at a node (a pinched node: parts of the
  /// mesh meeting at one node only), where the remap's boundary ghosts
  /// would overlap; on the halo frontier a pinch is allowed.
  ///
  /// Checks run in this order, the first failure is reported: arguments,
  /// offsets, per element (node range, repeated node, shape), duplicate node
  /// sets, then non-manifold edges while Alg. 4 pairs the edges, then
  /// conformity (free edges, corners, loops).
  ///
  /// @param nodes node coordinates, indexed by 0-based node number
  /// @param n_owned_elements elements 0 .. n_owned_elements-1 are owned, the
  ///        rest are halo
  /// @param element_offsets n_el + 1 CSR offsets in index base
  /// @param element_nodes node numbers in index base
  Mesh(std::vector<Vec2> nodes, std::int64_t n_owned_elements,
       std::span<const std::int64_t> element_offsets,
       std::span<const std::int64_t> element_nodes, int index_base);

  /// The relocated mesh of Sect. 5.4 (x+ from x-): the topology of
  /// `topology` (copied, not rebuilt: no Alg. 3 / Alg. 4) with new node
  /// coordinates. The element shapes are validated by the rule above, and
  /// the corners around every node by the conformity rule (a fold); throws
  /// VOF_ERROR_INVALID_ARGUMENT if nodes.size() != topology.n_nodes(),
  /// VOF_ERROR_NOT_FINITE for a NaN or infinite coordinate (naming the node),
  /// VOF_ERROR_INVALID_MESH for an inverted or degenerate element (naming it)
  /// or a fold (naming the node and its elements).
  /// The new mesh has the same topology identity (see same_topology).
  Mesh(const Mesh& topology, std::vector<Vec2> nodes);

  /// True if both meshes come from one vof_mesh_create call (through any
  /// chain of moved copies): same nodes, elements and connectivity.
  bool same_topology(const Mesh& other) const noexcept {
    return topology_identity_ == other.topology_identity_;
  }

  /// Throws VOF_ERROR_INVALID_ARGUMENT unless index_base is 0 or 1.
  static void check_index_base(int index_base);

  int index_base() const noexcept { return index_base_; }
  std::int64_t n_nodes() const noexcept { return static_cast<std::int64_t>(nodes_.size()); }
  std::int64_t n_elements() const noexcept {
    return static_cast<std::int64_t>(element_offsets_.size()) - 1;
  }
  std::int64_t n_owned_elements() const noexcept { return n_owned_elements_; }
  /// Total number of element-node entries (= number of element edges).
  std::int64_t n_connectivity() const noexcept {
    return static_cast<std::int64_t>(element_nodes_.size());
  }
  std::int64_t n_boundary_edges() const noexcept {
    return static_cast<std::int64_t>(boundary_elements_.size());
  }
  bool is_owned(std::int64_t e) const noexcept { return e < n_owned_elements_; }

  Vec2 node(std::int64_t x) const noexcept { return nodes_[static_cast<std::size_t>(x)]; }

  /// Position of local node 0 of element e in the element-node (and adj) arrays.
  std::int64_t element_begin(std::int64_t e) const noexcept {
    return element_offsets_[static_cast<std::size_t>(e)];
  }
  /// n_en(e), the number of nodes (= edges) of element e.
  int element_size(std::int64_t e) const noexcept {
    return static_cast<int>(element_offsets_[static_cast<std::size_t>(e) + 1] - element_begin(e));
  }
  /// Global node number X(I, e).
  std::int64_t global_node(std::int64_t e, int local) const noexcept {
    return element_nodes_[static_cast<std::size_t>(element_begin(e) + local)];
  }
  /// The permutations next(I) = I + 1 and prev(I) = I - 1, cyclic.
  int next(std::int64_t e, int local) const noexcept {
    return local + 1 == element_size(e) ? 0 : local + 1;
  }
  int prev(std::int64_t e, int local) const noexcept {
    return local == 0 ? element_size(e) - 1 : local - 1;
  }

  /// V_e, the signed area of element e by eq. (61) (a fan around local node
  /// 0, in coordinates relative to it).
  double element_volume(std::int64_t e) const noexcept;

  /// Elements connected to node x (Alg. 3), ascending.
  IndexRange node_elements(std::int64_t x) const noexcept {
    const auto first = static_cast<std::size_t>(node_element_offsets_[static_cast<std::size_t>(x)]);
    const auto last = static_cast<std::size_t>(node_element_offsets_[static_cast<std::size_t>(x) + 1]);
    return {node_elements_, first, last - first};
  }
  /// Start of the Alg. 3 list of node x in the concatenated lists.
  std::int64_t node_elements_begin(std::int64_t x) const noexcept {
    return node_element_offsets_[static_cast<std::size_t>(x)];
  }

  /// adj(e, I), Alg. 4: the element across edge I of e, or VOF_NO_ELEMENT on
  /// the domain boundary (owned e), or VOF_HALO_FRONTIER (halo e).
  std::int64_t adj(std::int64_t e, int edge) const noexcept {
    return adjacent_[static_cast<std::size_t>(element_begin(e) + edge)];
  }

  /// Corner (vertex-only) neighbours of e: elements sharing a node but no
  /// edge with it, ascending. Computed on demand from Alg. 3 and Alg. 4 (the
  /// paper's recipe). The result replaces the contents of `result`, whose
  /// storage is reused.
  void corner_neighbours(std::int64_t e, std::vector<std::int64_t>& result) const;

  /// Boundary edge g (= boundary ghost g), ordered by element then local
  /// edge; only owned elements have boundary edges.
  std::int64_t boundary_element(std::int64_t g) const noexcept {
    return boundary_elements_[static_cast<std::size_t>(g)];
  }
  int boundary_local_edge(std::int64_t g) const noexcept {
    return boundary_local_edges_[static_cast<std::size_t>(g)];
  }

  /// The boundary ghost of local edge `edge` of owned element e (a binary
  /// search over the ordered boundary edges), -1 if it is no boundary edge.
  std::int64_t boundary_ghost(std::int64_t e, int edge) const noexcept;

  /// Number of vertices of ghost g (that of the element it mirrors).
  int ghost_size(std::int64_t g) const noexcept { return element_size(boundary_element(g)); }
  /// Vertex j of ghost g: the element's polygon reflected across the line of
  /// its boundary edge I, listed counter-clockwise starting with the mirrored
  /// edge traversed backwards: vertex j is the image of local node
  /// (next(I) - j) mod n_en, so vertices 0 and 1 are nodes next(I) and I.
  /// Edges parallel to an axis reflect exactly (one rounding at most).
  Vec2 ghost_vertex(std::int64_t g, int j) const noexcept;

  /// Heap and object bytes held by the mesh.
  std::size_t memory_bytes() const noexcept;

 private:
  void validate_elements(std::span<const std::int64_t> element_nodes);
  void validate_shapes() const;
  void build_node_elements(IndexArray& incidence_position);
  void check_duplicates() const;
  void build_edge_neighbours(const IndexArray& incidence_position);
  void collect_boundary_edges();
  void check_conformity() const;
  void check_folds() const;

  int index_base_;
  std::int64_t n_owned_elements_;
  std::vector<Vec2> nodes_;
  IndexArray element_offsets_;
  IndexArray element_nodes_;
  IndexArray node_element_offsets_;
  IndexArray node_elements_;
  IndexArray adjacent_;
  IndexArray boundary_elements_;
  std::vector<std::int32_t> boundary_local_edges_;
  // Shared by a mesh and its moved copies; compared by address only.
  std::shared_ptr<const int> topology_identity_;
};

}  // namespace vof
