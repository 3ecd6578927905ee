// vof-fractions: exact material volume fractions of a polygonal region on a
// structured quadrilateral mesh, written as a VTU file for ParaView.
//
// Each element's fraction is f_e = |Omega_e ∩ R| / |Omega_e| (eq. 68 with the
// indicator function of the region R), computed by exact polygon clipping
// through libvof's C API. The run checks its own result: the material volume
// sum_e f_e V_e must equal |R ∩ domain| to round-off.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "demo/region_file.hpp"
#include "output/vtu_writer.hpp"
#include "vof/vof.h"

namespace {

struct Options {
  long nx = 100, ny = 100;
  double x0 = 0.0, y0 = 0.0, x1 = 1.0, y1 = 1.0;
  std::string region_path, output_path;
};

void print_usage(std::FILE* to) {
  std::fprintf(to,
               "usage: vof-fractions [--nx N] [--ny N] [--domain X0 Y0 X1 Y1] REGION_FILE OUTPUT.vtu\n"
               "  Exact volume fractions of the polygon in REGION_FILE (one 'x y' per line)\n"
               "  on an N x N mesh of the rectangle [X0,X1] x [Y0,Y1]; writes a VTU file.\n");
}

double parse_number(const char* text, const char* what) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(v)) {
    throw std::runtime_error(std::string("invalid number '") + text + "' for " + what);
  }
  return v;
}

long parse_count(const char* text, const char* what) {
  const double v = parse_number(text, what);
  if (v < 1 || v > 1e5 || v != std::floor(v)) throw std::runtime_error(std::string(what) + " must be an integer in [1, 100000]");
  return static_cast<long>(v);
}

Options parse_options(int argc, char** argv) {
  Options o;
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto need = [&](int count) {
      if (i + count >= argc) throw std::runtime_error(arg + " needs " + std::to_string(count) + " value(s)");
    };
    if (arg == "--help" || arg == "-h") {
      print_usage(stdout);
      std::exit(0);
    } else if (arg == "--nx") {
      need(1);
      o.nx = parse_count(argv[++i], "--nx");
    } else if (arg == "--ny") {
      need(1);
      o.ny = parse_count(argv[++i], "--ny");
    } else if (arg == "--domain") {
      need(4);
      o.x0 = parse_number(argv[++i], "--domain X0");
      o.y0 = parse_number(argv[++i], "--domain Y0");
      o.x1 = parse_number(argv[++i], "--domain X1");
      o.y1 = parse_number(argv[++i], "--domain Y1");
    } else if (!arg.empty() && arg[0] == '-') {
      throw std::runtime_error("unknown option '" + arg + "'");
    } else {
      positional.push_back(arg);
    }
  }
  if (positional.size() != 2) throw std::runtime_error("expected REGION_FILE and OUTPUT.vtu");
  if (!(o.x1 > o.x0) || !(o.y1 > o.y0)) throw std::runtime_error("--domain needs X1 > X0 and Y1 > Y0");
  o.region_path = positional[0];
  o.output_path = positional[1];
  return o;
}

// Throws with libvof's message when a call fails.
void check(vof_status status, const char* call) {
  if (status != VOF_SUCCESS) {
    throw std::runtime_error(std::string(call) + " failed: " + vof_status_string(status) + ": " +
                             vof_last_error_message());
  }
}

struct StructuredMesh {
  std::vector<double> node_xy;
  std::vector<std::int64_t> offsets{0};
  std::vector<std::int64_t> connectivity;
};

// nx x ny quadrilaterals numbered row by row from the bottom left, nodes
// counter-clockwise (Sect. 5.2).
StructuredMesh make_structured_mesh(const Options& o) {
  StructuredMesh m;
  const double hx = (o.x1 - o.x0) / o.nx, hy = (o.y1 - o.y0) / o.ny;
  for (long j = 0; j <= o.ny; ++j) {
    for (long i = 0; i <= o.nx; ++i) {
      m.node_xy.push_back(i == o.nx ? o.x1 : o.x0 + i * hx);
      m.node_xy.push_back(j == o.ny ? o.y1 : o.y0 + j * hy);
    }
  }
  const long row = o.nx + 1;
  for (long j = 0; j < o.ny; ++j) {
    for (long i = 0; i < o.nx; ++i) {
      const std::int64_t n0 = j * row + i;
      m.connectivity.insert(m.connectivity.end(), {n0, n0 + 1, n0 + 1 + row, n0 + row});
      m.offsets.push_back(static_cast<std::int64_t>(m.connectivity.size()));
    }
  }
  return m;
}

