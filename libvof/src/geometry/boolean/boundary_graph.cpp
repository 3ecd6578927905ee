#include "geometry/boolean/boundary_graph.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/boolean/exact_crossing.hpp"
#include "geometry/predicates.hpp"

namespace vof::boolean {
namespace {

constexpr double unit_roundoff = std::numeric_limits<double>::epsilon() / 2;

void append_edges(std::span<const Vec2> polygon, Operand operand, std::pmr::vector<InputEdge>& edges) {
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = polygon[i], q = polygon[(i + 1) % n];
    if (!(p == q)) edges.push_back({p, q, -1, -1, operand});
  }
}

bool lexicographic_less(Vec2 p, Vec2 q) { return p.x < q.x || (p.x == q.x && p.y < q.y); }

bool in_box(Vec2 p, const InputEdge& e) {
  return std::min(e.from.x, e.to.x) <= p.x && p.x <= std::max(e.from.x, e.to.x) &&
         std::min(e.from.y, e.to.y) <= p.y && p.y <= std::max(e.from.y, e.to.y);
}

struct Box {
  double x0, x1, y0, y1;
};

Box bounding_box(const InputEdge& e) {
  return {std::min(e.from.x, e.to.x), std::max(e.from.x, e.to.x), std::min(e.from.y, e.to.y),
          std::max(e.from.y, e.to.y)};
}

bool overlap(const Box& p, const Box& q) { return p.x0 <= q.x1 && q.x0 <= p.x1 && p.y0 <= q.y1 && q.y0 <= p.y1; }

// Position of p along e (p on or very near e).
double parameter_on(const InputEdge& e, Vec2 p) {
  if (p == e.from) return 0.0;
  if (p == e.to) return 1.0;
  const Vec2 d = e.to - e.from;
  return dot(p - e.from, d) / dot(d, d);
}

struct Event {
  int edge;
  int node;
  double t;
  double t_error;  ///< bound on the rounding error of t
};

// A piece of an input edge between consecutive events, keyed by its
// unordered pair of nodes so that coinciding pieces can be merged.
struct Piece {
  int low, high;
  int from, to;
  int edge;
};

class GraphBuilder {
 public:
  GraphBuilder(BoundaryGraph& graph, std::pmr::memory_resource* memory)
      : g_(graph), memory_(memory), events_(memory) {}

  void create_vertex_nodes();
  void intersect_all_edges();
  void split_and_merge_edges();

 private:
  void intersect(int i, int j);
  int crossing_node(int i, int j);
  bool is_crossing_of(const Node& node, int i, int j) const;
  int side_of_line(int node, const InputEdge& line) const;
  bool precedes(const Event& u, const Event& v) const;
  void add_event(int edge, int node) {
    const InputEdge& e = g_.edges[static_cast<std::size_t>(edge)];
    if (node == e.from_node || node == e.to_node) return;
    const Node& n = g_.nodes[static_cast<std::size_t>(node)];
    const double length = std::max(std::abs(e.to.x - e.from.x), std::abs(e.to.y - e.from.y));
    events_.push_back({edge, node, parameter_on(e, n.point), 1.5 * n.error / length + 8 * unit_roundoff});
  }

