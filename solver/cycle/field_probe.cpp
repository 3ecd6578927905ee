#include "cycle/field_probe.hpp"

#include <algorithm>
#include <limits>
#include <string>

#include "fem/error.hpp"
#include "vof/vof.h"

namespace mmale {
namespace {

// The first element containing p (inside or on its boundary, libvof's exact
// winding-number test), -1 if none.
std::int64_t element_containing(const std::array<double, 2>& p, const std::vector<double>& node_xy,
                                const std::vector<std::int64_t>& offsets, const std::vector<std::int64_t>& nodes) {
  std::vector<double> polygon;
  for (std::size_t e = 0; e + 1 < offsets.size(); ++e) {
    polygon.clear();
    for (auto i = offsets[e]; i < offsets[e + 1]; ++i) {
      const auto x = static_cast<std::size_t>(nodes[static_cast<std::size_t>(i)]);
      polygon.insert(polygon.end(), {node_xy[2 * x], node_xy[2 * x + 1]});
    }
    int32_t winding = 0;
    vof_location location = VOF_OUTSIDE;
    if (vof_point_in_polygon_winding(p.data(), static_cast<int64_t>(polygon.size() / 2), polygon.data(), &winding,
                                     &location) != VOF_SUCCESS) {
      throw Error(std::string("element ") + std::to_string(e) + ": " + vof_last_error_message());
    }
    if (location != VOF_OUTSIDE) return static_cast<std::int64_t>(e);
  }
  return -1;
}

}  // namespace

double element_field_at_point(const HistorySpec& spec, const std::vector<Field>& fields,
                              const std::vector<double>& node_xy, const std::vector<std::int64_t>& offsets,
                              const std::vector<std::int64_t>& nodes) {
  const auto field = std::find_if(fields.begin(), fields.end(), [&](const Field& f) { return f.name == spec.field; });
  if (field == fields.end()) {
    std::string names;
    for (const Field& f : fields) names += (names.empty() ? "" : ", ") + f.name;
    throw Error("history '" + spec.name + "': no element field '" + spec.field + "' (the fields: " + names + ")");
  }
  if (field->n_components == 4 && spec.component < 0) {
    throw Error("history '" + spec.name + "': field '" + spec.field +
                "' has 4 components: give component = \"xx\", \"yy\", \"zz\" or \"xy\"");
  }
  if (field->n_components == 1 && spec.component >= 0) {
    throw Error("history '" + spec.name + "': field '" + spec.field + "' has one component: remove 'component'");
  }
  const std::int64_t e = element_containing(spec.point, node_xy, offsets, nodes);
  if (e < 0) return std::numeric_limits<double>::quiet_NaN();
  const int c = field->n_components == 1 ? 0 : spec.component;
  return field->values[static_cast<std::size_t>(e) * static_cast<std::size_t>(field->n_components) +
                       static_cast<std::size_t>(c)];
}

}  // namespace mmale
