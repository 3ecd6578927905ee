#include "geometry/boolean/edge_rays.hpp"

#include "geometry/predicates.hpp"

namespace vof::boolean {

Ray ray_from(const BoundaryGraph& g, int node, int sub_edge) {
  const SubEdge& s = g.sub_edges[static_cast<std::size_t>(sub_edge)];
  // from -> to runs along the first covering input edge
  const InputEdge& e = g.edges[static_cast<std::size_t>(g.covers[static_cast<std::size_t>(s.cover_begin)])];
  return s.from == node ? Ray{sub_edge, e.from, e.to} : Ray{sub_edge, e.to, e.from};
}

bool clockwise_before(const Ray& r, const Ray& x, const Ray& y) {
  // Clockwise angle from r in classes 0: (0, pi), 1: pi, 2: (pi, 2 pi).
  const auto half = [&](const Ray& w) { return 1 + cross_sign(r.tail, r.head, w.tail, w.head); };
  const int hx = half(x), hy = half(y);
  if (hx != hy) return hx < hy;
  return hx != 1 && cross_sign(x.tail, x.head, y.tail, y.head) < 0;
}

}  // namespace vof::boolean
