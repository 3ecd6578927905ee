// The text format of an element test (mixture-element-test), one
// "key = value" per line; '#' starts a comment; blank lines are ignored.
//
//   title = <free text>                      (optional)
//   model = <model name>                     (as for mixture_material_create)
//   parameter.<name> = <value>               (SI units, angles in degrees)
//   stress = <xx> <yy> <zz> <xy>             initial stress [Pa], tension
//                                            positive (default 0 0 0 0)
//   state.<name> = <v> | <xx> <yy> <zz> <xy> initial value of a state
//                                            variable (default: the
//                                            model's initial state)
//   stage = increments=<n> [duration=<s>] xx=<c> yy=<c> zz=<c> xy=<c>
//   plot = <x column> <y column>             one PNG per line (gnuplot)
//
// A stage is the loading programme's unit: n equal increments; each of
// the four components is controlled either by strain, "strain:<value>" =
// the total strain increment of the stage (for xy: the engineering shear
// strain gamma_xy = 2 eps_xy), or by stress, "stress:<value>" = the stress
// [Pa] at the end of the stage, reached linearly over the increments.
// duration defaults to n seconds (1 s per increment; it matters only for
// rate-dependent models). Stages run in the order given.
#pragma once

#include <array>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace element_test {

/// A malformed test description; what() is "<file>:<line>: <reason>".
class FormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Control {
  bool stress_controlled = false;
  double value = 0.0;  ///< strain increment of the stage, or target stress [Pa]
};

struct Stage {
  int increments = 0;
  double duration = 0.0;  ///< [s]
  std::array<Control, 4> control{};  ///< {xx, yy, zz, xy}
  int line = 0;                      ///< in the test file, for messages
};

struct StateValue {
  std::string name;
  std::vector<double> values;  ///< 1 or 4 entries
  int line = 0;
};

struct Plot {
  std::string x, y;
  int line = 0;
};

/// The standard plots of soil mechanics (`plots = ...`): axial direction yy,
/// compression positive, strains in %, stresses in kPa.
enum class PlotSet { none, triaxial, compression };

struct TestDescription {
  std::string title;
  std::string model;
  std::vector<std::pair<std::string, double>> parameters;
  std::array<double, 4> stress{};
  std::vector<StateValue> state;
  std::vector<Stage> stages;
  std::vector<Plot> plots;
  PlotSet plot_set = PlotSet::none;
};

/// Parses a test description; `file` names the source in messages. Throws
/// FormatError naming the line and the offending key or value.
TestDescription parse_test_description(std::istream& in, const std::string& file);

}  // namespace element_test
