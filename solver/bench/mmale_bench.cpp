// mmale-bench: wall time of the Lagrangian core per step and per Newton
// iteration, split into assembly + constitutive updates, linear solves and
// the rest, on a quasi-static von Mises block of about 1k, 10k and 100k
// quadrilaterals (or the element counts given on the command line), the
// growth exponent of the time per iteration between sizes, and the peak
// resident memory (getrusage ru_maxrss, a process-wide maximum: sizes run
// in increasing order, so each row's figure is the peak up to that size).
//
// The block [0, 1] x [0, 1] m (E = 10 MPa, nu = 0.3, yield stress 10 kPa)
// stands on a fixed base between smooth walls (rollers) and is compressed
// at the top by 0.1 % per step (oedometric): elastic in the first step,
// plastic from the second (yield at about 0.13 % strain), so Newton
// iterates on the return mapping.
//
// --remap: the same block with a circular elastic inclusion of radius 0.3 m
// (multi-material elements along its interface) and mesh_motion = "ale"
// with every element flagged, so that every step is followed by a remap
// (Alg. 1, lines 18-27: quality, relocation, reconstruction, transport of
// all fields); the table gives a remap's time, split by phase, against
// the Newton iteration and the Lagrangian step of the same mesh.
// --amd, --metis: that UMFPACK ordering instead of its default ([solver] ordering).
// usage: mmale-bench [--remap] [--amd|--metis] [STEPS] [ELEMENTS...]   (default 3 1024 10000 99856)
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "fem/simulation.hpp"
#include "mesh/structured_mesh.hpp"
#include "vof/vof.h"

namespace {

using namespace mmale;

Problem von_mises_block(std::int64_t per_side) {
  Problem p;
  RectangleMeshSpec spec;
  spec.nx = spec.ny = per_side;
  p.mesh = rectangle_mesh(spec);
  p.materials = {MaterialSpec{"block",
                              "von_mises",
                              {{"young_modulus", 1e7}, {"poisson_ratio", 0.3}, {"yield_stress", 1e4}},
                              2000.0}};
  p.fractions.assign(static_cast<std::size_t>(p.mesh.n_elements()), 1.0);
  p.velocity_bcs = {{"left", 0, PiecewiseLinear{{{0.0, 0.0}}}},
                    {"right", 0, PiecewiseLinear{{{0.0, 0.0}}}},
                    {"bottom", 0, PiecewiseLinear{{{0.0, 0.0}}}},
                    {"bottom", 1, PiecewiseLinear{{{0.0, 0.0}}}},
                    {"top", 1, PiecewiseLinear{{{0.0, -1e-3}}}}};
  p.time.quasi_static = true;
  p.time.end_time = 1e9;
  return p;
}

// The block with an inclusion: exact fractions of the disk (libvof) and an
// ALE remap after every step.
Problem block_with_inclusion(std::int64_t per_side) {
  Problem p = von_mises_block(per_side);
  p.materials.push_back(MaterialSpec{"inclusion", "linear_elastic", {{"young_modulus", 5e7}, {"poisson_ratio", 0.3}},
                                     2500.0});
  const Mesh2D& m = p.mesh;
  vof_mesh* mesh = nullptr;
  std::vector<double> disk(static_cast<std::size_t>(m.n_elements()));
  const double centre[2] = {0.5, 0.5};
  if (vof_mesh_create(m.n_nodes(), m.node_xy.data(), m.n_elements(), m.n_elements(), m.element_offsets.data(),
                      m.element_nodes.data(), 0, &mesh) != VOF_SUCCESS ||
      vof_mesh_volume_fractions_disk(mesh, centre, 0.3, disk.data()) != VOF_SUCCESS) {
    std::fprintf(stderr, "mmale-bench: libvof: %s\n", vof_last_error_message());
    std::exit(1);
  }
  vof_mesh_destroy(&mesh);
  p.fractions.clear();
  for (double f : disk) p.fractions.insert(p.fractions.end(), {1.0 - f, f});
  p.ale.mesh_motion = MeshMotion::ale;
  p.ale.quality_min = 1.0;  // every deformed element flagged: a remap after every step
  return p;
}

double peak_memory_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss in KiB on Linux
}

struct Row {
  std::int64_t elements = 0;
  int steps = 0, iterations = 0, jacobians = 0;
  double setup = 0.0, total = 0.0, assembly = 0.0, jacobian = 0.0, solve = 0.0, memory = 0.0;
  RemapTimings remap;  // summed over the steps
};

