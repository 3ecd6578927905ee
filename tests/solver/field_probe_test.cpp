// element_field_at_point (solver/cycle/field_probe.hpp): the value of a VTU
// cell field in the element containing a point, NaN outside the mesh, the
// first element on a shared edge, and clear errors for a field or component
// that does not fit.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "cycle/field_probe.hpp"
#include "fem/error.hpp"

namespace mmale {
namespace {

// Two unit squares side by side, [0, 2] x [0, 1].
const std::vector<double> node_xy{0, 0, 1, 0, 2, 0, 0, 1, 1, 1, 2, 1};
const std::vector<std::int64_t> offsets{0, 4, 8};
const std::vector<std::int64_t> nodes{0, 1, 4, 3, 1, 2, 5, 4};
const std::vector<Field> fields{{"pressure", 1, {10.0, 20.0}},
                                {"stress", 4, {1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0}}};

HistorySpec probe(const std::string& field, int component, double x, double y) {
  HistorySpec spec;
  spec.name = "probe";
  spec.quantity = "element_field";
  spec.field = field;
  spec.component = component;
  spec.point = {x, y};
  return spec;
}

double value(const HistorySpec& spec) { return element_field_at_point(spec, fields, node_xy, offsets, nodes); }

TEST(FieldProbe, TakesTheElementContainingThePoint) {
  EXPECT_EQ(value(probe("pressure", -1, 0.5, 0.5)), 10.0);
  EXPECT_EQ(value(probe("pressure", -1, 1.75, 0.25)), 20.0);
  EXPECT_EQ(value(probe("stress", 3, 1.5, 0.5)), 8.0);  // xy of element 1
  EXPECT_EQ(value(probe("stress", 1, 0.5, 0.5)), 2.0);  // yy of element 0
  EXPECT_EQ(value(probe("pressure", -1, 1.0, 0.5)), 10.0);  // on the shared edge: the first element
  EXPECT_TRUE(std::isnan(value(probe("pressure", -1, 2.5, 0.5))));  // outside the mesh
}

TEST(FieldProbe, RefusesFieldsAndComponentsThatDoNotFit) {
  const auto message = [](const HistorySpec& spec) {
    try {
      value(spec);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(probe("presure", -1, 0.5, 0.5)),
            "history 'probe': no element field 'presure' (the fields: pressure, stress)");
  EXPECT_NE(message(probe("stress", -1, 0.5, 0.5)).find("has 4 components: give component"), std::string::npos);
  EXPECT_NE(message(probe("pressure", 0, 0.5, 0.5)).find("has one component: remove 'component'"), std::string::npos);
}

}  // namespace
}  // namespace mmale