  BoundaryGraph& g_;
  std::pmr::memory_resource* memory_;
  std::pmr::vector<Event> events_;
};

// Input vertices are nodes; exactly coinciding vertices (of A and B, or of
// one polygon touching itself) share one node.
void GraphBuilder::create_vertex_nodes() {
  struct Vertex {
    Vec2 point;
    int edge;
  };
  std::pmr::vector<Vertex> vertices(g_.edges.size(), memory_);
  for (std::size_t k = 0; k < g_.edges.size(); ++k) vertices[k] = {g_.edges[k].from, static_cast<int>(k)};
  std::sort(vertices.begin(), vertices.end(),
            [](const Vertex& u, const Vertex& v) { return lexicographic_less(u.point, v.point); });
  for (const Vertex& v : vertices) {
    if (g_.nodes.empty() || !(g_.nodes.back().point == v.point)) g_.nodes.push_back({v.point, {-1, -1}});
    g_.edges[static_cast<std::size_t>(v.edge)].from_node = static_cast<int>(g_.nodes.size()) - 1;
  }
  for (int operand = 0; operand < 2; ++operand) {
    for (int k = g_.first_edge[operand]; k < g_.first_edge[operand + 1]; ++k) {
      const int next = k + 1 < g_.first_edge[operand + 1] ? k + 1 : g_.first_edge[operand];
      g_.edges[static_cast<std::size_t>(k)].to_node = g_.edges[static_cast<std::size_t>(next)].from_node;
    }
  }
}

void GraphBuilder::intersect_all_edges() {
  const std::size_t n = g_.edges.size();
  std::pmr::vector<Box> boxes(n, memory_);
  for (std::size_t k = 0; k < n; ++k) boxes[k] = bounding_box(g_.edges[k]);
  for (std::size_t i = 0; i < n; ++i) {
    const InputEdge& p = g_.edges[i];
    for (std::size_t j = i + 1; j < n; ++j) {
      if (!overlap(boxes[i], boxes[j])) continue;
      const InputEdge& q = g_.edges[j];
      // Two edges of a polygon with a common vertex meet elsewhere only if
      // they fold back along each other.
      if (p.operand == q.operand && (p.to_node == q.from_node || q.to_node == p.from_node)) {
        const Vec2 other = p.to_node == q.from_node ? q.to : q.from;
        if (orient2d(p.from, p.to, other) != 0) continue;
      }
      intersect(static_cast<int>(i), static_cast<int>(j));
    }
  }
}

// Classifies how edges i and j meet, exactly, from the orientations of the
// end points: a proper crossing of the interiors (the GH intersection vertex)
// or the degenerate cases of Kim & Kim, in which an end point lies on the
// other edge (vertex on edge, vertex on vertex, ends of an overlap).
void GraphBuilder::intersect(int i, int j) {
  const InputEdge& p = g_.edges[static_cast<std::size_t>(i)];
  const InputEdge& q = g_.edges[static_cast<std::size_t>(j)];
  const int side_p0 = orient2d(q.from, q.to, p.from);
  const int side_p1 = orient2d(q.from, q.to, p.to);
  if (side_p0 == side_p1 && side_p0 != 0) return;
  const int side_q0 = orient2d(p.from, p.to, q.from);
  const int side_q1 = orient2d(p.from, p.to, q.to);
  if (side_q0 == side_q1 && side_q0 != 0) return;
  if (side_p0 != 0 && side_p1 != 0 && side_q0 != 0 && side_q1 != 0) {
    const int node = crossing_node(i, j);
    add_event(i, node);
    add_event(j, node);
    return;
  }
  if (side_p0 == 0 && in_box(p.from, q)) add_event(j, p.from_node);
  if (side_p1 == 0 && in_box(p.to, q)) add_event(j, p.to_node);
  if (side_q0 == 0 && in_box(q.from, p)) add_event(i, q.from_node);
  if (side_q1 == 0 && in_box(q.to, p)) add_event(i, q.to_node);
}

// Is `node` exactly the crossing point of edges i and j?
bool GraphBuilder::is_crossing_of(const Node& node, int i, int j) const {
  const InputEdge& p = g_.edges[static_cast<std::size_t>(i)];
  const InputEdge& q = g_.edges[static_cast<std::size_t>(j)];
  if (node.crossing_edge[0] < 0) return on_segment(node.point, p.from, p.to) && on_segment(node.point, q.from, q.to);
  const InputEdge& u = g_.edges[static_cast<std::size_t>(node.crossing_edge[0])];
  const InputEdge& v = g_.edges[static_cast<std::size_t>(node.crossing_edge[1])];
  for (const int line : {i, j}) {
    if (line == node.crossing_edge[0] || line == node.crossing_edge[1]) continue;
    const InputEdge& l = g_.edges[static_cast<std::size_t>(line)];
    if (orient2d_of_crossing(l.from, l.to, u.from, u.to, v.from, v.to) != 0) return false;
  }
  return true;
}

// Exact side of a node with respect to the line of an input edge.
int GraphBuilder::side_of_line(int node, const InputEdge& line) const {
  const Node& n = g_.nodes[static_cast<std::size_t>(node)];
  if (n.crossing_edge[0] < 0) return orient2d(line.from, line.to, n.point);
  const InputEdge& f = g_.edges[static_cast<std::size_t>(n.crossing_edge[0])];
  const InputEdge& h = g_.edges[static_cast<std::size_t>(n.crossing_edge[1])];
  if (&line == &f || &line == &h) return 0;
  return orient2d_of_crossing(line.from, line.to, f.from, f.to, h.from, h.to);
}

// Does event u come before event v (another node) along their edge? The
// rounded parameters decide when they differ by more than their error
// bounds (large for a crossing of nearly parallel edges); otherwise the exact
// order: two input vertices on the edge compare by a dot product, and a
// crossing node is compared through the side of a line through it that
// crosses the edge, so that nearly coincident nodes are never misordered.
bool GraphBuilder::precedes(const Event& u, const Event& v) const {
  if (std::abs(u.t - v.t) > u.t_error + v.t_error) return u.t < v.t;
  const InputEdge& e = g_.edges[static_cast<std::size_t>(u.edge)];
  const Node& nu = g_.nodes[static_cast<std::size_t>(u.node)];
  const Node& nv = g_.nodes[static_cast<std::size_t>(v.node)];
  if (nu.crossing_edge[0] < 0 && nv.crossing_edge[0] < 0) return dot_sign(nu.point, e.to, nv.point) > 0;
  // A defining edge of the crossing node that is not collinear with e.
  const bool u_is_crossing = nu.crossing_edge[0] >= 0;
  const Node& crossing = u_is_crossing ? nu : nv;
  const InputEdge* line = &g_.edges[static_cast<std::size_t>(crossing.crossing_edge[0])];
  if (orient2d(line->from, line->to, e.from) == 0 && orient2d(line->from, line->to, e.to) == 0) {
    line = &g_.edges[static_cast<std::size_t>(crossing.crossing_edge[1])];
  }
  // The other node lies beyond the crossing iff it is on the side of e.to.
  const int other_side = side_of_line(u_is_crossing ? v.node : u.node, *line);
  const bool other_beyond = other_side == orient2d(line->from, line->to, e.to);
  return u_is_crossing ? other_beyond : !other_beyond;
}

// The node at the crossing of edges i and j: constructed in double
// precision, unless an existing node is exactly the same point (a vertex of a
// third edge, or the crossing of another pair through the same point). Two
// distinct crossings may round to the same coordinates and stay two nodes.
int GraphBuilder::crossing_node(int i, int j) {
  const InputEdge& p = g_.edges[static_cast<std::size_t>(i)];
  const InputEdge& q = g_.edges[static_cast<std::size_t>(j)];
  const Vec2 dp = p.to - p.from, dq = q.to - q.from, w = q.from - p.from;
  const double numerator = cross(w, dq), denominator = cross(dp, dq);
  double t = numerator / denominator;
  // Forward error bound of t: the rounding of the differences and cross
  // products, amplified by 1 / |denominator| for nearly parallel edges,
  // where t is recomputed from exact cross products instead.
  const double numerator_error = 4 * unit_roundoff * (std::abs(w.x * dq.y) + std::abs(w.y * dq.x));
  const double denominator_error = 4 * unit_roundoff * (std::abs(dp.x * dq.y) + std::abs(dp.y * dq.x));
  double t_error = (numerator_error + std::abs(t) * denominator_error) / std::abs(denominator) + 2 * unit_roundoff;
  if (!(t_error <= 1e-12)) {  // also when the rounded denominator vanished
    t = crossing_parameter(p.from, p.to, q.from, q.to);
    t_error = 8 * unit_roundoff;
  }
  t = std::clamp(t, 0.0, 1.0);
  const Vec2 x = lerp(p.from, p.to, t);
  const double error = t_error * std::max(std::abs(dp.x), std::abs(dp.y)) +
                       4 * unit_roundoff * std::max({std::abs(p.from.x), std::abs(p.from.y), std::abs(x.x), std::abs(x.y)});
  // An existing node can be the same point only within both error bounds;
  // identity itself is decided exactly.
  for (std::size_t k = 0; k < g_.nodes.size(); ++k) {
    const Node& node = g_.nodes[k];
    const double radius = error + node.error;
    if (std::abs(node.point.x - x.x) > radius || std::abs(node.point.y - x.y) > radius) continue;
    if (is_crossing_of(node, i, j)) return static_cast<int>(k);
  }
  g_.nodes.push_back({x, {i, j}, 0, error});
  return static_cast<int>(g_.nodes.size()) - 1;
}

// GH's insertion of the intersection vertices into both polygons, sorted by
// their parameter along the edge; then coinciding pieces (shared edges,
// overlaps, edges traversed twice) are merged and counted per operand.
void GraphBuilder::split_and_merge_edges() {
  std::sort(events_.begin(), events_.end(), [&](const Event& u, const Event& v) {
    if (u.edge != v.edge) return u.edge < v.edge;
    return u.node != v.node && precedes(u, v);
  });
  const int n_edges = static_cast<int>(g_.edges.size());
  std::pmr::vector<Piece> pieces(memory_);  // in boundary order: A's edges, then B's
  pieces.reserve(g_.edges.size() + events_.size());
  g_.first_piece[operand_b] = -1;
  std::size_t next_event = 0;
  for (int k = 0; k < n_edges; ++k) {
    if (k == g_.first_edge[operand_b]) g_.first_piece[operand_b] = static_cast<int>(pieces.size());
    const InputEdge& e = g_.edges[static_cast<std::size_t>(k)];
    int previous = e.from_node;
    const auto piece_to = [&](int node) {
      if (node == previous) return;
      pieces.push_back({std::min(previous, node), std::max(previous, node), previous, node, k});
      ++g_.nodes[static_cast<std::size_t>(previous)].degree;
      ++g_.nodes[static_cast<std::size_t>(node)].degree;
      previous = node;
    };
    for (; next_event < events_.size() && events_[next_event].edge == k; ++next_event) {
      piece_to(events_[next_event].node);
    }
    piece_to(e.to_node);
  }
  if (g_.first_piece[operand_b] < 0) g_.first_piece[operand_b] = static_cast<int>(pieces.size());
  g_.first_piece[2] = static_cast<int>(pieces.size());

  // A piece can coincide with another one only if at each of its ends more
  // than two pieces meet, or the boundary folds back onto it there.
  g_.pieces.resize(pieces.size());
  std::pmr::vector<int> shared(memory_);
  for (int operand = 0; operand < 2; ++operand) {
    const int begin = g_.first_piece[operand], end = g_.first_piece[operand + 1];
    for (int k = begin; k < end; ++k) {
      const Piece& piece = pieces[static_cast<std::size_t>(k)];
      const Piece& before = pieces[static_cast<std::size_t>(k > begin ? k - 1 : end - 1)];
      const Piece& after = pieces[static_cast<std::size_t>(k + 1 < end ? k + 1 : begin)];
      const bool open_start = g_.nodes[static_cast<std::size_t>(piece.from)].degree > 2 || before.from == piece.to;
      const bool open_end = g_.nodes[static_cast<std::size_t>(piece.to)].degree > 2 || after.to == piece.from;
      if (open_start && open_end) shared.push_back(k);
    }
  }
  std::pmr::vector<char> is_shared(pieces.size(), 0, memory_);
  for (const int k : shared) is_shared[static_cast<std::size_t>(k)] = 1;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    if (is_shared[k]) continue;
    const Piece& piece = pieces[k];
    SubEdge s;
    s.from = piece.from;
    s.to = piece.to;
    s.odd_cover[g_.edges[static_cast<std::size_t>(piece.edge)].operand] = true;
    s.cover_begin = static_cast<int>(g_.covers.size());
    g_.covers.push_back(piece.edge);
    s.cover_end = s.cover_begin + 1;
    g_.sub_edges.push_back(s);
    g_.pieces[k] = {static_cast<int>(g_.sub_edges.size()) - 1, false, piece.to, piece.edge};
  }
  std::sort(shared.begin(), shared.end(), [&](int i, int j) {
    const Piece &u = pieces[static_cast<std::size_t>(i)], &v = pieces[static_cast<std::size_t>(j)];
    if (u.low != v.low) return u.low < v.low;
    if (u.high != v.high) return u.high < v.high;
    return u.edge < v.edge;
  });
  for (std::size_t begin = 0; begin < shared.size();) {
    const Piece& head = pieces[static_cast<std::size_t>(shared[begin])];
    SubEdge s;
    s.from = head.from;
    s.to = head.to;
    s.cover_begin = static_cast<int>(g_.covers.size());
    std::size_t end = begin;
    for (; end < shared.size(); ++end) {
      const Piece& piece = pieces[static_cast<std::size_t>(shared[end])];
      if (piece.low != head.low || piece.high != head.high) break;
      g_.covers.push_back(piece.edge);
      const int operand = g_.edges[static_cast<std::size_t>(piece.edge)].operand;
      s.odd_cover[operand] = !s.odd_cover[operand];
    }
    s.cover_end = static_cast<int>(g_.covers.size());
    g_.sub_edges.push_back(s);
    for (std::size_t k = begin; k < end; ++k) {
      const Piece& piece = pieces[static_cast<std::size_t>(shared[k])];
      g_.pieces[static_cast<std::size_t>(shared[k])] = {static_cast<int>(g_.sub_edges.size()) - 1,
                                                        piece.from != s.from, piece.to, piece.edge};
    }
    begin = end;
  }
}

}  // namespace

BoundaryGraph build_boundary_graph(std::span<const Vec2> a, std::span<const Vec2> b,
                                   std::pmr::memory_resource* memory) {
  BoundaryGraph graph(memory);
  graph.edges.reserve(a.size() + b.size());
  append_edges(a, operand_a, graph.edges);
  graph.first_edge[1] = static_cast<int>(graph.edges.size());
  append_edges(b, operand_b, graph.edges);
  graph.first_edge[2] = static_cast<int>(graph.edges.size());
  graph.nodes.reserve(graph.edges.size() + 8);

  GraphBuilder builder(graph, memory);
  builder.create_vertex_nodes();
  builder.intersect_all_edges();
  builder.split_and_merge_edges();
  return graph;
}

}  // namespace vof::boolean
