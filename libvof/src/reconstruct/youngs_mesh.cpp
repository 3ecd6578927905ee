#include "reconstruct/youngs_mesh.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "common/error.hpp"
#include "geometry/polygon_area.hpp"
#include "reconstruct/line_constant.hpp"

namespace vof {
namespace {

void load_polygon(const Mesh& mesh, std::int64_t e, std::vector<Vec2>& polygon) {
  polygon.clear();
  for (int I = 0; I < mesh.element_size(e); ++I) polygon.push_back(mesh.node(mesh.global_node(e, I)));
}

Vec2 centroid(std::span<const Vec2> polygon) {
  const PolygonMoments m = polygon_moments(polygon);
  return {m.first_moment.x / m.area, m.first_moment.y / m.area};
}

// Mirror image of c across the line through a and b.
Vec2 mirror(Vec2 c, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const Vec2 foot = a + (dot(c - a, ab) / dot(ab, ab)) * ab;
  return 2.0 * foot - c;
}

// Normal equations of the weighted least-squares fit, neighbour by neighbour.
struct NormalEquations {
  double axx = 0.0, axy = 0.0, ayy = 0.0, bx = 0.0, by = 0.0;
  void add(Vec2 offset, double df) {
    const double w = 1.0 / dot(offset, offset);
    axx += w * offset.x * offset.x;
    axy += w * offset.x * offset.y;
    ayy += w * offset.y * offset.y;
    bx += w * offset.x * df;
    by += w * offset.y * df;
  }
};

}  // namespace

Vec2 least_squares_gradient(const Mesh& mesh, std::span<const double> fractions, std::int64_t e,
                            YoungsScratch& scratch) {
  load_polygon(mesh, e, scratch.polygon);
  const Vec2 ce = centroid(scratch.polygon);
  const double fe = fractions[static_cast<std::size_t>(e)];
  NormalEquations eq;
  auto add_element = [&](std::int64_t k) {
    load_polygon(mesh, k, scratch.polygon);
    eq.add(centroid(scratch.polygon) - ce, fractions[static_cast<std::size_t>(k)] - fe);
  };
  for (int I = 0; I < mesh.element_size(e); ++I) {
    const std::int64_t k = mesh.adj(e, I);
    if (k >= 0) {
      add_element(k);
    } else {  // boundary ghost, or free edge of a halo element: value f_e
      const Vec2 a = mesh.node(mesh.global_node(e, I));
      const Vec2 b = mesh.node(mesh.global_node(e, mesh.next(e, I)));
      eq.add(mirror(ce, a, b) - ce, 0.0);
    }
  }
  mesh.corner_neighbours(e, scratch.neighbours);
  for (const std::int64_t k : scratch.neighbours) add_element(k);

  const double det = eq.axx * eq.ayy - eq.axy * eq.axy;
  const double scale = eq.axx + eq.ayy;
  if (!(det > 1e-12 * scale * scale)) {
    throw Error(VOF_ERROR_DEGENERATE_GEOMETRY,
                "element " + std::to_string(e + mesh.index_base()) +
                    ": the neighbour centroids do not span the plane (no least-squares gradient)");
  }
  return {(eq.ayy * eq.bx - eq.axy * eq.by) / det, (eq.axx * eq.by - eq.axy * eq.bx) / det};
}

MeshInterface youngs_mesh_element(const Mesh& mesh, std::span<const double> fractions, std::int64_t e,
                                  YoungsScratch& scratch) {
  const double f = fractions[static_cast<std::size_t>(e)];
  const Vec2 first = mesh.node(mesh.global_node(e, 0));
  if (f == 0.0 || f == 1.0) return {{0.0, 0.0}, 0.0, first, first};

  Vec2 m = least_squares_gradient(mesh, fractions, e, scratch);
  if (m.x == 0.0 && m.y == 0.0) m = {0.0, -1.0};  // no gradient: material below
  const double norm = std::hypot(m.x, m.y);
  const Vec2 n{-m.x / norm, -m.y / norm};
  load_polygon(mesh, e, scratch.polygon);
  const double d = line_constant(scratch.polygon, n, f);

  // The chord: crossings of the boundary with n . x = d, from the first to
  // the last along the direction t = (n_y, -n_x), which has the material on
  // its right.
  const Vec2 t{n.y, -n.x};
  double t_min = std::numeric_limits<double>::infinity();
  double t_max = -t_min;
  Vec2 p0, p1;
  const std::span<const Vec2> polygon(scratch.polygon);
  for (std::size_t I = 0; I < polygon.size(); ++I) {
    const Vec2 a = polygon[I];
    const Vec2 b = polygon[(I + 1) % polygon.size()];
    const double sa = dot(n, a) - d;
    const double sb = dot(n, b) - d;
    if ((sa <= 0.0) == (sb <= 0.0)) continue;
    const Vec2 x = lerp(a, b, sa / (sa - sb));
    const double s = dot(t, x);
    if (s < t_min) {
      t_min = s;
      p0 = x;
    }
    if (s > t_max) {
      t_max = s;
      p1 = x;
    }
  }
  if (!(t_min <= t_max)) {
    throw Error(VOF_ERROR_INTERNAL,
                "element " + std::to_string(e + mesh.index_base()) + ": the interface misses the element");
  }
  return {n, d, p0, p1};
}

}  // namespace vof
