// Conformity of a Mesh (issue 14): the elements tile their part of the plane
// once -- no hanging nodes, no overlapping elements, no folds. The element
// shapes (mesh_validate.cpp) and the edge pairing of Alg. 4 (mesh_build.cpp)
// are local; this is the global rule, checked once the free edges are known.
//
// A free edge is an edge of one element only: a boundary edge of an owned
// element, or the halo frontier. Alg. 4 pairs every other edge with the same
// edge run the opposite way, so the element boundaries, added up, cancel to
// the free edges: the number of elements covering a point p (off the edges)
// is the winding number of the free edges around p. The mesh is conforming
// when that number is 0 or 1 everywhere, which three checks establish:
//   (1) free edges meet only at common end nodes: no hanging node on one, no
//       crossing (exact, with a uniform-grid broad phase, ~O(B) for B free
//       edges);
//   (2) around every node the element corners cover each direction at most
//       once, and exactly once (winding number 1) at a node with no free
//       edge -- a fold without an inverted element fails here (O(N)); and
//       the domain boundary does not touch itself at a node (a pinched
//       node, which the remap cannot handle);
//   (3) next to one node of every free-edge loop, the winding number of all
//       free edges equals what the corners at that node cover there: no
//       other part of the mesh encloses the node (a block inside another).
// Given (1) and (2), the winding number next to any node is the corners'
// coverage there plus a constant, the same along a connected set of free
// edges (the side of a free edge is covered once at both of its ends), and
// every region between free edges touches one of their nodes; so (3) at one
// node per loop makes it 0 or 1 everywhere. (The loops touch only at pinches
// of the halo frontier.)
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "geometry/point_in_polygon.hpp"
#include "geometry/predicates.hpp"
#include "topology/mesh.hpp"
#include "topology/mesh_errors.hpp"
#include "topology/mesh_predicates.hpp"

namespace vof {
namespace {

using mesh_errors::element_label;
using mesh_errors::numbered;
using mesh_errors::throw_invalid_mesh;

// An edge of element e, from node X(I, e) to X(next(I), e), with no element
// across it (adj(e, I) is VOF_NO_ELEMENT or VOF_HALO_FRONTIER).
struct FreeEdge {
  std::int64_t element;
  std::int64_t tail, head;
};

std::vector<FreeEdge> free_edges(const Mesh& mesh) {
  std::vector<FreeEdge> edges;
  auto add = [&](std::int64_t e, int i) {
    edges.push_back({e, mesh.global_node(e, i), mesh.global_node(e, mesh.next(e, i))});
  };
  for (std::int64_t g = 0; g < mesh.n_boundary_edges(); ++g) add(mesh.boundary_element(g), mesh.boundary_local_edge(g));
  for (std::int64_t e = mesh.n_owned_elements(); e < mesh.n_elements(); ++e) {
    for (int i = 0; i < mesh.element_size(e); ++i) {
      if (mesh.adj(e, i) == VOF_HALO_FRONTIER) add(e, i);
    }
  }
  return edges;
}

// ------------------------------------------------------------------ messages

// "node 4, at (1, 0.5)," in the caller's index base, coordinates in the
// shortest form that reads back exactly.
std::string located_node(const Mesh& mesh, std::int64_t x) {
  auto text = [](double v) {
    char buffer[32];
    return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, v).ptr);
  };
  const Vec2 p = mesh.node(x);
  return "node " + numbered(x, mesh.index_base()) + ", at (" + text(p.x) + ", " + text(p.y) + "),";
}

// "edge 3-4 of element 2"
std::string edge_label(const Mesh& mesh, const FreeEdge& edge) {
  const int base = mesh.index_base();
  return "edge " + numbered(edge.tail, base) + "-" + numbered(edge.head, base) + " of " +
         element_label(edge.element, base);
}

// "elements 1, 2, 5": the Alg. 3 list of node x, the first eight of it.
std::string elements_around(const Mesh& mesh, std::int64_t x) {
  constexpr std::size_t listed = 8;
  const IndexRange elements = mesh.node_elements(x);
  std::string text = "elements";
  for (std::size_t k = 0; k < elements.size() && k < listed; ++k) {
    text += (k == 0 ? " " : ", ") + numbered(elements[k], mesh.index_base());
  }
  if (elements.size() > listed) text += ", ... (" + std::to_string(elements.size()) + " in all)";
  return text;
}