Row run(std::int64_t per_side, int steps, bool remap, FillOrdering ordering) {
  using clock = std::chrono::steady_clock;
  Row row;
  Problem problem = remap ? block_with_inclusion(per_side) : von_mises_block(per_side);
  problem.solver.ordering = ordering;
  row.elements = problem.mesh.n_elements();
  const auto t0 = clock::now();
  Simulation sim(problem);
  const auto t1 = clock::now();
  row.setup = std::chrono::duration<double>(t1 - t0).count();
  for (int s = 0; s < steps; ++s) {
    const StepReport r = sim.step(1.0);
    if (!r.converged) {
      std::fprintf(stderr, "mmale-bench: %lld elements, step %d: %s\n", static_cast<long long>(row.elements), s + 1,
                   r.message.c_str());
      std::exit(1);
    }
    row.iterations += r.newton_iterations;
    row.assembly += r.assembly_seconds;
    row.jacobians += r.jacobian_assemblies;
    row.jacobian += r.jacobian_seconds;
    row.solve += r.solve_seconds;
    const RemapTimings& t = r.remap_timings;
    row.remap.quality += t.quality;
    row.remap.relocation += t.relocation;
    row.remap.volumes += t.volumes;
    row.remap.interfaces += t.interfaces;
    row.remap.fields += t.fields;
    row.remap.states += t.states;
  }
  row.total = std::chrono::duration<double>(clock::now() - t1).count();
  row.steps = steps;
  row.memory = peak_memory_mib();
  return row;
}

}  // namespace

void print_remap_split(const Row& r) {
  const RemapTimings& t = r.remap;
  const double lagrangian = r.total - t.total();  // the Lagrangian steps' share of the run
  std::printf("%9lld remap %8.1f ms per step = %5.1f %% of a Lagrangian step, %5.1f %% of a Newton iteration; "
              "split: quality %.1f, relocation %.1f, volumes %.1f, interfaces %.1f, fields %.1f, states %.1f ms\n",
              static_cast<long long>(r.elements), 1e3 * t.total() / r.steps, 100.0 * t.total() / lagrangian,
              100.0 * t.total() / r.steps / (lagrangian / r.iterations), 1e3 * t.quality / r.steps,
              1e3 * t.relocation / r.steps, 1e3 * t.volumes / r.steps, 1e3 * t.interfaces / r.steps,
              1e3 * t.fields / r.steps, 1e3 * t.states / r.steps);
}

int main(int argc, char** argv) {
  int steps = 3;
  std::vector<std::int64_t> sizes{1024, 10000, 99856};
  int first = 1;
  bool remap = false;
  FillOrdering ordering = FillOrdering::automatic;
  for (; first < argc && std::string(argv[first]).starts_with("--"); ++first) {
    if (std::string(argv[first]) == "--remap") remap = true;
    else if (std::string(argv[first]) == "--amd") ordering = FillOrdering::amd;
    else if (std::string(argv[first]) == "--metis") ordering = FillOrdering::metis;
  }
  if (argc > first) {
    steps = std::atoi(argv[first]);
    if (steps < 1) {
      std::fprintf(stderr, "usage: mmale-bench [--remap] [--amd|--metis] [STEPS >= 1] [ELEMENTS...]\n");
      return 2;
    }
  }
  if (argc > first + 1) {
    sizes.clear();
    for (int i = first + 1; i < argc; ++i) sizes.push_back(std::atoll(argv[i]));
  }
  std::printf("quasi-static von Mises block%s, %d steps (0.1 %% oedometric compression each), times in ms\n",
              remap ? " with an inclusion, a remap after every step" : "", steps);
  std::printf("%9s %6s %6s %10s %10s %12s %10s %10s %10s %9s %10s %10s %13s\n", "elements", "steps", "Newton",
              "setup", "per step", "per Newton", "assembly", "solve", "rest", "exponent", "peak MiB", "Jacobians",
              "per Jacobian");
  double previous_elements = 0.0, previous_per_iteration = 0.0;
  for (std::int64_t n : sizes) {
    const auto per_side = std::max<std::int64_t>(1, std::llround(std::sqrt(static_cast<double>(n))));
    const Row r = run(per_side, steps, remap, ordering);
    const double it = r.iterations;
    const double per_iteration = 1e3 * r.total / it;
    const double rest = r.total - r.assembly - r.solve;
    std::string exponent = "-";
    if (previous_elements > 0.0) {
      char text[32];
      std::snprintf(text, sizeof text, "%.2f",
                    std::log(per_iteration / previous_per_iteration) / std::log(r.elements / previous_elements));
      exponent = text;
    }
    std::printf("%9lld %6d %6d %10.1f %10.1f %12.1f %10.1f %10.1f %10.1f %9s %10.1f %10d %13.1f\n",
                static_cast<long long>(r.elements), r.steps, r.iterations, 1e3 * r.setup, 1e3 * r.total / r.steps,
                per_iteration, 1e3 * r.assembly / it, 1e3 * r.solve / it, 1e3 * rest / it, exponent.c_str(), r.memory,
                r.jacobians, r.jacobians > 0 ? 1e3 * r.jacobian / r.jacobians : 0.0);
    if (remap) print_remap_split(r);
    std::fflush(stdout);
    previous_elements = static_cast<double>(r.elements);
    previous_per_iteration = per_iteration;
  }
  std::printf("assembly, solve and rest are per Newton iteration (assembly includes the constitutive updates and\n"
              "the predictor's linearization); per Jacobian: one assembly of the residual with the consistent Jacobian\n");
  return 0;
}
