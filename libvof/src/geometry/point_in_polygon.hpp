// Point-in-polygon tests by crossing number and by winding number (Sect. 5.2),
// both exact, with an explicit on-boundary result.
#pragma once

#include <span>

#include "geometry/vec2.hpp"
#include "vof/vof.h"

namespace vof {

/// Even-odd rule by the crossing number of a ray in +x direction.
vof_location locate_by_crossing(Vec2 p, std::span<const Vec2> polygon);

struct WindingResult {
  int winding_number = 0;  ///< 0 when on the boundary
  vof_location location = VOF_OUTSIDE;
};

/// Non-zero rule by the winding number.
WindingResult locate_by_winding(Vec2 p, std::span<const Vec2> polygon);

}  // namespace vof