[[noreturn]] void throw_hanging_node(const Mesh& mesh, std::int64_t x, const FreeEdge& edge) {
  throw_invalid_mesh(located_node(mesh, x) + " lies on the " + edge_label(mesh, edge) +
                     ": the mesh is not conforming (hanging node)");
}

[[noreturn]] void throw_coincident_nodes(const Mesh& mesh, std::int64_t x, std::int64_t y) {
  throw_invalid_mesh(located_node(mesh, x) + " and node " + numbered(y, mesh.index_base()) +
                     " are at the same point on the mesh boundary: duplicate nodes (merge them so that the "
                     "elements on either side share them)");
}

// ------------------------------------------------------------------ broad phase

// A uniform grid of square cells over the free edges, each edge entered in
// every cell its bounding box touches, for (1) and (3). The cell size h is
// the root mean square of the edges' extents m = max(|dx|, |dy|): an edge
// touches at most (m/h + 2)^2 cells, all B edges together at most 9 B (sum
// of m/h <= B by Cauchy-Schwarz). Only occupied cells are stored, as sorted
// (row, column) keys, so one row is a contiguous run. The cell of a point is
// monotone in its coordinates whatever the rounding, so two edges whose
// boxes overlap always share a cell. With free edges of comparable length
// near each other a cell holds O(1) edges.
class EdgeGrid {
 public:
  EdgeGrid(const Mesh& mesh, std::span<const FreeEdge> edges);

  /// f(a, b) once for every two edges whose boxes share a cell (in the
  /// lowest cell they share).
  template <class F>
  void for_each_pair(F f) const;

  /// f(g) once for every edge whose box reaches the row of p at or to the
  /// right of p: every free edge a ray from p in +x direction can meet.
  template <class F>
  void for_each_right_of(Vec2 p, F f) const;

 private:
  struct Cell {
    std::uint32_t column = 0, row = 0;
  };
  // Columns and rows below 2^30: a grid coarser than the mean edge where the
  // mesh is very wide for its edges (parts far apart).
  static constexpr double max_cells = 1 << 30;

  Cell cell_of(Vec2 p) const {
    return {static_cast<std::uint32_t>((p.x - origin_.x) / size_),
            static_cast<std::uint32_t>((p.y - origin_.y) / size_)};
  }
  static std::uint64_t key(Cell c) { return std::uint64_t{c.row} << 32 | c.column; }

  Vec2 origin_;
  double size_ = 1.0;
  std::vector<Cell> lowest_;                                     // the lower left cell of each edge's box
  std::vector<std::pair<std::uint64_t, std::size_t>> entries_;  // (cell key, edge), sorted
};

EdgeGrid::EdgeGrid(const Mesh& mesh, std::span<const FreeEdge> edges) {
  if (edges.empty()) return;
  Vec2 lo = mesh.node(edges[0].tail), hi = lo;
  double longest = 0.0;
  for (const FreeEdge& edge : edges) {
    const Vec2 a = mesh.node(edge.tail), b = mesh.node(edge.head);
    lo = {std::min({lo.x, a.x, b.x}), std::min({lo.y, a.y, b.y})};
    hi = {std::max({hi.x, a.x, b.x}), std::max({hi.y, a.y, b.y})};
    longest = std::max({longest, std::abs(b.x - a.x), std::abs(b.y - a.y)});
  }
  double sum_squares = 0.0;  // of the extents relative to the longest: no overflow or underflow
  for (const FreeEdge& edge : edges) {
    const Vec2 d = mesh.node(edge.head) - mesh.node(edge.tail);
    const double m = std::max(std::abs(d.x), std::abs(d.y)) / longest;
    sum_squares += m * m;
  }
  origin_ = lo;
  size_ = std::max({longest * std::sqrt(sum_squares / static_cast<double>(edges.size())),
                    std::max(hi.x - lo.x, hi.y - lo.y) / max_cells, std::numeric_limits<double>::min()});

  lowest_.reserve(edges.size());
  for (std::size_t g = 0; g < edges.size(); ++g) {
    const Vec2 a = mesh.node(edges[g].tail), b = mesh.node(edges[g].head);
    const Cell first = cell_of({std::min(a.x, b.x), std::min(a.y, b.y)});
    const Cell last = cell_of({std::max(a.x, b.x), std::max(a.y, b.y)});
    lowest_.push_back(first);
    for (std::uint32_t row = first.row; row <= last.row; ++row) {
      for (std::uint32_t column = first.column; column <= last.column; ++column) {
        entries_.emplace_back(key({column, row}), g);
      }
    }
  }
  std::sort(entries_.begin(), entries_.end());
}

