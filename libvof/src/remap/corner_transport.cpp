#include "remap/corner_transport.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "geometry/polygon_area.hpp"
#include "remap/truncation_volume.hpp"
#include "vof/vof.h"

namespace vof {
namespace {

// Sutherland-Hodgman against one directed line p -> q: the part of the
// convex polygon `in` (n vertices) on its left, cross(q - p, x - p) >= 0,
// written to `out` (at most n + 1 vertices).
int clip_left_of(const Vec2* in, int n, Vec2 p, Vec2 q, Vec2* out) {
  const Vec2 edge = q - p;
  int m = 0;
  Vec2 a = in[n - 1];
  double s_a = cross(edge, a - p);
  for (int i = 0; i < n; ++i) {
    const Vec2 b = in[i];
    const double s_b = cross(edge, b - p);
    if ((s_a >= 0.0) != (s_b >= 0.0)) out[m++] = lerp(a, b, s_a / (s_a - s_b));
    if (s_b >= 0.0) out[m++] = b;
    a = b;
    s_a = s_b;
  }
  return m;
}

struct Box {
  Vec2 low{INFINITY, INFINITY}, high{-INFINITY, -INFINITY};
  void add(Vec2 v) {
    low = {std::min(low.x, v.x), std::min(low.y, v.y)};
    high = {std::max(high.x, v.x), std::max(high.y, v.y)};
  }
  bool disjoint(const Box& o) const {
    return high.x < o.low.x || o.high.x < low.x || high.y < o.low.y || o.high.y < low.y;
  }
};

// Whether the counter-clockwise polygon has no right turn.
bool convex(std::span<const Vec2> v) {
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (cross(v[(i + 1) % n] - v[i], v[(i + 2) % n] - v[(i + 1) % n]) < 0.0) return false;
  }
  return true;
}

// The vertices of element e relative to `origin` into scratch.vertices.
void element_vertices(const Mesh& mesh, std::int64_t e, Vec2 origin, CornerScratch& scratch) {
  scratch.vertices.resize(static_cast<std::size_t>(mesh.element_size(e)));
  for (int i = 0; i < mesh.element_size(e); ++i) {
    scratch.vertices[static_cast<std::size_t>(i)] = mesh.node(mesh.global_node(e, i)) - origin;
  }
}

// The same for boundary ghost g (the mirror image of its element).
void ghost_vertices(const Mesh& mesh, std::int64_t g, Vec2 origin, CornerScratch& scratch) {
  scratch.vertices.resize(static_cast<std::size_t>(mesh.ghost_size(g)));
  for (int j = 0; j < mesh.ghost_size(g); ++j) scratch.vertices[static_cast<std::size_t>(j)] = mesh.ghost_vertex(g, j) - origin;
}

// Calls visit(e, polygon, n, spare, sign) for every non-empty part of a
// triangle of `region` (relative to region.origin, oriented like the
// triangle) inside the support polygon in scratch.vertices, whose material
// regions are those of element e: a convex support clips the triangle by
// its edges; a non-convex one by the triangles of its fan from vertex 0,
// each part signed like its fan triangle (their signed sum is the support).
// polygon and spare hold n + n_materials vertices, room for the cuts of any
// element.
template <class Visit>
void clip_by_support(const SweptRegion& region, const Box& region_box, std::int64_t e, int n_materials,
                     CornerScratch& scratch, Visit& visit) {
  Box support_box;
  for (const Vec2& v : scratch.vertices) support_box.add(v);
  if (support_box.disjoint(region_box)) return;
  const auto n_vertices = static_cast<int>(scratch.vertices.size());
  const int capacity = 3 + n_vertices + n_materials;
  scratch.polygons.resize(2 * static_cast<std::size_t>(capacity));
  const auto clip_by = [&](const Vec2* piece, int n_piece, double sign) {
    for (int t = 0; t < region.n_triangles; ++t) {
      Vec2* polygon = scratch.polygons.data();
      Vec2* spare = polygon + capacity;
      std::copy_n(region.triangles[t], 3, polygon);
      int n = 3;
      for (int i = 0; i < n_piece && n >= 3; ++i) {
        n = clip_left_of(polygon, n, piece[i], piece[(i + 1) % n_piece], spare);
        std::swap(polygon, spare);
      }
      if (n >= 3) visit(e, polygon, n, spare, sign);
    }
  };
  const Vec2* v = scratch.vertices.data();
  if (convex(scratch.vertices)) {
    clip_by(v, n_vertices, 1.0);
    return;
  }
  for (int i = 1; i + 1 < n_vertices; ++i) {
    const double turn = cross(v[i] - v[0], v[i + 1] - v[0]);
    if (turn == 0.0) continue;
    const Vec2 fan[3] = {v[0], turn > 0.0 ? v[i] : v[i + 1], turn > 0.0 ? v[i + 1] : v[i]};
    clip_by(fan, 3, turn > 0.0 ? 1.0 : -1.0);
  }
}

// clip_by_support over the elements of the neighbourhood and the boundary
// ghosts of their boundary edges (each the mirror image of its element, with
// its element's material regions: the zero-gradient ghost, which tiles the
// outside of a straight boundary).
template <class Visit>
void for_each_covered_part(const SweptRegion& region, const Mesh& mesh, const MaterialInterfaces& interfaces,
                           std::span<const std::int64_t> neighbourhood, CornerScratch& scratch, Visit&& visit) {
  Box region_box;
  for (int t = 0; t < region.n_triangles; ++t) {
    for (const Vec2& v : region.triangles[t]) region_box.add(v);
  }
  for (const std::int64_t e : neighbourhood) {
    element_vertices(mesh, e, region.origin, scratch);
    clip_by_support(region, region_box, e, interfaces.n_materials, scratch, visit);
    for (int I = 0; I < mesh.element_size(e); ++I) {
      const std::int64_t g = mesh.adj(e, I) == VOF_NO_ELEMENT ? mesh.boundary_ghost(e, I) : -1;
      if (g < 0) continue;
      ghost_vertices(mesh, g, region.origin, scratch);
      clip_by_support(region, region_box, e, interfaces.n_materials, scratch, visit);
    }
  }
}

void add_scaled(RegionMoments& to, const RegionMoments& m, double s) {
  to = {to.volume + s * m.volume, to.first_moment + s * m.first_moment};
}

}  // namespace

