#include "reconstruct/lvira.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/halfplane_clip.hpp"
#include "geometry/polygon_area.hpp"
#include "reconstruct/interface_chord.hpp"
#include "reconstruct/line_constant.hpp"

namespace vof {
namespace {

constexpr double angle_tolerance = 1e-12;  // rad
constexpr double first_step = 0.05;        // rad, of the bracketing search
constexpr double golden_ratio = std::numbers::phi;

// Mirror image of p across the line through a and b (as Mesh::ghost_vertex
// reflects, for the free edges of halo elements, which carry no ghost).
Vec2 reflect(Vec2 p, Vec2 a, Vec2 b) {
  if (a.y == b.y) return {p.x, 2.0 * a.y - p.y};
  if (a.x == b.x) return {2.0 * a.x - p.x, p.y};
  const Vec2 t = b - a;
  const double s = cross(t, p - a) / dot(t, t);
  return {p.x + 2.0 * s * t.y, p.y - 2.0 * s * t.x};
}

void close_polygon(LviraScratch& scratch, double value) {
  const std::size_t begin = scratch.ends.empty() ? 0 : scratch.ends.back();
  scratch.ends.push_back(scratch.vertices.size());
  const std::span<const Vec2> polygon(scratch.vertices.data() + begin, scratch.vertices.size() - begin);
  scratch.volumes.push_back(signed_area(polygon));
  scratch.fractions.push_back(value);
}

// The neighbour polygons of e with their fractions (see lvira_normal).
void collect_neighbours(const Mesh& mesh, StridedField field, std::int64_t e, LviraScratch& scratch) {
  scratch.vertices.clear();
  scratch.ends.clear();
  scratch.volumes.clear();
  scratch.fractions.clear();
  auto add_element = [&](std::int64_t k) {
    for (int I = 0; I < mesh.element_size(k); ++I) scratch.vertices.push_back(mesh.node(mesh.global_node(k, I)));
    close_polygon(scratch, field(k));
  };
  const int n_en = mesh.element_size(e);
  for (int I = 0; I < n_en; ++I) {
    const std::int64_t k = mesh.adj(e, I);
    if (k >= 0) {
      add_element(k);
      continue;
    }
    const std::int64_t g = k == VOF_NO_ELEMENT ? mesh.boundary_ghost(e, I) : -1;
    if (g >= 0) {
      for (int j = 0; j < mesh.ghost_size(g); ++j) scratch.vertices.push_back(mesh.ghost_vertex(g, j));
    } else {  // free edge of a halo element: the same mirror image, made here
      const Vec2 a = mesh.node(mesh.global_node(e, I));
      const Vec2 b = mesh.node(mesh.global_node(e, mesh.next(e, I)));
      for (int j = 0; j < n_en; ++j) {
        scratch.vertices.push_back(reflect(mesh.node(mesh.global_node(e, (mesh.next(e, I) - j + n_en) % n_en)), a, b));
      }
    }
    close_polygon(scratch, field(e));
  }
  mesh.corner_neighbours(e, scratch.neighbours);
  for (const std::int64_t k : scratch.neighbours) add_element(k);
}

// Brent's minimisation (Brent 1973, "Algorithms for minimization without
// derivatives", ch. 5) of E on [a, b] from the best point x known so far,
// to the absolute tolerance angle_tolerance.
template <class Objective>
double brent_minimum(Objective&& E, double a, double b, double x, double fx) {
  constexpr double c = 2.0 - golden_ratio;  // golden section 0.381966
  double w = x, v = x, fw = fx, fv = fx;
  double step = 0.0, previous_step = 0.0;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double middle = 0.5 * (a + b);
    const double tol1 = angle_tolerance, tol2 = 2.0 * tol1;
    if (std::abs(x - middle) <= tol2 - 0.5 * (b - a)) break;
    bool golden = true;
    if (std::abs(previous_step) > tol1) {  // try the parabola through x, w, v
      const double r = (x - w) * (fx - fv);
      double q = (x - v) * (fx - fw);
      double p = (x - v) * q - (x - w) * r;
      q = 2.0 * (q - r);
      if (q > 0.0) p = -p;
      q = std::abs(q);
      const double older_step = previous_step;
      previous_step = step;
      if (std::abs(p) < std::abs(0.5 * q * older_step) && p > q * (a - x) && p < q * (b - x)) {
        step = p / q;
        const double u = x + step;
        if (u - a < tol2 || b - u < tol2) step = std::copysign(tol1, middle - x);
        golden = false;
      }
    }
    if (golden) {
      previous_step = x >= middle ? a - x : b - x;
      step = c * previous_step;
    }
    const double u = std::abs(step) >= tol1 ? x + step : x + std::copysign(tol1, step);
    const double fu = E(u);
    if (fu <= fx) {
      (u >= x ? a : b) = x;
      v = w, fv = fw;
      w = x, fw = fx;
      x = u, fx = fu;
    } else {
      (u < x ? a : b) = u;
      if (fu <= fw || w == x) {
        v = w, fv = fw;
        w = u, fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u, fv = fu;
      }
    }
  }
  return x;
}

}  // namespace