template <class F>
void EdgeGrid::for_each_pair(F f) const {
  for (std::size_t first = 0, last = 0; first < entries_.size(); first = last) {
    while (last < entries_.size() && entries_[last].first == entries_[first].first) ++last;
    for (std::size_t i = first; i < last; ++i) {
      for (std::size_t j = i + 1; j < last; ++j) {
        const std::size_t a = entries_[i].second, b = entries_[j].second;
        const Cell shared{std::max(lowest_[a].column, lowest_[b].column), std::max(lowest_[a].row, lowest_[b].row)};
        if (key(shared) == entries_[first].first) f(a, b);
      }
    }
  }
}

template <class F>
void EdgeGrid::for_each_right_of(Vec2 p, F f) const {
  const Cell start = cell_of(p);
  auto entry = std::lower_bound(entries_.begin(), entries_.end(), std::pair{key(start), std::size_t{0}});
  for (; entry != entries_.end() && entry->first >> 32 == start.row; ++entry) {
    const auto column = static_cast<std::uint32_t>(entry->first);
    if (column == std::max(lowest_[entry->second].column, start.column)) f(entry->second);
  }
}

// ------------------------------------------------------------------ (1) free edges meet at common nodes only

std::int64_t common_node(const FreeEdge& a, const FreeEdge& b) {
  if (a.tail == b.tail || a.tail == b.head) return a.tail;
  if (a.head == b.tail || a.head == b.head) return a.head;
  return -1;
}

std::int64_t other_end(const FreeEdge& edge, std::int64_t x) { return edge.tail == x ? edge.head : edge.tail; }

// Free edges a and b from their common node x (they cannot share both nodes:
// Alg. 4 paired or refused such edges) meet elsewhere only running the same
// way along one line; then the nearer far end lies on the other edge.
void check_edges_at_common_node(const Mesh& mesh, const FreeEdge& a, const FreeEdge& b, std::int64_t x) {
  const std::int64_t p = other_end(a, x), q = other_end(b, x);
  const Vec2 at = mesh.node(x), to_p = mesh.node(p), to_q = mesh.node(q);
  if (orient2d(at, to_p, to_q) != 0 || dot_sign(at, to_p, to_q) <= 0) return;
  if (to_p == to_q) throw_coincident_nodes(mesh, p, q);
  if (on_segment(to_q, at, to_p)) throw_hanging_node(mesh, q, a);
  throw_hanging_node(mesh, p, b);
}

// Free edges a and b with no common node must not meet at all: a node of
// one at a node of the other is a duplicate node, a node on the other edge
// a hanging node, and otherwise they cross.
void check_edges_apart(const Mesh& mesh, const FreeEdge& a, const FreeEdge& b) {
  const Vec2 a0 = mesh.node(a.tail), a1 = mesh.node(a.head), b0 = mesh.node(b.tail), b1 = mesh.node(b.head);
  if (!segments_meet(a0, a1, b0, b1)) return;
  for (const std::int64_t x : {a.tail, a.head}) {
    for (const std::int64_t y : {b.tail, b.head}) {
      if (mesh.node(x) == mesh.node(y)) throw_coincident_nodes(mesh, x, y);
    }
  }
  for (const std::int64_t y : {b.tail, b.head}) {
    if (on_segment(mesh.node(y), a0, a1)) throw_hanging_node(mesh, y, a);
  }
  for (const std::int64_t x : {a.tail, a.head}) {
    if (on_segment(mesh.node(x), b0, b1)) throw_hanging_node(mesh, x, b);
  }
  throw_invalid_mesh("the boundary " + edge_label(mesh, a) + " crosses the boundary " + edge_label(mesh, b) +
                     ": the elements overlap");
}

void check_free_edge_contacts(const Mesh& mesh, std::span<const FreeEdge> edges, const EdgeGrid& grid) {
  grid.for_each_pair([&](std::size_t g, std::size_t h) {
    const std::int64_t x = common_node(edges[g], edges[h]);
    if (x >= 0) check_edges_at_common_node(mesh, edges[g], edges[h], x);
    else check_edges_apart(mesh, edges[g], edges[h]);
  });
}

// ------------------------------------------------------------------ (2) corners around each node

