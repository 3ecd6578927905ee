// Exact segment predicate shared by the element shape check
// (mesh_validate.cpp) and the conformity check (mesh_conformity.cpp).
#pragma once

#include "geometry/vec2.hpp"

namespace vof {

/// Do the closed segments [p0, p1] and [q0, q1] have a point in common?
/// (Exact: orient2d, and the projections on the line when collinear.)
bool segments_meet(Vec2 p0, Vec2 p1, Vec2 q0, Vec2 q1);

}  // namespace vof
