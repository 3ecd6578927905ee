// Truncation volumes (Sect. 5.4, Alg. 6 line 10): the part of a swept region
// inside each material region of the donor element, the region of placement
// slot s being H_s ∩ ¬H_0 ∩ ... ∩ ¬H_{s-1} (nested dissection, see
// reconstruct/material_interfaces.hpp). The half-planes are extended beyond
// the donor, as the interface lines of a truncation-volume scheme are.
#pragma once

#include <span>

#include "geometry/vec2.hpp"
#include "reconstruct/material_interfaces.hpp"
#include "remap/swept_region.hpp"

namespace vof {

/// Adds to slot_moments[s] (s = 0 .. cuts(donor) - 1) the signed volume and
/// first moment (relative to region.origin) of the part of the signed
/// triangles of `region` inside the region of slot s. The last slot, which
/// fills what remains, is not computed: the caller gives it the remainder
/// (eq. (71) consistency). Sutherland-Hodgman on convex pieces: each cut
/// splits the remaining convex polygon into its part in H_s (slot s) and the
/// part beyond, which the next cut takes up. A triangle cut k times has at
/// most 3 + k vertices: the two working polygons live in a fixed-size stack
/// array for up to 15 cuts; beyond, in `buffer` (2 * (4 + cuts(donor))
/// vertices, needed only then).
void add_truncation_volumes(const SweptRegion& region, const MaterialInterfaces& interfaces, std::int64_t donor,
                            std::span<RegionMoments> slot_moments, std::span<Vec2> buffer);

/// Adds to slot_moments[s] for every slot s = 0 .. cuts(element), the last
/// one included, the signed volume and first moment of the part of a convex
/// polygon in the region of slot s of `element`. The polygon's n >= 3
/// vertices are relative to `origin` (so are the moments); it is consumed,
/// and `spare` is scratch: both hold n + cuts(element) + 1 vertices.
void add_slot_moments(Vec2* polygon, int n, Vec2* spare, Vec2 origin, const MaterialInterfaces& interfaces,
                      std::int64_t element, std::span<RegionMoments> slot_moments);

}  // namespace vof
