// Labelling phase of Greiner & Hormann with the degenerate-case labels of
// Kim & Kim (2006): each sub-edge learns whether the regions on its two sides
// lie inside A and inside B (even-odd rule); it bounds the result of the
// Boolean operation exactly when the operation is true on one side and false
// on the other, and is oriented so that the result lies on its left.
#pragma once

#include <memory_resource>
#include <vector>

#include "geometry/boolean/boundary_graph.hpp"
#include "geometry/polygon_boolean.hpp"

namespace vof::boolean {

struct DirectedEdge {
  int from, to;  ///< nodes; the result lies on the left
  int sub_edge;
};

/// The result's boundary, in memory from the graph's memory resource.
std::pmr::vector<DirectedEdge> select_result_boundary(const BoundaryGraph& graph, BooleanOp op);

}  // namespace vof::boolean
