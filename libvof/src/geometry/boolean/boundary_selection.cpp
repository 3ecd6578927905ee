#include "geometry/boolean/boundary_selection.hpp"

#include <utility>

#include "geometry/boolean/edge_rays.hpp"
#include "geometry/predicates.hpp"

namespace vof::boolean {
namespace {

bool in_result(BooleanOp op, bool in_a, bool in_b) {
  switch (op) {
    case BooleanOp::intersection:
      return in_a && in_b;
    case BooleanOp::union_:
      return in_a || in_b;
    case BooleanOp::difference:
      return in_a && !in_b;
  }
  return false;
}

// Inside A / inside B for the points next to a piece of boundary, on its left
// and on its right.
struct SideStatus {
  bool left[2];
  bool right[2];
};

SideStatus along(SideStatus s, bool reversed) {
  if (reversed) std::swap(s.left, s.right);
  return s;
}

// Sub-edges incident to every node, in CSR form.
struct Incidence {
  std::pmr::vector<int> first, sub_edges;
  std::span<const int> at(int node) const {
    const auto k = static_cast<std::size_t>(node);
    return {sub_edges.data() + first[k], static_cast<std::size_t>(first[k + 1] - first[k])};
  }
};

Incidence incidence(const BoundaryGraph& g, std::pmr::memory_resource* memory) {
  Incidence inc{std::pmr::vector<int>(g.nodes.size() + 1, 0, memory), std::pmr::vector<int>(memory)};
  for (const SubEdge& s : g.sub_edges) {
    ++inc.first[static_cast<std::size_t>(s.from) + 1];
    ++inc.first[static_cast<std::size_t>(s.to) + 1];
  }
  for (std::size_t k = 0; k < g.nodes.size(); ++k) inc.first[k + 1] += inc.first[k];
  inc.sub_edges.resize(static_cast<std::size_t>(inc.first.back()));
  std::pmr::vector<int> cursor(inc.first.begin(), inc.first.end() - 1, memory);
  for (std::size_t i = 0; i < g.sub_edges.size(); ++i) {
    for (const int node : {g.sub_edges[i].from, g.sub_edges[i].to}) {
      inc.sub_edges[static_cast<std::size_t>(cursor[static_cast<std::size_t>(node)]++)] = static_cast<int>(i);
    }
  }
  return inc;
}

// Sign of cross(d, x) for the direction d = (1, +0) just above the +x axis.
int cross_from_ray_direction(const Ray& x) {
  const double dy = x.head.y - x.tail.y, dx = x.head.x - x.tail.x;  // signs are exact
  return dy != 0.0 ? (dy > 0.0 ? 1 : -1) : (dx > 0.0 ? -1 : 1);
}

// Turning clockwise from d = (1, +0), is ray x reached before ray y?
bool clockwise_from_ray_direction_before(const Ray& x, const Ray& y) {
  const int hx = 1 + cross_from_ray_direction(x), hy = 1 + cross_from_ray_direction(y);  // 0 or 2
  if (hx != hy) return hx < hy;
  return cross_sign(x.tail, x.head, y.tail, y.head) < 0;
}

// The anchor of the labelling: the status of both sides of sub-edge `out`
// where it leaves the input vertex `node`, exactly. The ray from the vertex
// in +x direction, just above the axis (the half-open rule counts a vertex at
// its height as below), lies in one sector around the vertex; its crossings
// with the edges that do not contain the vertex give that sector's status,
// and turning clockwise from the ray to `out` flips it at every sub-edge
// passed, up to the left side of `out`.
SideStatus status_leaving_vertex(const BoundaryGraph& g, std::span<const int> incident, int node, int out) {
  const Vec2 v = g.nodes[static_cast<std::size_t>(node)].point;
  const auto contains_v = [&](int edge) {
    for (const int s : incident) {
      for (const int e : g.covering_edges(g.sub_edges[static_cast<std::size_t>(s)])) {
        if (e == edge) return true;
      }
    }
    return false;
  };
  SideStatus status;
  for (const Operand operand : {operand_a, operand_b}) {
    bool inside = false;
    for (int k = g.first_edge[operand]; k < g.first_edge[operand + 1]; ++k) {
      const InputEdge& e = g.edges[static_cast<std::size_t>(k)];
      if ((e.from.y > v.y) == (e.to.y > v.y)) continue;
      const int side = orient2d(e.from, e.to, v);
      if ((e.to.y > e.from.y ? side > 0 : side < 0) && !contains_v(k)) inside = !inside;  // v left of e
    }
    status.left[operand] = inside;
  }
  const Ray o = ray_from(g, node, out);
  for (const int s : incident) {
    if (s == out || !clockwise_from_ray_direction_before(ray_from(g, node, s), o)) continue;
    for (const Operand operand : {operand_a, operand_b}) {
      if (g.sub_edges[static_cast<std::size_t>(s)].odd_cover[operand]) status.left[operand] = !status.left[operand];
    }
  }
  const SubEdge& leaving = g.sub_edges[static_cast<std::size_t>(out)];
  for (const Operand operand : {operand_a, operand_b}) {
    status.right[operand] = status.left[operand] != leaving.odd_cover[operand];
  }
  return status;
}

// Kim & Kim's labels at a degenerate node, from the order of the sub-edges
// around it: arriving along `in` and leaving along `out`, the left side of
// the boundary sweeps clockwise from `in` to `out` and the right side
// counter-clockwise; every sub-edge swept flips the status of each operand
// that covers it an odd number of times.
void status_through_node(const BoundaryGraph& g, std::span<const int> incident, int node, int in, int out,
                         SideStatus& status) {
  if (in == out) {  // turning back along the same sub-edge, both sides keep their sector
    std::swap(status.left, status.right);
    return;
  }
  const Ray r = ray_from(g, node, in), o = ray_from(g, node, out);
  for (const int s : incident) {
    if (s == in || s == out) continue;
    const SubEdge& swept = g.sub_edges[static_cast<std::size_t>(s)];
    bool* side = clockwise_before(r, ray_from(g, node, s), o) ? status.left : status.right;
    for (const Operand operand : {operand_a, operand_b}) {
      if (swept.odd_cover[operand]) side[operand] = !side[operand];
    }
  }
}

}  // namespace

std::pmr::vector<DirectedEdge> select_result_boundary(const BoundaryGraph& graph, BooleanOp op) {
  std::pmr::memory_resource* memory = graph.sub_edges.get_allocator().resource();
  std::pmr::vector<SideStatus> status(graph.sub_edges.size(), memory);
  std::pmr::vector<char> labelled(graph.sub_edges.size(), 0, memory);
  const Incidence around = incidence(graph, memory);
  for (const Operand operand : {operand_a, operand_b}) {
    const int begin = graph.first_piece[operand], end = graph.first_piece[operand + 1], n = end - begin;
    if (n == 0) continue;
    const auto piece_at = [&](int k) -> const BoundaryPiece& { return graph.pieces[static_cast<std::size_t>(begin + k)]; };
    SideStatus current;  // of the current piece, in its direction
    {  // anchored at the first input vertex of the operand
      const BoundaryPiece& piece = piece_at(0);
      const auto index = static_cast<std::size_t>(piece.sub_edge);
      const int vertex = graph.edges[static_cast<std::size_t>(piece.edge)].from_node;
      if (!labelled[index]) {
        status[index] = along(status_leaving_vertex(graph, around.at(vertex), vertex, piece.sub_edge),
                              graph.sub_edges[index].from != vertex);
        labelled[index] = 1;
      }
      current = along(status[index], piece.reversed);
    }
    // GH's propagation along the boundary: through a node that joins two
    // pieces only, nothing changes; through a simple crossing with one other
    // edge, the status of that edge's operand flips on both sides (GH's
    // alternation of entry and exit); other nodes are degenerate vertices.
    for (int k = 1; k < n; ++k) {
      const BoundaryPiece& previous = piece_at(k - 1);
      const BoundaryPiece& piece = piece_at(k);
      const auto index = static_cast<std::size_t>(piece.sub_edge);
      if (labelled[index]) {
        current = along(status[index], piece.reversed);
        continue;
      }
      const Node& node = graph.nodes[static_cast<std::size_t>(previous.end_node)];
      if (node.degree == 4 && node.crossing_edge[0] >= 0) {
        const Operand first_operand = graph.edges[static_cast<std::size_t>(node.crossing_edge[0])].operand;
        const Operand second_operand = graph.edges[static_cast<std::size_t>(node.crossing_edge[1])].operand;
        const Operand crossed = first_operand != operand ? first_operand : second_operand;
        current.left[crossed] = !current.left[crossed];
        current.right[crossed] = !current.right[crossed];
      } else if (node.degree != 2) {
        status_through_node(graph, around.at(previous.end_node), previous.end_node, previous.sub_edge,
                            piece.sub_edge, current);
      }
      status[index] = along(current, piece.reversed);
      labelled[index] = 1;
    }
  }

  std::pmr::vector<DirectedEdge> boundary(memory);
  boundary.reserve(graph.sub_edges.size());
  for (std::size_t i = 0; i < graph.sub_edges.size(); ++i) {
    const SubEdge& s = graph.sub_edges[i];
    const bool result_left = in_result(op, status[i].left[operand_a], status[i].left[operand_b]);
    const bool result_right = in_result(op, status[i].right[operand_a], status[i].right[operand_b]);
    if (result_left == result_right) continue;
    const int sub_edge = static_cast<int>(i);
    boundary.push_back(result_left ? DirectedEdge{s.from, s.to, sub_edge} : DirectedEdge{s.to, s.from, sub_edge});
  }
  return boundary;
}

}  // namespace vof::boolean