int run(const Options& o) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<double> region = mmale::demo::read_region_file(o.region_path);
  const auto n_region = static_cast<std::int64_t>(region.size() / 2);
  const StructuredMesh mesh = make_structured_mesh(o);
  const std::int64_t n_nodes = static_cast<std::int64_t>(mesh.node_xy.size() / 2);
  const std::int64_t n_elements = static_cast<std::int64_t>(mesh.offsets.size() - 1);

  // Validate the mesh and get its boundary through the topology of Alg. 3/4.
  vof_mesh* handle = nullptr;
  check(vof_mesh_create(n_nodes, mesh.node_xy.data(), n_elements, n_elements, mesh.offsets.data(),
                        mesh.connectivity.data(), 0, &handle),
        "vof_mesh_create");
  std::int64_t n_boundary = 0;
  const vof_status sizes = vof_mesh_sizes(handle, nullptr, nullptr, nullptr, nullptr, &n_boundary);
  vof_mesh_destroy(&handle);
  check(sizes, "vof_mesh_sizes");

  std::vector<double> fraction(static_cast<std::size_t>(n_elements));
  double material_volume = 0.0;
  long full = 0, empty = 0;
  for (std::int64_t e = 0; e < n_elements; ++e) {
    double element_xy[8];
    for (int k = 0; k < 4; ++k) {
      const std::int64_t node = mesh.connectivity[static_cast<std::size_t>(4 * e + k)];
      element_xy[2 * k] = mesh.node_xy[static_cast<std::size_t>(2 * node)];
      element_xy[2 * k + 1] = mesh.node_xy[static_cast<std::size_t>(2 * node + 1)];
    }
    double volume = 0.0, material = 0.0;
    check(vof_polygon_area(4, element_xy, VOF_AREA_CROSS_PRODUCT, &volume), "vof_polygon_area");
    check(vof_polygon_boolean_area(VOF_BOOLEAN_INTERSECTION, 4, element_xy, n_region, region.data(), &material),
          "vof_polygon_boolean_area");
    // Clipping constructs points in floating point: clamp the last ulps.
    const double f = std::clamp(material / volume, 0.0, 1.0);
    fraction[static_cast<std::size_t>(e)] = f;
    material_volume += material;
    full += f == 1.0;
    empty += f == 0.0;
  }

  const double domain_xy[8] = {o.x0, o.y0, o.x1, o.y0, o.x1, o.y1, o.x0, o.y1};
  double region_in_domain = 0.0;
  check(vof_polygon_boolean_area(VOF_BOOLEAN_INTERSECTION, 4, domain_xy, n_region, region.data(), &region_in_domain),
        "vof_polygon_boolean_area");
  const double conservation_error =
      region_in_domain > 0.0 ? std::abs(material_volume - region_in_domain) / region_in_domain : 0.0;

  mmale::write_vtu(o.output_path, {mesh.node_xy, mesh.offsets, mesh.connectivity},
                   {{"volume_fraction", fraction}});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::printf("vof-fractions (libvof %s)\n", vof_version_string());
  std::printf("  mesh            %ld x %ld quadrilaterals on [%g, %g] x [%g, %g], %lld boundary edges\n", o.nx, o.ny,
              o.x0, o.x1, o.y0, o.y1, static_cast<long long>(n_boundary));
  std::printf("  region          %s, %lld vertices\n", o.region_path.c_str(), static_cast<long long>(n_region));
  std::printf("  elements        %ld full, %ld empty, %lld mixed\n", full, empty,
              static_cast<long long>(n_elements - full - empty));
  std::printf("  material volume sum f_e V_e = %.15g, |region ∩ domain| = %.15g\n", material_volume, region_in_domain);
  std::printf("  relative conservation error %.3e\n", conservation_error);
  std::printf("  wrote           %s (%.2f s)\n", o.output_path.c_str(), seconds);
  if (conservation_error > 1e-12) {
    std::fprintf(stderr, "vof-fractions: conservation error %.3e exceeds 1e-12\n", conservation_error);
    return 2;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(parse_options(argc, argv));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vof-fractions: %s\n", e.what());
    if (argc < 2) print_usage(stderr);
    return 1;
  }
}
