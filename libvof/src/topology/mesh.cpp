// Queries of a Mesh derived on demand: corner neighbours, element volumes and
// the geometry of the boundary ghosts. (Construction is in mesh_build.cpp.)
#include "topology/mesh.hpp"

#include <algorithm>

namespace vof {
namespace {

// Mirror image of p across the line through a and b (a != b). Points on the
// line map to themselves exactly; for an axis-parallel line the image is the
// correctly rounded exact mirror.
Vec2 reflect(Vec2 p, Vec2 a, Vec2 b) {
  if (a.y == b.y) return {p.x, 2.0 * a.y - p.y};
  if (a.x == b.x) return {2.0 * a.x - p.x, p.y};
  const Vec2 d = b - a;
  const double s = cross(d, p - a) / dot(d, d);  // p - a = t d + s (-d.y, d.x)
  return {p.x + 2.0 * s * d.y, p.y - 2.0 * s * d.x};
}

}  // namespace

// The paper's recipe: copy the Alg. 3 lists of the nodes of e, then delete
// e itself and its edge neighbours adj(e, I) from Alg. 4.
void Mesh::corner_neighbours(std::int64_t e, std::vector<std::int64_t>& result) const {
  result.clear();
  for (int local = 0; local < element_size(e); ++local) {
    for (const std::int64_t f : node_elements(global_node(e, local))) {
      if (f != e) result.push_back(f);
    }
  }
  std::sort(result.begin(), result.end());
  const auto n_candidates = static_cast<std::size_t>(std::unique(result.begin(), result.end()) - result.begin());
  result.resize(n_candidates);

  // The edge neighbours go to the tail, sorted; the candidates not in the
  // tail are then compacted to the front.
  for (int edge = 0; edge < element_size(e); ++edge) {
    if (adj(e, edge) >= 0) result.push_back(adj(e, edge));
  }
  std::sort(result.begin() + static_cast<std::ptrdiff_t>(n_candidates), result.end());
  std::size_t kept = 0;
  std::size_t neighbour = n_candidates;
  for (std::size_t i = 0; i < n_candidates; ++i) {
    while (neighbour < result.size() && result[neighbour] < result[i]) ++neighbour;
    if (neighbour < result.size() && result[neighbour] == result[i]) continue;
    result[kept++] = result[i];
  }
  result.resize(kept);
}

std::int64_t Mesh::boundary_ghost(std::int64_t e, int edge) const noexcept {
  std::int64_t lo = 0, hi = n_boundary_edges();
  while (lo < hi) {  // first ghost of an element >= e
    const std::int64_t mid = lo + (hi - lo) / 2;
    if (boundary_element(mid) < e) lo = mid + 1;
    else hi = mid;
  }
  for (std::int64_t g = lo; g < n_boundary_edges() && boundary_element(g) == e; ++g) {
    if (boundary_local_edge(g) == edge) return g;
  }
  return -1;
}

Vec2 Mesh::ghost_vertex(std::int64_t g, int j) const noexcept {
  const std::int64_t e = boundary_element(g);
  const int edge = boundary_local_edge(g);
  const int n = element_size(e);
  const Vec2 a = node(global_node(e, edge));
  const Vec2 b = node(global_node(e, next(e, edge)));
  const int source = (edge + 1 - j + n) % n;  // (next(I) - j) mod n_en
  return reflect(node(global_node(e, source)), a, b);
}

double Mesh::element_volume(std::int64_t e) const noexcept {
  const int n = element_size(e);
  const Vec2 o = node(global_node(e, 0));
  double twice_area = 0.0;
  Vec2 previous = node(global_node(e, 1)) - o;
  for (int i = 2; i < n; ++i) {
    const Vec2 current = node(global_node(e, i)) - o;
    twice_area += cross(previous, current);
    previous = current;
  }
  return 0.5 * twice_area;
}

std::size_t Mesh::memory_bytes() const noexcept {
  return sizeof(*this) + nodes_.capacity() * sizeof(Vec2) + element_offsets_.memory_bytes() +
         element_nodes_.memory_bytes() + node_element_offsets_.memory_bytes() +
         node_elements_.memory_bytes() + adjacent_.memory_bytes() + boundary_elements_.memory_bytes() +
         boundary_local_edges_.capacity() * sizeof(std::int32_t);
}

}  // namespace vof
