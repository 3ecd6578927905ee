// Tracing phase of Greiner & Hormann: the selected sub-edges are linked into
// closed loops. Where several loops of the result meet at one node (Kim &
// Kim's degenerate vertices: polygons touching at a point, a hole touching
// the outer boundary), each incoming edge continues along the next outgoing
// edge clockwise, and a loop that still passes a node twice is split there,
// so that every output polygon is simple. Vertices where the boundary runs
// straight on are dropped.
#pragma once

#include <memory_resource>
#include <vector>

#include "geometry/boolean/boundary_graph.hpp"
#include "geometry/boolean/boundary_selection.hpp"
#include "geometry/polygon_boolean.hpp"

namespace vof::boolean {

/// Throws vof::Error(VOF_ERROR_INTERNAL) if the edges do not form closed
/// loops (a node with unequal numbers of incoming and outgoing edges).
/// Scratch memory comes from the boundary's memory resource.
PolygonSet trace_result_polygons(const BoundaryGraph& graph, const std::pmr::vector<DirectedEdge>& boundary);

}  // namespace vof::boolean
