// Exact initial volume fractions of material regions on a mesh (Sect. 5.3):
// f_e = |Omega_e ∩ R| / |Omega_e|, eq. (68) with the indicator of region R.
#pragma once

#include <span>

#include "geometry/disk_area.hpp"
#include "geometry/vec2.hpp"
#include "topology/mesh.hpp"

namespace vof {

/// Region R given as a polygon (even-odd rule), by exact clipping.
void volume_fractions_polygon(const Mesh& mesh, std::span<const Vec2> region, std::span<double> fractions);

/// Region R a disk, by exact circular segments.
void volume_fractions_disk(const Mesh& mesh, Vec2 center, double radius, std::span<double> fractions);

/// Region R an ellipse, by the affine map to the unit disk.
void volume_fractions_ellipse(const Mesh& mesh, const Ellipse& ellipse, std::span<double> fractions);

}  // namespace vof
