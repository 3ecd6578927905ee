#include "ale/remap_step.hpp"

#include <vof/vof.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <span>

#include "ale/element_quality.hpp"
#include "fem/element_kinematics.hpp"
#include "fem/error.hpp"
#include "materials/material_set.hpp"

namespace mmale::ale {
namespace {

constexpr int max_sub_steps = 64;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// A relocation too large for one transport step (VOF_ERROR_CFL_VIOLATION).
struct CourantViolation {
  std::string message;
};

void check(vof_status status, const char* call) {
  if (status == VOF_ERROR_CFL_VIOLATION) throw CourantViolation{vof_last_error_message()};
  if (status != VOF_SUCCESS)
    throw Error(std::string(call) + ": " + vof_status_string(status) + ": " + vof_last_error_message());
}

struct MeshDeleter {
  void operator()(vof_mesh* m) const { vof_mesh_destroy(&m); }
};
using MeshHandle = std::unique_ptr<vof_mesh, MeshDeleter>;

double material_mass(const std::vector<double>& fractions, const std::vector<double>& densities,
                     const std::vector<double>& volumes, int n_materials, int k) {
  double mass = 0.0;
  for (std::size_t e = 0; e < volumes.size(); ++e) {
    const std::size_t i = e * n_materials + k;
    mass += densities[i] * fractions[i] * volumes[e];
  }
  return mass;
}

}  // namespace

/// The quantities a remap transports. The stress and state of each
/// quadrature point slot g are transported as a field of their own (point
/// g of every element: a triangle's one point fills all slots), so a
/// remapped element keeps the variation between its points, and their
/// mean is the conservative remap of the element mean.
struct RemapStep::Fields {
  int n_materials = 0;
  std::vector<double> fractions, densities;   // element x material
  std::vector<std::vector<double>> stress;    // per material: 4 points x 4 components per element
  std::vector<std::vector<double>> state;     // per material: 4 points x state_size per element
  std::vector<double> velocity, acceleration;  // 2 per node
  std::vector<char> affected;                 // per element: some transport volume crossed an edge
};

RemapStep::RemapStep(const Problem& problem, const materials::MaterialSet& materials)
    : problem_(problem), materials_(materials), relocation_(problem) {
  if (problem.geometry == Geometry::axisymmetric)
    throw Error("ale.mesh_motion: the remap transports plane areas (libvof); axisymmetric volumes 2 pi r dA are "
                "not supported yet, use mesh_motion = \"lagrangian\" in axisymmetry");
  const Mesh2D& mesh = problem.mesh;
  check(vof_mesh_create(mesh.n_nodes(), mesh.node_xy.data(), mesh.n_elements(), mesh.n_elements(),
                        mesh.element_offsets.data(), mesh.element_nodes.data(), 0, &reference_),
        "vof_mesh_create");
}

RemapStep::~RemapStep() {
  vof_transport_destroy(&transport_);
  vof_mesh_destroy(&reference_);
}

std::vector<double> RemapStep::quality(const std::vector<double>& node_xy) const {
  return element_qualities(problem_.mesh.element_offsets, problem_.mesh.element_nodes, node_xy, problem_.mesh.node_xy);
}

bool RemapStep::due(int step, const std::vector<double>& quality) const {
  const AleControls& ale = problem_.ale;
  if (ale.mesh_motion == MeshMotion::lagrangian) return false;
  if (ale.interval > 0) return step % ale.interval == 0;
  return std::any_of(quality.begin(), quality.end(), [&](double q) { return q < ale.quality_min; });
}

vof_mesh* RemapStep::moved_mesh(const std::vector<double>& node_xy) const {
  vof_mesh* moved = nullptr;
  check(vof_mesh_create_moved(reference_, node_xy.data(), &moved), "vof_mesh_create_moved");
  return moved;
}

// Alg. 1, lines 23-27 for one (sub-)step from x_from to x_to.
void RemapStep::transport(Fields& f, const std::vector<double>& x_from, const std::vector<double>& x_to,
                          RemapReport& report) {
  const Mesh2D& mesh = problem_.mesh;
  const auto n_elements = static_cast<std::size_t>(mesh.n_elements());
  const int n_materials = f.n_materials;
  auto clock = std::chrono::steady_clock::now();
  const MeshHandle before(moved_mesh(x_from)), after(moved_mesh(x_to));
  // Lines 23-24: total transport volumes and the elements they touch.
  const vof_status status = transport_ == nullptr
                                ? vof_transport_create(before.get(), after.get(), problem_.ale.courant_max, &transport_)
                                : vof_transport_update(transport_, before.get(), after.get(), problem_.ale.courant_max);
  check(status, "vof_transport_update");
  std::vector<double> edge_volumes(mesh.element_nodes.size()), courant(n_elements);
  check(vof_transport_volumes(transport_, edge_volumes.data(), nullptr, courant.data()), "vof_transport_volumes");
  for (std::size_t e = 0; e < n_elements; ++e) {
    report.courant = std::max(report.courant, courant[e]);
    for (auto i = mesh.element_offsets[e]; i < mesh.element_offsets[e + 1]; ++i)
      if (edge_volumes[static_cast<std::size_t>(i)] != 0.0) f.affected[e] = 1;
  }
  report.timings.volumes += seconds_since(clock);
  clock = std::chrono::steady_clock::now();
  // Lines 18, 25-26: interfaces on x-, material transport volumes, fractions.
  std::vector<int32_t> order(problem_.ale.material_order.begin(), problem_.ale.material_order.end());
  const vof_interface_method method =
      problem_.ale.interface == InterfaceMethod::lvira ? VOF_INTERFACE_LVIRA : VOF_INTERFACE_YOUNGS;
  const auto field_order = problem_.ale.remap_order == 1 ? VOF_REMAP_FIRST_ORDER : VOF_REMAP_SECOND_ORDER;
  std::vector<double> fractions(f.fractions.size()), boundary(static_cast<std::size_t>(n_materials));
  double repaired = 0.0;
  if (n_materials > 1) {
    check(vof_transport_materials(transport_, n_materials, f.fractions.data(), method,
                                  order.empty() ? nullptr : order.data(), fractions.data(), &repaired),
          "vof_transport_materials");
    check(vof_transport_boundary_volumes(transport_, boundary.data()), "vof_transport_boundary_volumes");
  } else {  // one material: its fraction stays 1, its fluxes are the total ones
    check(vof_transport_materials(transport_, 1, f.fractions.data(), method, nullptr, fractions.data(), &repaired),
          "vof_transport_materials");
  }
  report.repaired_volume += repaired;
  for (double v : boundary) report.boundary_volume += std::abs(v);
  report.timings.interfaces += seconds_since(clock);
  clock = std::chrono::steady_clock::now();

  // Line 27: the remaining variables, each material with its own fluxes.
  std::vector<double> densities(f.densities.size());
  std::vector<double> rho(n_elements), rho_new(n_elements);
  for (int k = 0; k < n_materials; ++k) {
    for (std::size_t e = 0; e < n_elements; ++e) rho[e] = f.densities[e * n_materials + k];
    check(vof_transport_remap_material_field(transport_, k, 1, nullptr, rho.data(), field_order, rho_new.data()),
          "vof_transport_remap_material_field (density)");
    for (std::size_t e = 0; e < n_elements; ++e) densities[e * n_materials + k] = rho_new[e];
    constexpr int slots = fem::points_per_element;
    std::vector<double> stress(f.stress[k].size());
    check(vof_transport_remap_material_field(transport_, k, 4 * slots, nullptr, f.stress[k].data(), field_order,
                                             stress.data()),
          "vof_transport_remap_material_field (stress)");
    f.stress[k] = std::move(stress);
    // The state: entries in Pa per unit volume, the others per unit mass.
    const std::vector<char>& is_stress = materials_.state_is_stress(k);
    const auto size = slots * is_stress.size();  // all points' states of an element
    for (const bool per_volume : {true, false}) {
      std::vector<std::size_t> entries;
      for (std::size_t i = 0; i < size; ++i)
        if (static_cast<bool>(is_stress[i % is_stress.size()]) == per_volume) entries.push_back(i);
      if (entries.empty()) continue;
      const auto m = entries.size();
      std::vector<double> values(m * n_elements), remapped(m * n_elements);
      for (std::size_t e = 0; e < n_elements; ++e)
        for (std::size_t j = 0; j < m; ++j) values[e * m + j] = f.state[k][e * size + entries[j]];
      check(vof_transport_remap_material_field(transport_, k, static_cast<int32_t>(m), per_volume ? nullptr : rho.data(),
                                               values.data(), field_order, remapped.data()),
            "vof_transport_remap_material_field (state)");
      for (std::size_t e = 0; e < n_elements; ++e)
        for (std::size_t j = 0; j < m; ++j) f.state[k][e * size + entries[j]] = remapped[e * m + j];
    }
  }
  std::vector<double> velocity(f.velocity.size()), acceleration(f.acceleration.size());
  check(vof_transport_remap_nodal_velocity(transport_, f.densities.data(), f.velocity.data(), velocity.data(), nullptr),
        "vof_transport_remap_nodal_velocity");
  check(vof_transport_remap_nodal_velocity(transport_, f.densities.data(), f.acceleration.data(), acceleration.data(),
                                           nullptr),
        "vof_transport_remap_nodal_velocity (acceleration)");
  f.fractions = std::move(fractions);
  f.densities = std::move(densities);
  f.velocity = std::move(velocity);
  f.acceleration = std::move(acceleration);
  report.timings.fields += seconds_since(clock);
}

RemapStep::Fields RemapStep::gather(const fem::CoreState& state) const {
  constexpr int slots = fem::points_per_element;
  const auto n_elements = static_cast<std::size_t>(problem_.mesh.n_elements());
  Fields f;
  f.n_materials = state.n_materials;
  f.fractions = state.fractions;
  f.densities = state.densities;
  f.velocity = state.velocity;
  f.acceleration = state.acceleration;
  f.affected.assign(n_elements, 0);
  for (int k = 0; k < state.n_materials; ++k) {
    const auto size = static_cast<std::size_t>(materials_.state_size(k));
    f.stress.emplace_back(4 * slots * n_elements, 0.0);
    f.state.emplace_back(slots * size * n_elements, 0.0);
    for (std::size_t e = 0; e < n_elements; ++e) {
      const int n_points = problem_.mesh.element_offsets[e + 1] - problem_.mesh.element_offsets[e] == 3 ? 1 : slots;
      for (int g = 0; g < slots; ++g) {
        const int from = g < n_points ? g : 0;
        const double* stress = &state.stress[state.stress_index(static_cast<int>(e), from, k)];
        // data() + index, not &state[index]: with no state variables in any
        // material the vector is empty (UBSan: reference binding to null).
        const double* point_state = state.state.data() + state.state_index(static_cast<int>(e), from, k);
        std::copy(stress, stress + 4, f.stress[k].begin() + static_cast<std::ptrdiff_t>((e * slots + g) * 4));
        std::copy(point_state, point_state + size,
                  f.state[k].begin() + static_cast<std::ptrdiff_t>((e * slots + g) * size));
      }
    }
  }
  return f;
}

bool RemapStep::write_back(Fields& f, const std::vector<double>& v_plus, const std::vector<double>& x_plus,
                           fem::CoreState& state, RemapReport& report) const {
  constexpr int slots = fem::points_per_element;
  const Mesh2D& mesh = problem_.mesh;
  const int n_materials = state.n_materials;
  for (std::size_t e = 0; e < f.affected.size(); ++e) {
    if (!f.affected[e]) continue;
    const int n = static_cast<int>(mesh.element_offsets[e + 1] - mesh.element_offsets[e]);
    std::array<double, 8> xe{};
    for (int a = 0; a < n; ++a)
      for (int c = 0; c < 2; ++c)
        xe[2 * a + c] = x_plus[2 * static_cast<std::size_t>(mesh.element_nodes[mesh.element_offsets[e] + a]) + c];
    const fem::ElementQuadrature q = fem::element_quadrature(problem_.geometry, n, std::span<const double>(xe.data(), 2 * n));
    double pressure = 0.0, mass = 0.0;
    for (int k = 0; k < n_materials; ++k) {
      const std::size_t i = e * n_materials + k;
      const auto size = static_cast<std::size_t>(materials_.state_size(k));
      for (int g = 0; g < slots; ++g) {
        double* stress_g = &f.stress[k][(e * slots + g) * 4];
        const std::span<double> state_g(f.state[k].data() + (e * slots + g) * size, size);
        materials::Tensor4 stress{stress_g[0], stress_g[1], stress_g[2], stress_g[3]};
        if (f.fractions[i] > 0.0 && !materials_.is_void(k)) {
          try {
            const double correction = materials_.project_state(k, stress, state_g);
            if (correction > 0.0) {
              ++report.corrected_states;
              report.largest_correction = std::max(report.largest_correction, correction);
            }
          } catch (const Error& error) {
            report.ok = false;
            report.message = "element " + std::to_string(e) + ": " + error.what();
            return false;
          }
        }
        if (g < q.n_points)  // eq. (37), the points' volume mean
          pressure -= f.fractions[i] * (stress[0] + stress[1] + stress[2]) / 3.0 * q.points[g].volume / q.volume;
        std::copy(stress.begin(), stress.end(),
                  state.stress.begin() + static_cast<std::ptrdiff_t>(state.stress_index(static_cast<int>(e), g, k)));
        std::copy(state_g.begin(), state_g.end(),
                  state.state.begin() + static_cast<std::ptrdiff_t>(state.state_index(static_cast<int>(e), g, k)));
      }
      mass += f.densities[i] * f.fractions[i] * v_plus[e];
    }
    state.pressure[e] = pressure;
    state.mass[e] = mass;
  }
  return true;
}

RemapReport RemapStep::apply(fem::CoreState& state, const std::vector<double>& quality) {
  RemapReport report;
  report.quality_before = quality.empty() ? 1.0 : *std::min_element(quality.begin(), quality.end());
  // Lines 20-22: flag the nodes of poor elements, relocate.
  auto clock = std::chrono::steady_clock::now();
  const Relocation relocation = relocation_.relocate(state.node_xy, quality);
  report.timings.relocation = seconds_since(clock);
  report.flagged_elements = relocation.flagged_elements;
  report.moved_nodes = relocation.moved_nodes;
  report.quality_after = report.quality_before;
  if (relocation.moved_nodes == 0) return report;
  const Mesh2D& mesh = problem_.mesh;
  const auto n_elements = static_cast<std::size_t>(mesh.n_elements());
  const int n_materials = state.n_materials;

  // The fields of x-: every quadrature point slot of every element.
  Fields start = gather(state);
  // Lines 23-27, sub-cycled until every sub-step meets the Courant limit.
  Fields f;
  try {
    for (int sub_steps = 1;; sub_steps *= 2) {
      f = start;
      RemapReport attempt = report;
      try {
        std::vector<double> x_from = state.node_xy, x_to(x_from.size());
        for (int s = 1; s <= sub_steps; ++s) {
          for (std::size_t i = 0; i < x_to.size(); ++i)
            x_to[i] = state.node_xy[i] + (relocation.node_xy[i] - state.node_xy[i]) * s / sub_steps;
          transport(f, x_from, x_to, attempt);
          x_from = x_to;
        }
        attempt.sub_steps = sub_steps;
        report = attempt;
        break;
      } catch (const CourantViolation& violation) {
        if (2 * sub_steps > max_sub_steps)
          throw Error("the relocation needs more than " + std::to_string(max_sub_steps) +
                      " sub-steps: " + violation.message);
      }
    }
  } catch (const Error& error) {
    report.ok = false;
    report.message = error.what();
    return report;
  }

  // Masses on x- and x+, the admissible states, and the state on x+.
  clock = std::chrono::steady_clock::now();
  std::vector<double> v_minus(n_elements), v_plus(n_elements);
  {
    const MeshHandle before(moved_mesh(state.node_xy)), after(moved_mesh(relocation.node_xy));
    check(vof_mesh_element_volumes(before.get(), v_minus.data()), "vof_mesh_element_volumes");
    check(vof_mesh_element_volumes(after.get(), v_plus.data()), "vof_mesh_element_volumes");
  }
  for (int k = 0; k < n_materials; ++k) {
    const double m_minus = material_mass(state.fractions, state.densities, v_minus, n_materials, k);
    const double m_plus = material_mass(f.fractions, f.densities, v_plus, n_materials, k);
    report.mass_change.push_back(m_minus > 0.0 ? (m_plus - m_minus) / m_minus : 0.0);
  }
  if (!write_back(f, v_plus, relocation.node_xy, state, report)) return report;
  state.node_xy = relocation.node_xy;
  state.fractions = std::move(f.fractions);
  state.densities = std::move(f.densities);
  state.velocity = std::move(f.velocity);
  state.acceleration = std::move(f.acceleration);
  report.timings.states = seconds_since(clock);
  const std::vector<double> after = this->quality(state.node_xy);
  report.quality_after = after.empty() ? 1.0 : *std::min_element(after.begin(), after.end());
  report.remapped = true;
  return report;
}

}  // namespace mmale::ale
