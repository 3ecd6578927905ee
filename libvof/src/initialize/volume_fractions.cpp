#include "initialize/volume_fractions.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "geometry/polygon_area.hpp"
#include "geometry/polygon_boolean.hpp"

namespace vof {
namespace {

// Applies eq. (68) element by element: material_area(polygon) is the exact
// |Omega_e ∩ R|. Clipping constructs points in floating point, so the ratio
// is clamped to [0, 1] against the last ulps. A ratio that is not finite
// (areas overflowing for coordinates near the double range) is an error
// naming the element; `fractions` is written only when every element
// succeeded.
template <class MaterialArea>
void fractions_by_area(const Mesh& mesh, std::span<double> fractions, MaterialArea&& material_area) {
  std::vector<Vec2> element;
  std::vector<double> result(static_cast<std::size_t>(mesh.n_elements()));
  for (std::int64_t e = 0; e < mesh.n_elements(); ++e) {
    element.resize(static_cast<std::size_t>(mesh.element_size(e)));
    for (int i = 0; i < mesh.element_size(e); ++i) element[static_cast<std::size_t>(i)] = mesh.node(mesh.global_node(e, i));
    const double volume = signed_area(element);
    const double fraction = material_area(std::span<const Vec2>(element)) / volume;
    if (!std::isfinite(volume) || !std::isfinite(fraction)) {
      throw Error(VOF_ERROR_NOT_FINITE, "element " + std::to_string(e + mesh.index_base()) +
                                            ": its material area or its area is not finite (coordinates too "
                                            "large for double arithmetic?)");
    }
    result[static_cast<std::size_t>(e)] = std::clamp(fraction, 0.0, 1.0);
  }
  std::copy(result.begin(), result.end(), fractions.begin());
}

}  // namespace

void volume_fractions_polygon(const Mesh& mesh, std::span<const Vec2> region, std::span<double> fractions) {
  fractions_by_area(mesh, fractions, [&](std::span<const Vec2> element) {
    return total_area(polygon_boolean(BooleanOp::intersection, element, region));
  });
}

void volume_fractions_disk(const Mesh& mesh, Vec2 center, double radius, std::span<double> fractions) {
  fractions_by_area(mesh, fractions,
                    [&](std::span<const Vec2> element) { return polygon_disk_area(element, center, radius); });
}

void volume_fractions_ellipse(const Mesh& mesh, const Ellipse& ellipse, std::span<double> fractions) {
  fractions_by_area(mesh, fractions,
                    [&](std::span<const Vec2> element) { return polygon_ellipse_area(element, ellipse); });
}

}  // namespace vof
