// Intersection phase of Greiner & Hormann (1998) generalised to degenerate
// input after Kim & Kim (2006): every edge of A and B is split at every point
// where it meets another edge (a crossing, a vertex on the edge, the ends of
// an overlap), and the pieces are collected as sub-edges of a planar graph
// whose nodes are the input vertices and the crossing points. Edges of the
// same polygon are intersected too, so self-intersections are resolved in the
// same pass. Pieces covered by several edges (shared or overlapping edges)
// become one sub-edge that remembers how often each polygon covers it.
#pragma once

#include <cstdint>
#include <memory_resource>
#include <span>
#include <vector>

#include "geometry/vec2.hpp"

namespace vof::boolean {

/// Index of the two operands.
enum Operand : int { operand_a = 0, operand_b = 1 };

/// An edge of an input polygon, from vertex i to vertex i+1 (zero-length
/// edges of repeated vertices are dropped).
struct InputEdge {
  Vec2 from, to;
  int from_node = -1, to_node = -1;
  Operand operand = operand_a;
};

/// A node: an input vertex (crossing_edge == -1) or the crossing point of the
/// interiors of two input edges (rounded; the edges are kept to decide
/// identity exactly).
struct Node {
  Vec2 point;
  int crossing_edge[2] = {-1, -1};
  int degree = 0;      ///< number of edge pieces ending here
  double error = 0.0;  ///< bound on |rounded - exact| per coordinate (0 for a vertex)
};

/// A piece of the boundary between two nodes, with no node in its interior;
/// from -> to runs along the first covering input edge.
struct SubEdge {
  int from = -1, to = -1;        ///< direction of the first covering input edge
  bool odd_cover[2] = {};        ///< covered an odd number of times by A / by B
  int cover_begin = 0, cover_end = 0;  ///< its covering input edges in BoundaryGraph::covers
};

/// A piece of an operand's boundary between consecutive nodes, in the order
/// of the boundary (the GH vertex list with the intersections inserted).
struct BoundaryPiece {
  int sub_edge = -1;      ///< index into sub_edges
  bool reversed = false;  ///< runs against the direction of the sub-edge
  int end_node = -1;
  int edge = -1;          ///< the input edge it is part of
};

struct BoundaryGraph {
  explicit BoundaryGraph(std::pmr::memory_resource* memory)
      : edges(memory), nodes(memory), sub_edges(memory), covers(memory), pieces(memory) {}

  std::pmr::vector<InputEdge> edges;  ///< edges of A, then of B
  int first_edge[3] = {};        ///< edges of operand k: [first_edge[k], first_edge[k+1])
  std::pmr::vector<Node> nodes;
  /// All sub-edges; one covered an even number of times by both operands
  /// bounds no even-odd region.
  std::pmr::vector<SubEdge> sub_edges;
  std::pmr::vector<int> covers;
  /// Boundary pieces of operand k: [first_piece[k], first_piece[k+1]).
  std::pmr::vector<BoundaryPiece> pieces;
  int first_piece[3] = {};

  std::span<const int> covering_edges(const SubEdge& s) const {
    return {covers.data() + s.cover_begin, static_cast<std::size_t>(s.cover_end - s.cover_begin)};
  }
};

/// The graph of A and B; its arrays and all scratch memory come from `memory`.
BoundaryGraph build_boundary_graph(std::span<const Vec2> a, std::span<const Vec2> b,
                                   std::pmr::memory_resource* memory);

}  // namespace vof::boolean
