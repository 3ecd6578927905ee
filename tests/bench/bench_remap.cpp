// Remap-step throughput: one full two-material remap step of the Eulerian
// single-vortex run (Sect. 5.4, Alg. 6) -- vof_mesh_create_moved for x-,
// vof_transport_create (edge transport volumes, CFL check (74)) and
// vof_transport_materials (reconstruction on x-, truncation volumes,
// eq. (73)) -- on N x N Cartesian and perturbed meshes. Prints element
// updates per second and the time per element, which stays flat across N
// when the step is O(N_elements). Both the wall time and the process CPU
// time of the step are measured (the shortest over the repeats); on a busy
// machine the CPU time is the cost on one core. Timings are reported, never
// asserted.
//
//   taskset -c 1 build/tests/bench/bench_remap [--sizes 64,128,256,512,1024]
//       [--mesh cartesian|perturbed] [--method youngs|lvira] [--min-time 1]
//       [--advance K] [--reuse yes]
// --advance K times the step after K steps of the run instead of the first
// step (the fractions then carry the round-off residues of earlier steps).
// --reuse yes re-targets one transport with vof_transport_update (a time
// loop's path) instead of creating one per step.
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

#include "exact_fractions.hpp"
#include "problems.hpp"
#include "tables.hpp"
#include "trajectories.hpp"

namespace {

using namespace verification;
using Clock = std::chrono::steady_clock;

struct Options {
  std::vector<std::int64_t> sizes{64, 128, 256, 512, 1024};
  std::vector<MeshKind> meshes;
  std::vector<vof_interface_method> methods;
  double min_time = 1.0;  // seconds of repeated steps per row
  int advance = 0;        // steps of the run before the timed step
  bool reuse = false;     // one transport re-targeted by vof_transport_update
};

// Shortest time of the three parts of one step over repeated steps.
struct StepTimes {
  double moved = 1e300, transport = 1e300, materials = 1e300, total = 1e300, cpu = 1e300;
  int repeats = 0;
};

double cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

StepTimes time_step(const Mesh &mesh, const std::vector<double> &lagrangian, const std::vector<double> &fractions,
                    vof_interface_method method, double min_time, bool reuse) {
  std::vector<double> new_fractions(fractions.size());
  StepTimes times;
  // --reuse: the time loop's path, one transport re-targeted every step by
  // vof_transport_update (its storage reused) instead of created anew.
  vof_transport *kept_raw = nullptr;
  if (reuse) {
    vof_check(vof_transport_create(mesh.handle.get(), mesh.handle.get(), 1.0, &kept_raw), "vof_transport_create");
  }
  const TransportHandle kept(kept_raw);
  const auto begin = Clock::now();
  while (times.repeats < 3 || seconds_since(begin) < min_time) {
    const double cpu0 = cpu_seconds();
    const auto t0 = Clock::now();
    vof_mesh *moved_raw = nullptr;
    vof_check(vof_mesh_create_moved(mesh.handle.get(), lagrangian.data(), &moved_raw), "vof_mesh_create_moved");
    const MeshHandle moved(moved_raw);
    const auto t1 = Clock::now();
    vof_transport *transport_raw = nullptr;
    if (reuse) {
      vof_check(vof_transport_update(kept.get(), moved.get(), mesh.handle.get(), 1.0), "vof_transport_update");
    } else {
      vof_check(vof_transport_create(moved.get(), mesh.handle.get(), 1.0, &transport_raw), "vof_transport_create");
    }
    const TransportHandle transport(transport_raw);
    vof_transport *step_transport = reuse ? kept.get() : transport.get();
    const auto t2 = Clock::now();
    vof_check(vof_transport_materials(step_transport, 2, fractions.data(), method, nullptr, new_fractions.data(),
                                      nullptr),
              "vof_transport_materials");
    const auto t3 = Clock::now();
    times.cpu = std::min(times.cpu, cpu_seconds() - cpu0);
    const auto span = [](Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); };
    times.moved = std::min(times.moved, span(t0, t1));
    times.transport = std::min(times.transport, span(t1, t2));
    times.materials = std::min(times.materials, span(t2, t3));
    times.total = std::min(times.total, span(t0, t3));
    ++times.repeats;
  }
  return times;
}

// One untimed step of the run from t to t + dt.
std::vector<double> remap_step(const Mesh &mesh, const Problem &problem, double t, double dt,
                               const std::vector<double> &fractions, vof_interface_method method) {
  const std::vector<double> lagrangian = lagrangian_nodes(mesh, problem.flow, t, dt, 2);
  vof_mesh *moved_raw = nullptr;
  vof_check(vof_mesh_create_moved(mesh.handle.get(), lagrangian.data(), &moved_raw), "vof_mesh_create_moved");
  const MeshHandle moved(moved_raw);
  vof_transport *transport_raw = nullptr;
  vof_check(vof_transport_create(moved.get(), mesh.handle.get(), 1.0, &transport_raw), "vof_transport_create");
  const TransportHandle transport(transport_raw);
  std::vector<double> new_fractions(fractions.size());
  vof_check(vof_transport_materials(transport.get(), 2, fractions.data(), method, nullptr, new_fractions.data(), nullptr),
            "vof_transport_materials");
  return new_fractions;
}

