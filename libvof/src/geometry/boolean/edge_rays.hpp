// The order of the sub-edges around a node. Nodes at rounded crossing points
// may coincide or nearly coincide, so the angular order is never taken from
// node coordinates: each sub-edge leaves a node in the exact direction of an
// input edge that carries it, and directions are compared exactly
// (cross_sign of predicates.hpp).
#pragma once

#include "geometry/boolean/boundary_graph.hpp"
#include "geometry/vec2.hpp"

namespace vof::boolean {

/// A sub-edge seen from one of its nodes, with the direction head - tail.
struct Ray {
  int sub_edge;
  Vec2 tail, head;
};

Ray ray_from(const BoundaryGraph& g, int node, int sub_edge);

/// Turning clockwise from ray r (exclusive), is ray x reached before ray y?
/// Neither may have the direction of r.
bool clockwise_before(const Ray& r, const Ray& x, const Ray& y);

}  // namespace vof::boolean