// Directions from a node x are ordered by the counter-clockwise turn from +x,
// over (0, 2 pi]: +x itself comes last. quarter_turn is 0 on (0, pi/2], 1
// on (pi/2, pi], 2 on (pi, 3 pi/2], 3 on (3 pi/2, 2 pi]; within a quarter,
// orient2d orders two directions. Both are exact (the sign of a difference
// of doubles is exact), and two directions compare equal only when they are
// the same. (Quarters rather than halves: the corners of quadrilaterals and
// triangles mostly span two quarters and need no orient2d.)
int quarter_turn(Vec2 x, Vec2 p) {
  if (p.y > x.y && p.x >= x.x) return 0;
  if (p.x < x.x && p.y >= x.y) return 1;
  if (p.y < x.y && p.x <= x.x) return 2;
  return 3;
}

bool turns_before(Vec2 x, Vec2 p, Vec2 q) {
  const int quarter_p = quarter_turn(x, p), quarter_q = quarter_turn(x, q);
  return quarter_p != quarter_q ? quarter_p < quarter_q : orient2d(x, p, q) > 0;
}

// The corner of a counter-clockwise element at its local node I spans the
// directions from X(next(I)) counter-clockwise to X(prev(I)), the first
// included, the last not: so two elements across an edge never both hold
// the edge's direction, and the corners around an interior node hold every
// direction as many times as they wind around the node. A corner holds +x
// exactly when it wraps past the end of the turn: when X(prev(I)) comes
// before X(next(I)) (a corner starting at +x holds it, one ending there not).
bool corner_holds_positive_x(Vec2 prev, Vec2 x, Vec2 next) { return turns_before(x, prev, next); }

// For every node, the number of element corners at it that hold +x: the
// winding number of its elements around it, where it has no free edge.
std::vector<std::int64_t> positive_x_coverage(const Mesh& mesh) {
  std::vector<std::int64_t> coverage(static_cast<std::size_t>(mesh.n_nodes()), 0);
  std::vector<Vec2> polygon;
  for (std::int64_t e = 0; e < mesh.n_elements(); ++e) {
    const int n = mesh.element_size(e);
    polygon.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) polygon[static_cast<std::size_t>(i)] = mesh.node(mesh.global_node(e, i));
    for (int i = 0, prev = n - 1; i < n; prev = i++) {
      const auto at = static_cast<std::size_t>(i);
      const Vec2 next = polygon[i + 1 == n ? 0 : at + 1];
      if (corner_holds_positive_x(polygon[static_cast<std::size_t>(prev)], polygon[at], next)) {
        ++coverage[static_cast<std::size_t>(mesh.global_node(e, i))];
      }
    }
  }
  return coverage;
}

// Around a node, the coverage changes only at its free edges: a corner
// begins with nothing before it at a free edge leaving the node (+1) and
// ends with nothing after it at one entering the node (-1); an interior edge
// ends one corner where the next begins.
struct CoverageStep {
  std::int64_t node;
  std::int64_t toward;  // the far end of the free edge: the direction
  int step;
  bool domain_boundary;  // a boundary edge (owned element), not the halo frontier
};

// The steps of all nodes, by node, then in turn order, then -1 before +1
// (one corner's end and the next one's start in the same direction).
std::vector<CoverageStep> coverage_steps(const Mesh& mesh, std::span<const FreeEdge> edges) {
  std::vector<CoverageStep> steps;
  steps.reserve(2 * edges.size());
  for (const FreeEdge& edge : edges) {
    const bool boundary = mesh.is_owned(edge.element);
    steps.push_back({edge.tail, edge.head, +1, boundary});
    steps.push_back({edge.head, edge.tail, -1, boundary});
  }
  std::sort(steps.begin(), steps.end(), [&](const CoverageStep& a, const CoverageStep& b) {
    if (a.node != b.node) return a.node < b.node;
    const Vec2 x = mesh.node(a.node), p = mesh.node(a.toward), q = mesh.node(b.toward);
    if (turns_before(x, p, q)) return true;
    if (turns_before(x, q, p)) return false;
    return a.step < b.step;
  });
  return steps;
}

[[noreturn]] void throw_fold(const Mesh& mesh, std::int64_t x, std::int64_t winding) {
  throw_invalid_mesh("the " + elements_around(mesh, x) + " around node " + numbered(x, mesh.index_base()) +
                     " turn around it " + std::to_string(winding) +
                     " times instead of once (winding number): the mesh folds over itself there");
}