Options parse(int argc, char **argv) {
  Options options;
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    if (k + 1 >= argc) throw std::invalid_argument(arg + " needs a value");
    const std::string value = argv[++k];
    if (arg == "--sizes") {
      options.sizes.clear();
      std::stringstream stream(value);
      std::string item;
      while (std::getline(stream, item, ',')) options.sizes.push_back(std::stoll(item));
    } else if (arg == "--mesh") {
      if (value == "cartesian") options.meshes.push_back(MeshKind::cartesian);
      else if (value == "perturbed") options.meshes.push_back(MeshKind::perturbed);
      else throw std::invalid_argument("unknown mesh '" + value + "'");
    } else if (arg == "--method") {
      if (value == "youngs") options.methods.push_back(VOF_INTERFACE_YOUNGS);
      else if (value == "lvira") options.methods.push_back(VOF_INTERFACE_LVIRA);
      else throw std::invalid_argument("unknown method '" + value + "'");
    } else if (arg == "--min-time") {
      options.min_time = std::stod(value);
    } else if (arg == "--advance") {
      options.advance = std::stoi(value);
    } else if (arg == "--reuse") {
      options.reuse = value == "1" || value == "yes";
    } else {
      throw std::invalid_argument("unknown option '" + arg + "'");
    }
  }
  if (options.meshes.empty()) options.meshes = {MeshKind::cartesian, MeshKind::perturbed};
  if (options.methods.empty()) options.methods = {VOF_INTERFACE_YOUNGS};
  return options;
}

void run(const Options &options) {
  // The first step of the single vortex (T = 8) at CFL 0.5: the disk
  // R = 0.15 at (0.5, 0.75), every node moved by at most h / 2.
  const Problem problem = make_problem("single-vortex");
  Table table(std::string("Remap step (create_moved + ") + (options.reuse ? "transport_update" : "transport_create") +
                  " + transport_materials), single vortex, CFL 0.5, step " +
                  cell(static_cast<long long>(options.advance)) + "; ns/element and Melem/s from the CPU time",
              {"mesh", "method", "N", "elements", "mixed", "repeats", "moved[ms]", "transport[ms]", "materials[ms]",
               "step[ms]", "cpu[ms]", "ns/element", "Melem/s"});
  for (const MeshKind kind : options.meshes)
    for (const vof_interface_method method : options.methods)
      for (const std::int64_t n : options.sizes) {
        const Mesh mesh = make_mesh(kind, n, problem.flow.box);
        const double dt = 0.5 * mesh.characteristic_length / problem.flow.max_speed;
        const std::vector<double> initial = exact_fractions(mesh, problem.initial);
        std::vector<double> fractions(2 * initial.size());
        for (std::size_t e = 0; e < initial.size(); ++e) {
          fractions[2 * e] = initial[e];
          fractions[2 * e + 1] = 1 - initial[e];
        }
        for (int step = 0; step < options.advance; ++step) fractions = remap_step(mesh, problem, step * dt, dt, fractions, method);
        const std::vector<double> lagrangian = lagrangian_nodes(mesh, problem.flow, options.advance * dt, dt, 2);
        long long mixed = 0;
        for (std::size_t e = 0; e < initial.size(); ++e) mixed += fractions[2 * e] > 0 && fractions[2 * e] < 1;
        const StepTimes t = time_step(mesh, lagrangian, fractions, method, options.min_time, options.reuse);
        const double elements = static_cast<double>(mesh.n_elements());
        table.add_row({mesh_kind_name(kind), method == VOF_INTERFACE_LVIRA ? "lvira" : "youngs",
                       cell(static_cast<long long>(n)), cell(static_cast<long long>(mesh.n_elements())), cell(mixed),
                       cell(static_cast<long long>(t.repeats)), cell("%.3f", 1e3 * t.moved),
                       cell("%.3f", 1e3 * t.transport), cell("%.3f", 1e3 * t.materials), cell("%.3f", 1e3 * t.total),
                       cell("%.3f", 1e3 * t.cpu), cell("%.1f", 1e9 * t.cpu / elements),
                       cell("%.2f", elements / t.cpu / 1e6)});
      }
  table.print(stdout);
}

}  // namespace

int main(int argc, char **argv) {
  try {
    run(parse(argc, argv));
    return EXIT_SUCCESS;
  } catch (const std::exception &error) {
    std::fprintf(stderr, "bench_remap: %s\n", error.what());
    return EXIT_FAILURE;
  }
}
