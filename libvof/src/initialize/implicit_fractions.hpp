// Volume fractions of an implicitly given region R = { x : phi(x) < 0 } by
// adaptive sub-cell integration (Sect. 5.3, eq. 68). Each element is split
// into a fan of triangles, which are refined by midpoint subdivision; on
// every sub-triangle the region is approximated by the zero level of the
// linear interpolant of phi, whose truncated area is exact. A triangle is
// accepted when the error estimated from one more level of refinement is
// below its share of the tolerance; the two levels are then combined by
// Richardson extrapolation (the error falls as h^2 for smooth interfaces).
#pragma once

#include <functional>
#include <span>

#include "geometry/vec2.hpp"
#include "topology/mesh.hpp"

namespace vof {

using LevelSet = std::function<double(Vec2)>;

struct ImplicitFractionsControl {
  double tolerance = 1e-8;   ///< requested error of each f_e (absolute, f in [0, 1])
  int minimum_depth = 2;     ///< subdivisions always made: features smaller
                             ///< than about 1/4 of an element may be missed
  int maximum_depth = 12;    ///< refinement stops here even if not converged
};

/// Fills fractions and returns the achieved error estimate: the largest, over
/// the elements, of the estimated sub-triangle errors summed and divided by V_e.
/// Throws VOF_ERROR_NOT_FINITE if phi returns NaN or infinity.
double volume_fractions_implicit(const Mesh& mesh, const LevelSet& phi, const ImplicitFractionsControl& control,
                                 std::span<double> fractions);

}  // namespace vof
