#include "initialize/implicit_fractions.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.hpp"
#include "geometry/polygon_area.hpp"

namespace vof {
namespace {

struct Sample {
  Vec2 x;
  double phi;
};

// Fraction of a triangle where the linear interpolant of phi is <= 0: one
// vertex alone on its side cuts off a corner triangle whose area fraction is
// the product of the two edge parameters.
double linear_material_fraction(double pa, double pb, double pc) {
  const bool ia = pa <= 0.0, ib = pb <= 0.0, ic = pc <= 0.0;
  const int inside = ia + ib + ic;
  if (inside == 3) return 1.0;
  if (inside == 0) return 0.0;
  // the vertex that is alone on its side, and the other two
  double lone = pa, o1 = pb, o2 = pc;
  if (ib != ia && ib != ic) {
    lone = pb, o1 = pc, o2 = pa;
  } else if (ic != ia && ic != ib) {
    lone = pc, o1 = pa, o2 = pb;
  }
  const double corner = (lone / (lone - o1)) * (lone / (lone - o2));
  return inside == 1 ? corner : 1.0 - corner;
}

class TriangleIntegrator {
 public:
  TriangleIntegrator(const LevelSet& phi, const ImplicitFractionsControl& control) : phi_(phi), control_(control) {}

  Sample sample(Vec2 x) const {
    const double v = phi_(x);
    if (!std::isfinite(v)) {
      throw Error(VOF_ERROR_NOT_FINITE, "level set returned " + std::to_string(v) + " at (" + std::to_string(x.x) +
                                            ", " + std::to_string(x.y) + ")");
    }
    return {x, v};
  }

  /// Signed material area of triangle abc; adds the last refinement change
  /// to error.
  double material_area(const Sample& a, const Sample& b, const Sample& c, int depth, double tolerance,
                       double& error) const {
    const double area = 0.5 * cross(b.x - a.x, c.x - a.x);
    const double coarse = area * linear_material_fraction(a.phi, b.phi, c.phi);
    const Sample ab = sample(0.5 * (a.x + b.x)), bc = sample(0.5 * (b.x + c.x)), ca = sample(0.5 * (c.x + a.x));
    const Sample children[4][3] = {{a, ab, ca}, {ab, b, bc}, {ca, bc, c}, {ab, bc, ca}};
    double fine = 0.0;
    for (const auto& t : children) fine += 0.25 * area * linear_material_fraction(t[0].phi, t[1].phi, t[2].phi);
    // The truncated-area error of the linear interpolant falls as h^2, so
    // fine - coarse is about three times the error of fine: accept the
    // Richardson extrapolation, and count the estimated error of fine.
    const double fine_error = std::abs(fine - coarse) / 3.0;
    if ((depth >= control_.minimum_depth && fine_error <= tolerance) || depth >= control_.maximum_depth) {
      error += fine_error;
      return fine + (fine - coarse) / 3.0;
    }
    double refined = 0.0;
    for (const auto& t : children) refined += material_area(t[0], t[1], t[2], depth + 1, 0.25 * tolerance, error);
    return refined;
  }

 private:
  const LevelSet& phi_;
  const ImplicitFractionsControl& control_;
};

}  // namespace

double volume_fractions_implicit(const Mesh& mesh, const LevelSet& phi, const ImplicitFractionsControl& control,
                                 std::span<double> fractions) {
  const TriangleIntegrator integrator(phi, control);
  std::vector<Vec2> element;
  double worst = 0.0;
  for (std::int64_t e = 0; e < mesh.n_elements(); ++e) {
    const int m = mesh.element_size(e);
    element.resize(static_cast<std::size_t>(m));
    for (int i = 0; i < m; ++i) element[static_cast<std::size_t>(i)] = mesh.node(mesh.global_node(e, i));
    const double volume = signed_area(element);
    // Fan from the first vertex; the signed triangle areas add up to the
    // element also when it is not convex.
    const Sample apex = integrator.sample(element[0]);
    double material = 0.0, error = 0.0;
    Sample previous = integrator.sample(element[1]);
    for (int i = 2; i < m; ++i) {
      const Sample next = integrator.sample(element[static_cast<std::size_t>(i)]);
      const double triangle = 0.5 * std::abs(cross(previous.x - apex.x, next.x - apex.x));
      material += integrator.material_area(apex, previous, next, 1, control.tolerance * triangle, error);
      previous = next;
    }
    fractions[static_cast<std::size_t>(e)] = std::clamp(material / volume, 0.0, 1.0);
    worst = std::max(worst, error / volume);
  }
  return worst;
}

}  // namespace vof
