// History columns of an element field at a point fixed in space
// ([[output.history]] quantity = "element_field", data/cases/README.md): the
// value of the named VTU cell field in the element of the current mesh that
// contains the point.
#pragma once

#include <cstdint>
#include <vector>

#include "fem/simulation.hpp"
#include "model/problem.hpp"

namespace mmale {

/// The value of field spec.field (component spec.component of a
/// four-component field) in the element containing spec.point, the
/// elements given by CSR offsets/nodes over node_xy (current coordinates);
/// NaN if no element contains the point (it left the mesh). Throws Error
/// naming the history column for an unknown field or a component that does
/// not fit it.
double element_field_at_point(const HistorySpec& spec, const std::vector<Field>& fields,
                              const std::vector<double>& node_xy, const std::vector<std::int64_t>& offsets,
                              const std::vector<std::int64_t>& nodes);

}  // namespace mmale