[[noreturn]] void throw_overlap_at(const Mesh& mesh, std::int64_t x) {
  throw_invalid_mesh("the " + elements_around(mesh, x) + " at boundary node " + numbered(x, mesh.index_base()) +
                     " overlap: some directions from the node lie in two of them (the mesh folds over itself "
                     "there, or two of its parts overlap)");
}

// A pinched node: the domain boundary touches itself at a node, the corners
// around it forming separate fans with the outside between them (two blocks
// meeting at a corner). The remap cannot take the outside there: the corner
// transport (corner_transport.hpp) covers a swept region at the node with
// the elements around it and their boundary ghosts, and each fan's ghosts,
// the mirror images of its boundary elements, lie on the other fan's
// outside too, so the other fan's material would flow in across the
// boundary edges of the first. On the halo frontier there are no ghosts: a
// pinch there is allowed.
[[noreturn]] void throw_pinched(const Mesh& mesh, std::int64_t x, std::int64_t fans) {
  throw_invalid_mesh("the mesh boundary touches itself at node " + numbered(x, mesh.index_base()) + ": its " +
                     elements_around(mesh, x) + " form " + std::to_string(fans) +
                     " groups meeting only at the node (a pinched node), where the remap would take the outside of "
                     "one group for the other's; join the groups by elements around the node, or move them apart");
}

// (2) at a node x with free edges, whose steps are given: the coverage, from
// its value at +x, stepped through the free edges in turn order, must stay
// at most 1 (it is 0 in the gaps between the fans of corners; a fan turning
// a full turn or more, or two fans on top of each other, bring it to 2).
// A total corner angle below 2 pi would not do: two fans can overlap with
// less than that between them. The sweep decides overlap exactly, and the
// number of fans (each begins at a free edge leaving x) tells a pinch.
void check_fans(const Mesh& mesh, std::int64_t x, std::int64_t at_positive_x, std::span<const CoverageStep> steps) {
  std::int64_t covered = at_positive_x, most = at_positive_x, fans = 0;
  bool domain_boundary = false;
  for (const CoverageStep& s : steps) {
    most = std::max(most, covered += s.step);
    fans += s.step > 0;
    domain_boundary = domain_boundary || s.domain_boundary;
  }
  if (most > 1) throw_overlap_at(mesh, x);
  if (fans > 1 && domain_boundary) throw_pinched(mesh, x, fans);
}

// (2): a node with no free edge must have coverage 1 in every direction,
// which is the winding number at +x; a node with free edges is checked by
// check_fans. Returns the coverage at +x of every node, for (3).
std::vector<std::int64_t> check_corner_coverage(const Mesh& mesh, std::span<const FreeEdge> edges) {
  std::vector<std::int64_t> coverage = positive_x_coverage(mesh);
  const std::vector<CoverageStep> steps = coverage_steps(mesh, edges);
  std::size_t k = 0;
  for (std::int64_t x = 0; x < mesh.n_nodes(); ++x) {
    const std::int64_t at_positive_x = coverage[static_cast<std::size_t>(x)];
    const std::size_t first = k;
    while (k < steps.size() && steps[k].node == x) ++k;
    if (k > first) check_fans(mesh, x, at_positive_x, std::span(steps).subspan(first, k - first));
    else if (mesh.node_elements(x).size() > 0 && at_positive_x != 1) throw_fold(mesh, x, at_positive_x);
  }
  return coverage;
}

// ------------------------------------------------------------------ (3) loops enclosed only by themselves

