#include "geometry/boolean/boundary_tracing.hpp"

#include <algorithm>

#include "common/error.hpp"
#include "geometry/boolean/edge_rays.hpp"
#include "geometry/boolean/polygon_output.hpp"
#include "geometry/predicates.hpp"

namespace vof::boolean {
namespace {

// Successor of every directed edge: at its end node, the first outgoing edge
// clockwise from the edge itself, which bounds the same sector of the result.
std::pmr::vector<int> link_edges(const BoundaryGraph& graph, const std::pmr::vector<DirectedEdge>& boundary) {
  const std::pmr::vector<Node>& nodes = graph.nodes;
  std::pmr::memory_resource* memory = boundary.get_allocator().resource();
  const std::size_t m = boundary.size();
  std::pmr::vector<int> first_out(nodes.size() + 1, 0, memory);
  for (const DirectedEdge& e : boundary) ++first_out[static_cast<std::size_t>(e.from) + 1];
  for (std::size_t k = 0; k < nodes.size(); ++k) first_out[k + 1] += first_out[k];
  std::pmr::vector<int> outgoing(m, memory);
  {
    std::pmr::vector<int> cursor(first_out.begin(), first_out.end() - 1, memory);
    for (std::size_t e = 0; e < m; ++e) {
      outgoing[static_cast<std::size_t>(cursor[static_cast<std::size_t>(boundary[e].from)]++)] = static_cast<int>(e);
    }
  }
  std::pmr::vector<int> successor(m, -1, memory);
  std::pmr::vector<char> taken(m, 0, memory);
  for (std::size_t e = 0; e < m; ++e) {
    const auto v = static_cast<std::size_t>(boundary[e].to);
    const int begin = first_out[v], end = first_out[v + 1];
    if (begin == end) throw Error(VOF_ERROR_INTERNAL, "polygon Boolean operation: result boundary does not close");
    int best = outgoing[static_cast<std::size_t>(begin)];
    if (end - begin > 1) {
      const int node = boundary[e].to;
      const auto ray = [&](int edge) {
        return ray_from(graph, node, boundary[static_cast<std::size_t>(edge)].sub_edge);
      };
      const Ray back = ray(static_cast<int>(e));
      Ray best_ray = ray(best);
      for (int k = begin + 1; k < end; ++k) {
        const int candidate = outgoing[static_cast<std::size_t>(k)];
        const Ray candidate_ray = ray(candidate);
        if (clockwise_before(back, candidate_ray, best_ray)) {
          best = candidate;
          best_ray = candidate_ray;
        }
      }
    }
    if (taken[static_cast<std::size_t>(best)]) {
      throw Error(VOF_ERROR_INTERNAL, "polygon Boolean operation: result boundary is inconsistent at a node");
    }
    taken[static_cast<std::size_t>(best)] = 1;
    successor[e] = best;
  }
  return successor;
}

void append_polygon(const std::pmr::vector<Node>& nodes, const int* loop, std::size_t n, PolygonSet& result) {
  for (std::size_t k = 0; k < n; ++k) result.vertices.push_back(nodes[static_cast<std::size_t>(loop[k])].point);
  close_polygon(result);
}

// For every node, a representative of the nodes within rounding of it:
// distinct crossing points may round to (nearly) one point, where a loop must
// be split as well to stay simple.
std::pmr::vector<int> coordinate_classes(const std::pmr::vector<Node>& nodes, std::pmr::memory_resource* memory) {
  std::pmr::vector<int> order(nodes.size(), memory), representative(nodes.size(), memory);
  for (std::size_t k = 0; k < nodes.size(); ++k) order[k] = static_cast<int>(k);
  const auto point = [&](int k) { return nodes[static_cast<std::size_t>(k)].point; };
  std::sort(order.begin(), order.end(), [&](int i, int j) {
    const Vec2 p = point(i), q = point(j);
    return p.x < q.x || (p.x == q.x && (p.y < q.y || (p.y == q.y && i < j)));
  });
  for (std::size_t k = 0; k < order.size(); ++k) {
    const int node = order[k];
    representative[static_cast<std::size_t>(node)] = node;
    for (std::size_t j = k; j-- > 0;) {
      if (!within_rounding(Vec2{point(order[j]).x, point(node).y}, point(node))) break;  // too far in x
      if (within_rounding(point(order[j]), point(node))) {
        representative[static_cast<std::size_t>(node)] = representative[static_cast<std::size_t>(order[j])];
        break;
      }
    }
  }
  return representative;
}

}  // namespace

PolygonSet trace_result_polygons(const BoundaryGraph& graph, const std::pmr::vector<DirectedEdge>& boundary) {
  const std::pmr::vector<Node>& nodes = graph.nodes;
  std::pmr::memory_resource* memory = boundary.get_allocator().resource();
  PolygonSet result;
  if (boundary.empty()) return result;
  const std::pmr::vector<int> successor = link_edges(graph, boundary);
  result.vertices.reserve(boundary.size());
  std::pmr::vector<char> visited(boundary.size(), 0, memory);
  const std::pmr::vector<int> point_of = coordinate_classes(nodes, memory);
  std::pmr::vector<int> position(nodes.size(), -1, memory);  // of a point on the open path
  std::pmr::vector<int> path(memory);
  for (std::size_t start = 0; start < boundary.size(); ++start) {
    if (visited[start]) continue;
    auto e = static_cast<int>(start);
    do {
      visited[static_cast<std::size_t>(e)] = 1;
      const int v = boundary[static_cast<std::size_t>(e)].from;
      int& at = position[static_cast<std::size_t>(point_of[static_cast<std::size_t>(v)])];
      if (at >= 0) {  // the path closes a loop at v: split it off
        append_polygon(nodes, path.data() + at, path.size() - static_cast<std::size_t>(at), result);
        for (std::size_t k = static_cast<std::size_t>(at) + 1; k < path.size(); ++k) {
          position[static_cast<std::size_t>(point_of[static_cast<std::size_t>(path[k])])] = -1;
        }
        path.resize(static_cast<std::size_t>(at) + 1);
      } else {
        at = static_cast<int>(path.size());
        path.push_back(v);
      }
      e = successor[static_cast<std::size_t>(e)];
    } while (e != static_cast<int>(start));
    append_polygon(nodes, path.data(), path.size(), result);
    for (const int v : path) position[static_cast<std::size_t>(point_of[static_cast<std::size_t>(v)])] = -1;
    path.clear();
  }
  return result;
}

}  // namespace vof::boolean
