// The ownership and thread-safety rules of vof.h for transports: a
// transport keeps its two meshes alive (their handles may be destroyed
// first), and transports of the same meshes run on different threads at
// once with the results of a serial run, bit for bit. Under the sanitizer
// build a dangling mesh would be a use after free.
#include <gtest/gtest.h>

#include <random>
#include <thread>
#include <vector>

#include "remap_test_meshes.hpp"
#include "vof/vof.h"

namespace {

using vof::test::CartesianArrays;

std::vector<double> disk_fractions(const vof_mesh* mesh, std::size_t n_elements) {
  std::vector<double> first(n_elements), both(2 * n_elements);
  const double center[2] = {0.4, 0.55};
  EXPECT_EQ(vof_mesh_volume_fractions_disk(mesh, center, 0.25, first.data()), VOF_SUCCESS);
  for (std::size_t e = 0; e < n_elements; ++e) both[2 * e] = first[e], both[2 * e + 1] = 1.0 - first[e];
  return both;
}

// One step from the mesh to a relocation of it: the new fractions.
std::vector<double> remap_once(vof_transport* t, const std::vector<double>& f) {
  std::vector<double> out(f.size());
  double repaired = 0.0;
  EXPECT_EQ(vof_transport_materials(t, 2, f.data(), VOF_INTERFACE_LVIRA, nullptr, out.data(), &repaired),
            VOF_SUCCESS)
      << vof_last_error_message();
  return out;
}

TEST(TransportHandles, KeepTheirMeshesAliveAfterTheHandlesAreDestroyed) {
  const CartesianArrays grid(16, 16, 1.0 / 16);
  std::mt19937_64 rng(3);
  vof::test::MeshHandle before = grid.create();
  const std::vector<double> f = disk_fractions(before.mesh, 256);
  vof_mesh* after = nullptr;
  ASSERT_EQ(vof_mesh_create_moved(before.mesh, vof::test::relocated_nodes(grid, grid.xy, 0.02, rng).data(), &after),
            VOF_SUCCESS);
  vof_transport* t = nullptr;
  ASSERT_EQ(vof_transport_create(before.mesh, after, 1.0, &t), VOF_SUCCESS) << vof_last_error_message();
  const std::vector<double> expected = remap_once(t, f);
  vof_mesh_destroy(&before.mesh);
  vof_mesh_destroy(&after);
  EXPECT_EQ(remap_once(t, f), expected);  // the meshes are the transport's now
  std::vector<double> courant(256);
  EXPECT_EQ(vof_transport_volumes(t, nullptr, nullptr, courant.data()), VOF_SUCCESS);
  vof_transport_destroy(&t);
}

TEST(TransportHandles, OneMeshPairServesTransportsOnSeveralThreads) {
  const CartesianArrays grid(24, 24, 1.0 / 24);
  std::mt19937_64 rng(5);
  vof::test::MeshHandle before = grid.create();
  const std::vector<double> f = disk_fractions(before.mesh, 576);
  vof::test::MeshHandle after =
      vof::test::moved_mesh(before.mesh, vof::test::relocated_nodes(grid, grid.xy, 0.015, rng));
  vof::test::TransportHandle serial;
  ASSERT_EQ(vof_transport_create(before.mesh, after.mesh, 1.0, &serial.transport), VOF_SUCCESS);
  const std::vector<double> expected = remap_once(serial.transport, f);
  constexpr int n_threads = 4;
  std::vector<std::vector<double>> results(n_threads);
  std::vector<std::thread> threads;
  for (int i = 0; i < n_threads; ++i) {
    threads.emplace_back([&, i] {
      vof_transport* t = nullptr;
      if (vof_transport_create(before.mesh, after.mesh, 1.0, &t) != VOF_SUCCESS) return;
      for (int repeat = 0; repeat < 5; ++repeat) results[static_cast<std::size_t>(i)] = remap_once(t, f);
      vof_transport_destroy(&t);
    });
  }
  for (std::thread& thread : threads) thread.join();
  for (const std::vector<double>& r : results) EXPECT_EQ(r, expected);
}

}  // namespace