void edge_neighbourhood(const Mesh& mesh, std::int64_t a, std::int64_t b, std::vector<std::int64_t>& elements) {
  elements.clear();
  const IndexRange at_a = mesh.node_elements(a), at_b = mesh.node_elements(b);
  std::size_t i = 0, j = 0;
  while (i < at_a.size() || j < at_b.size()) {
    const bool take_a = j == at_b.size() || (i < at_a.size() && at_a[i] <= at_b[j]);
    const std::int64_t e = take_a ? at_a[i] : at_b[j];
    if (take_a) {
      ++i;
      if (j < at_b.size() && at_b[j] == e) ++j;
    } else {
      ++j;
    }
    elements.push_back(e);
  }
}

bool region_in_convex_element(const SweptRegion& region, const Mesh& mesh, std::int64_t e, CornerScratch& scratch) {
  element_vertices(mesh, e, region.origin, scratch);
  if (!convex(scratch.vertices)) return false;
  const std::span<const Vec2> v = scratch.vertices;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 p = v[i], edge = v[(i + 1) % v.size()] - p;
    for (int t = 0; t < region.n_triangles; ++t) {
      for (const Vec2& x : region.triangles[t]) {
        if (cross(edge, x - p) < 0.0) return false;
      }
    }
  }
  return true;
}

void add_corner_material_moments(const SweptRegion& region, const Mesh& mesh, const MaterialInterfaces& interfaces,
                                 std::span<const std::int64_t> neighbourhood, std::int64_t ghost,
                                 std::span<RegionMoments> moments, CornerScratch& scratch) {
  const auto n_materials = static_cast<std::size_t>(interfaces.n_materials);
  scratch.slots.resize(2 * n_materials);
  const std::span<RegionMoments> part(scratch.slots.data(), n_materials);
  const std::span<RegionMoments> ghost_sum(scratch.slots.data() + n_materials, n_materials);
  // The slot moments of one part of the region, cut by the regions of e.
  const auto cut_part = [&](std::int64_t e, Vec2* polygon, int n, Vec2* spare) {
    std::fill_n(part.begin(), interfaces.cuts(e) + 1, RegionMoments{});
    add_slot_moments(polygon, n, spare, region.origin, interfaces, e, part);
  };
  RegionMoments covered;
  for_each_covered_part(region, mesh, interfaces, neighbourhood, scratch,
                        [&](std::int64_t e, Vec2* polygon, int n, Vec2* spare, double sign) {
                          cut_part(e, polygon, n, spare);
                          for (int s = 0; s <= interfaces.cuts(e); ++s) {
                            const RegionMoments& slot = part[static_cast<std::size_t>(s)];
                            add_scaled(moments[static_cast<std::size_t>(interfaces.material(e, s))], slot, sign);
                            add_scaled(covered, slot, sign);
                          }
                        });
  RegionMoments whole;
  for (int t = 0; t < region.n_triangles; ++t) {
    const PolygonMoments m = polygon_moments(region.triangles[t]);
    add_scaled(whole, {m.area, m.first_moment}, 1.0);
  }
  // The rest, region minus its covered parts, cut by the ghost: the whole
  // region's ghost shares minus those of the covered parts (skipped where
  // the rest is round-off).
  constexpr double round_off_rest = 1e-13;
  if (std::abs(whole.volume - covered.volume) <= round_off_rest * std::abs(whole.volume)) return;
  const int ghost_cuts = interfaces.cuts(ghost);
  std::fill_n(ghost_sum.begin(), ghost_cuts + 1, RegionMoments{});
  const auto add_ghost_part = [&](Vec2* polygon, int n, Vec2* spare, double sign) {
    cut_part(ghost, polygon, n, spare);
    for (int s = 0; s <= ghost_cuts; ++s) {
      add_scaled(ghost_sum[static_cast<std::size_t>(s)], part[static_cast<std::size_t>(s)], sign);
    }
  };
  for_each_covered_part(region, mesh, interfaces, neighbourhood, scratch,
                        [&](std::int64_t, Vec2* polygon, int n, Vec2* spare, double sign) {
                          add_ghost_part(polygon, n, spare, -sign);
                        });
  const int capacity = 3 + interfaces.n_materials;
  scratch.polygons.resize(2 * static_cast<std::size_t>(capacity));
  for (int t = 0; t < region.n_triangles; ++t) {
    Vec2* polygon = scratch.polygons.data();
    std::copy_n(region.triangles[t], 3, polygon);
    add_ghost_part(polygon, 3, polygon + capacity, 1.0);
  }
  for (int s = 0; s <= ghost_cuts; ++s) {
    add_scaled(moments[static_cast<std::size_t>(interfaces.material(ghost, s))],
               ghost_sum[static_cast<std::size_t>(s)], 1.0);
  }
}

}  // namespace vof
