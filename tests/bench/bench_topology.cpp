// Mesh topology build cost: vof_mesh_create (argument checks, element
// validation, Alg. 3, Alg. 4, boundary edges) for N x N quadrilateral meshes.
// Linear cost shows as a constant time and memory per element across N.
//
//   build/tests/bench/bench_topology --benchmark-samples 20
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <vector>

#include <catch2/catch.hpp>

#include "topology/mesh.hpp"
#include "vof/vof.h"

namespace {

// The CSR arrays of an n x n grid of unit-spaced quadrilaterals.
struct QuadGrid {
  explicit QuadGrid(int n) : n_nodes((n + 1) * std::int64_t{n + 1}), n_elements(n * std::int64_t{n}) {
    for (int j = 0; j <= n; ++j) {
      for (int i = 0; i <= n; ++i) {
        xy.push_back(i);
        xy.push_back(j);
      }
    }
    offsets.push_back(0);
    for (std::int64_t j = 0; j < n; ++j) {
      for (std::int64_t i = 0; i < n; ++i) {
        const std::int64_t x = j * (n + 1) + i;
        nodes.insert(nodes.end(), {x, x + 1, x + n + 2, x + n + 1});
        offsets.push_back(static_cast<std::int64_t>(nodes.size()));
      }
    }
  }

  vof_mesh* create() const {
    vof_mesh* mesh = nullptr;
    if (vof_mesh_create(n_nodes, xy.data(), n_elements, n_elements, offsets.data(), nodes.data(), 0, &mesh) !=
        VOF_SUCCESS) {
      FAIL(vof_last_error_message());
    }
    return mesh;
  }

  // The handle is a vof::Mesh and nothing else (see src/capi/mesh.cpp), so
  // its memory is that of the equivalent C++ mesh.
  std::size_t handle_bytes() const {
    std::vector<vof::Vec2> points(static_cast<std::size_t>(n_nodes));
    for (std::size_t x = 0; x < points.size(); ++x) points[x] = {xy[2 * x], xy[2 * x + 1]};
    return vof::Mesh(std::move(points), n_elements, offsets, nodes, 0).memory_bytes();
  }

  std::int64_t n_nodes, n_elements;
  std::vector<double> xy;
  std::vector<std::int64_t> offsets, nodes;
};

// Median wall time of a few builds, in seconds.
double median_build_seconds(const QuadGrid& grid, int repetitions) {
  std::vector<double> seconds;
  for (int r = 0; r < repetitions; ++r) {
    const auto start = std::chrono::steady_clock::now();
    vof_mesh* mesh = grid.create();
    const auto stop = std::chrono::steady_clock::now();
    vof_mesh_destroy(&mesh);
    seconds.push_back(std::chrono::duration<double>(stop - start).count());
  }
  std::sort(seconds.begin(), seconds.end());
  return seconds[seconds.size() / 2];
}

}  // namespace

TEST_CASE("mesh topology build, N x N quadrilaterals", "[topology]") {
  std::printf("%8s %10s %10s %14s %14s\n", "N", "elements", "seconds", "ns/element", "bytes/element");
  for (int n : {250, 500, 1000}) {
    const QuadGrid grid(n);
    const double seconds = median_build_seconds(grid, 5);
    const auto elements = static_cast<double>(grid.n_elements);
    std::printf("%8d %10lld %10.4f %14.1f %14.2f\n", n, static_cast<long long>(grid.n_elements), seconds,
                1e9 * seconds / elements, static_cast<double>(grid.handle_bytes()) / elements);
  }

  for (int n : {250, 500, 1000}) {
    const QuadGrid grid(n);
    BENCHMARK("vof_mesh_create " + std::to_string(n) + "^2 quads") {
      vof_mesh* mesh = grid.create();
      return vof_mesh_destroy(&mesh);
    };
  }
}
