// mmale::Simulation: the calculational cycle of the MMALE method (Alg. 1,
// Fig. 2): the Lagrangian step of the core (solver/fem/), then, when the
// case's [ale] section asks for it, the remap step (solver/ale/). A step
// whose remap fails is undone as a whole (the driver retries with a smaller
// dt). The output quantity names are documented in fem/core_output.cpp.
#include "fem/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "ale/element_quality.hpp"
#include "ale/interface_segments.hpp"
#include "ale/remap_step.hpp"
#include "cycle/field_probe.hpp"
#include "fem/error.hpp"
#include "fem/lagrangian_core.hpp"
#include "fem/time_text.hpp"

namespace mmale {
namespace {

std::string remap_summary(const ale::RemapReport& r, const std::vector<std::string>& names) {
  char text[256];
  std::snprintf(text, sizeof text, "remap: Q_min %.3f -> %.3f, %d nodes moved (%d elements flagged), %d sub-step%s, "
                "Courant %.3f", r.quality_before, r.quality_after, r.moved_nodes, r.flagged_elements, r.sub_steps,
                r.sub_steps == 1 ? "" : "s", r.courant);
  std::string line = text;
  for (std::size_t k = 0; k < r.mass_change.size(); ++k) {
    std::snprintf(text, sizeof text, ", mass %s %+.1e", names[k].c_str(), r.mass_change[k]);
    line += text;
  }
  if (r.corrected_states > 0) {
    std::snprintf(text, sizeof text, ", %d states made admissible (largest correction %.2e)", r.corrected_states,
                  r.largest_correction);
    line += text;
  }
  if (r.boundary_volume > 0.0) {
    std::snprintf(text, sizeof text, ", boundary exchange %.3e m^3", r.boundary_volume);
    line += text;
  }
  return line;
}

}  // namespace

struct Simulation::State {
  fem::LagrangianCore core;
  std::unique_ptr<ale::RemapStep> remap;
  int accepted_steps = 0;
  explicit State(const Problem& problem) : core(problem) {
    if (problem.ale.mesh_motion != MeshMotion::lagrangian)
      remap = std::make_unique<ale::RemapStep>(core.problem(), core.materials());
  }
};

Simulation::Simulation(const Problem& problem) : state_(std::make_unique<State>(problem)) {}
Simulation::~Simulation() = default;

StepReport Simulation::step(double dt) {
  State& s = *state_;
  if (!s.remap) return s.core.step(dt);
  fem::CoreState before = s.core.state();  // to undo the step if its remap fails
  StepReport report = s.core.step(dt);
  if (!report.converged) return report;
  const auto start = std::chrono::steady_clock::now();
  const std::vector<double> quality = s.remap->quality(s.core.node_xy());
  const double quality_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (s.remap->due(s.accepted_steps + 1, quality)) {
    const ale::RemapReport remap = s.remap->apply(s.core.state_for_remap(), quality);
    report.remap_timings = remap.timings;
    report.remap_timings.quality = quality_seconds;
    std::string failure = remap.ok ? "" : remap.message;
    if (remap.ok && remap.remapped) {
      try {
        s.core.state_changed(before);
      } catch (const Error& error) {
        failure = error.what();
      }
    }
    if (!failure.empty()) {
      s.core.state_for_remap() = std::move(before);
      report.converged = false;
      report.message = "remap after the step to t = " + time_text(s.core.time() + dt) + ": " + failure;
      return report;
    }
    if (remap.remapped) {
      std::vector<std::string> names;
      for (const MaterialSpec& m : s.core.problem().materials) names.push_back(m.name);
      report.remap_summary = remap_summary(remap, names);
    }
  }
  ++s.accepted_steps;
  return report;
}

double Simulation::time() const { return state_->core.time(); }
const std::vector<double>& Simulation::node_xy() const { return state_->core.node_xy(); }
std::vector<Field> Simulation::node_fields() const { return state_->core.node_fields(); }

std::vector<Field> Simulation::element_fields() const {
  std::vector<Field> fields = state_->core.element_fields();
  const Mesh2D& mesh = state_->core.problem().mesh;
  fields.push_back(
      {"quality", 1, ale::element_qualities(mesh.element_offsets, mesh.element_nodes, node_xy(), mesh.node_xy)});
  return fields;
}

double Simulation::history_value(const HistorySpec& spec) const {
  if (spec.quantity == "element_field") {
    const Mesh2D& mesh = state_->core.problem().mesh;
    return element_field_at_point(spec, element_fields(), node_xy(), mesh.element_offsets, mesh.element_nodes);
  }
  if (spec.quantity == "quality_min") {
    const Mesh2D& mesh = state_->core.problem().mesh;
    const std::vector<double> q =
        ale::element_qualities(mesh.element_offsets, mesh.element_nodes, node_xy(), mesh.node_xy);
    return *std::min_element(q.begin(), q.end());
  }
  return state_->core.history_value(spec);
}

SimulationState Simulation::saved_state() const {
  return {state_->core.state(), state_->accepted_steps, state_->core.stepped()};
}

void Simulation::restore(SimulationState state) {
  state_->core.restore(std::move(state.core), state.stepped);
  state_->accepted_steps = state.accepted_steps;
}

void Simulation::interfaces(std::vector<double>& segments, std::vector<int>& materials) const {
  const fem::CoreState& s = state_->core.state();
  ale::interface_segments(state_->core.problem(), s.node_xy, s.fractions, s.n_materials, segments, materials);
}

}  // namespace mmale
