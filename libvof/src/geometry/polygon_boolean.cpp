// General polygon clipping after Greiner & Hormann (1998) with the
// degenerate cases of Kim & Kim (2006), Sect. 5.2 "Clipped Polygon
// Collection". The three phases of GH, each in its own file:
//  1. intersection (boolean/boundary_graph): all edges of A and B are split
//     where they meet, including A with A and B with B, so self-intersecting
//     input needs no separate treatment;
//  2. labelling (boolean/boundary_selection): inside/outside/on labels of
//     the pieces decide which bound the result, and in which direction;
//  3. tracing (boolean/boundary_tracing): the chosen pieces are linked into
//     simple loops, outer boundaries counter-clockwise and holes clockwise.
// Every classification comes from exact predicates; only the coordinates of
// crossing points are rounded. The intersection of two strictly convex
// polygons, the common case in VOF, takes a lean fast path instead
// (boolean/convex_intersection).
#include "geometry/polygon_boolean.hpp"

#include <array>
#include <cstddef>
#include <memory_resource>

#include "geometry/boolean/boundary_graph.hpp"
#include "geometry/boolean/boundary_selection.hpp"
#include "geometry/boolean/boundary_tracing.hpp"
#include "geometry/boolean/convex_intersection.hpp"
#include "geometry/polygon_area.hpp"

namespace vof {

double total_area(const PolygonSet& set) {
  double area = 0.0;
  for (std::int64_t k = 0; k < set.size(); ++k) area += signed_area(set.polygon(k));
  return area;
}

PolygonSet polygon_boolean_general(BooleanOp op, std::span<const Vec2> a, std::span<const Vec2> b) {
  // Scratch memory of all three phases: on the stack for polygons of the
  // size a VOF solver clips, so that only the result is allocated on the heap.
  std::array<std::byte, 16384> scratch;
  std::pmr::monotonic_buffer_resource memory(scratch.data(), scratch.size());
  const boolean::BoundaryGraph graph = boolean::build_boundary_graph(a, b, &memory);
  return boolean::trace_result_polygons(graph, boolean::select_result_boundary(graph, op));
}

PolygonSet polygon_boolean(BooleanOp op, std::span<const Vec2> a, std::span<const Vec2> b) {
  if (op == BooleanOp::intersection) {
    const int orientation_a = boolean::strictly_convex_orientation(a);
    if (orientation_a != 0) {
      const int orientation_b = boolean::strictly_convex_orientation(b);
      if (orientation_b != 0) return boolean::intersect_convex(a, orientation_a, b, orientation_b);
    }
  }
  return polygon_boolean_general(op, a, b);
}

}  // namespace vof
