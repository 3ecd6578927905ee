#include "initialize/volume_fractions.hpp"

#include <algorithm>
#include <vector>

#include "geometry/polygon_area.hpp"
#include "geometry/polygon_boolean.hpp"

namespace vof {
namespace {

// Applies eq. (68) element by element: material_area(polygon) is the exact
// |Omega_e ∩ R|. Clipping constructs points in floating point, so the ratio
// is clamped to [0, 1] against the last ulps.
template <class MaterialArea>
void fractions_by_area(const Mesh& mesh, std::span<double> fractions, MaterialArea&& material_area) {
  std::vector<Vec2> element;
  for (std::int64_t e = 0; e < mesh.n_elements(); ++e) {
    element.resize(static_cast<std::size_t>(mesh.element_size(e)));
    for (int i = 0; i < mesh.element_size(e); ++i) element[static_cast<std::size_t>(i)] = mesh.node(mesh.global_node(e, i));
    const double volume = signed_area(element);
    fractions[static_cast<std::size_t>(e)] = std::clamp(material_area(std::span<const Vec2>(element)) / volume, 0.0, 1.0);
  }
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