Vec2 lvira_normal(const Mesh& mesh, StridedField field, std::int64_t e, const PolygonSet& region,
                  double region_fraction, Vec2 start, LviraScratch& scratch) {
  collect_neighbours(mesh, field, e, scratch);
  const std::size_t n_neighbours = scratch.ends.size();
  auto misfit = [&](double theta) {
    const Vec2 n{std::cos(theta), std::sin(theta)};
    const double d = line_constant(region, n, region_fraction);
    double error = 0.0;
    std::size_t begin = 0;
    for (std::size_t k = 0; k < n_neighbours; ++k) {
      const std::span<const Vec2> polygon(scratch.vertices.data() + begin, scratch.ends[k] - begin);
      const double r = scratch.fractions[k] - clip_halfplane_area(polygon, n, d) / scratch.volumes[k];
      error += r * r;
      begin = scratch.ends[k];
    }
    return error;
  };

  // Bracket a minimum: from the start angle downhill, steps growing by the
  // golden ratio, over at most half a turn.
  const double theta0 = std::atan2(start.y, start.x);
  double a = theta0, fa = misfit(a);
  double b = theta0 + first_step, fb = misfit(b);
  double lo = 0.0, hi = 0.0, best = 0.0, f_best = 0.0;
  bool bracketed = false;
  if (fb > fa) {
    const double c = theta0 - first_step, fc = misfit(c);
    if (fc >= fa) {
      lo = c, hi = b, best = a, f_best = fa;
      bracketed = true;
    } else {
      b = c, fb = fc;
    }
  }
  while (!bracketed) {
    const double c = b + golden_ratio * (b - a), fc = misfit(c);
    if (fc >= fb) {
      lo = std::min(a, c), hi = std::max(a, c), best = b, f_best = fb;
      bracketed = true;
    } else if (std::abs(c - theta0) > std::numbers::pi) {  // no bracket within half a turn: refine around c
      lo = c - first_step, hi = c + first_step, best = c, f_best = fc;
      bracketed = true;
    } else {
      a = b, fa = fb;
      b = c, fb = fc;
    }
  }
  const double theta = brent_minimum(misfit, lo, hi, best, f_best);
  return {std::cos(theta), std::sin(theta)};
}

MeshInterface lvira_mesh_element(const Mesh& mesh, std::span<const double> fractions, std::int64_t e,
                                 YoungsScratch& youngs, LviraScratch& scratch) {
  const MeshInterface start = youngs_mesh_element(mesh, fractions, e, youngs);
  const double f = fractions[static_cast<std::size_t>(e)];
  if (f == 0.0 || f == 1.0) return start;

  PolygonSet element;
  for (int I = 0; I < mesh.element_size(e); ++I) element.vertices.push_back(mesh.node(mesh.global_node(e, I)));
  element.offsets.push_back(static_cast<std::int64_t>(element.vertices.size()));
  const Vec2 n = lvira_normal(mesh, StridedField{fractions}, e, element, f, start.normal, scratch);
  const double d = line_constant(element, n, f);
  const Chord chord = interface_chord(element.vertices, n, d);
  return {n, d, chord.p0, chord.p1};
}

}  // namespace vof