// One node of every loop of free edges: each loop is traced from a free
// edge, head to tail, until it returns to its first node. A node has as many
// free edges leaving it as entering it (one each per fan of corners), so a
// loop can always leave a node it entered; where loops touch (a pinch of
// the halo frontier) which one continues where does not matter to (3).
std::vector<std::int64_t> loop_nodes(std::span<const FreeEdge> edges) {
  std::vector<std::size_t> by_tail(edges.size());
  std::iota(by_tail.begin(), by_tail.end(), std::size_t{0});
  std::sort(by_tail.begin(), by_tail.end(),
            [&](std::size_t g, std::size_t h) { return edges[g].tail < edges[h].tail; });
  auto first_leaving = [&](std::int64_t x) {
    const auto first = std::lower_bound(by_tail.begin(), by_tail.end(), x,
                                        [&](std::size_t g, std::int64_t y) { return edges[g].tail < y; });
    return static_cast<std::size_t>(first - by_tail.begin());
  };
  std::vector<std::size_t> taken(edges.size(), 0);  // at the first position of each node: its edges traced
  auto next_leaving = [&](std::int64_t x) {
    const std::size_t group = first_leaving(x);
    return by_tail[group + taken[group]++];
  };

  std::vector<std::int64_t> nodes;
  for (std::size_t first = 0, last = 0; first < by_tail.size(); first = last) {
    const std::int64_t x = edges[by_tail[first]].tail;
    while (last < by_tail.size() && edges[by_tail[last]].tail == x) ++last;
    while (first + taken[first] < last) {
      nodes.push_back(x);
      for (std::int64_t y = edges[next_leaving(x)].head; y != x;) y = edges[next_leaving(y)].head;
    }
  }
  return nodes;
}

// The winding number of all free edges around v+ = v + (eps, eps^2),
// eps -> 0+, a point next to node v in direction +x: the ray rule of
// point_in_polygon.cpp (Sect. 5.2, half-open in y, exact orient2d) applied
// at v itself. No free edge passes through v except at its ends, by (1); an
// edge ending at v is then not counted, which is right for v+: a ray at
// height v.y + eps^2 from v.x + eps misses it.
std::int64_t winding_next_to(const Mesh& mesh, std::span<const FreeEdge> edges, const EdgeGrid& grid, std::int64_t v) {
  const Vec2 p = mesh.node(v);
  std::int64_t winding = 0;
  grid.for_each_right_of(p, [&](std::size_t g) {
    const Vec2 a = mesh.node(edges[g].tail), b = mesh.node(edges[g].head);
    if (a.y <= p.y && p.y < b.y && orient2d(a, b, p) > 0) ++winding;
    else if (b.y <= p.y && p.y < a.y && orient2d(a, b, p) < 0) --winding;
  });
  return winding;
}

bool has_node(const Mesh& mesh, std::int64_t e, std::int64_t x) {
  for (int i = 0; i < mesh.element_size(e); ++i) {
    if (mesh.global_node(e, i) == x) return true;
  }
  return false;
}

// The message names an element that holds node v without having it as a
// node (a scan, on this error path only).
[[noreturn]] void throw_enclosed(const Mesh& mesh, std::int64_t v) {
  std::vector<Vec2> polygon;
  for (std::int64_t e = 0; e < mesh.n_elements(); ++e) {
    if (has_node(mesh, e, v)) continue;
    polygon.clear();
    for (int i = 0; i < mesh.element_size(e); ++i) polygon.push_back(mesh.node(mesh.global_node(e, i)));
    if (locate_by_winding(mesh.node(v), polygon).location != VOF_OUTSIDE) {
      throw_invalid_mesh("boundary " + located_node(mesh, v) + " lies inside " +
                         element_label(e, mesh.index_base()) +
                         ": the elements overlap (a part of the mesh lies inside another)");
    }
  }
  throw_invalid_mesh("boundary " + located_node(mesh, v) +
                     " lies inside another part of the mesh: the elements overlap");
}

// (3): next to a node v of every loop, the winding number of all free edges
// (the number of elements covering v+) minus the corners at v that hold +x
// is the number of elements without node v covering v+: it must be 0. For a
// loop through v alone this is the winding number of the other loops
// around v, less 1 for a clockwise loop (the boundary of a hole, which lies
// in the mesh around it once): 0 for an outer loop, 1 for a hole.
void check_loop_enclosure(const Mesh& mesh, std::span<const FreeEdge> edges, const EdgeGrid& grid,
                          const std::vector<std::int64_t>& coverage) {
  for (const std::int64_t v : loop_nodes(edges)) {
    if (winding_next_to(mesh, edges, grid, v) != coverage[static_cast<std::size_t>(v)]) throw_enclosed(mesh, v);
  }
}

}  // namespace

void Mesh::check_conformity() const {
  const std::vector<FreeEdge> edges = free_edges(*this);
  const EdgeGrid grid(*this, edges);
  check_free_edge_contacts(*this, edges, grid);
  const std::vector<std::int64_t> coverage = check_corner_coverage(*this, edges);
  check_loop_enclosure(*this, edges, grid, coverage);
}

void Mesh::check_folds() const { check_corner_coverage(*this, free_edges(*this)); }

}  // namespace vof
