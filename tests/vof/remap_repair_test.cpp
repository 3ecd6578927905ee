// Conservative repair of the volume fractions after eq. (73)
// (remap/fraction_repair.hpp): round-off overshoot below 0 or above V_e^+ is
// moved to the edge neighbours of the same material, and the fractions are
// renormalised.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "remap/fraction_repair.hpp"
#include "topology/mesh.hpp"

namespace {

// A row of three unit squares.
vof::Mesh row_of_three() {
  std::vector<vof::Vec2> nodes;
  for (int j = 0; j <= 1; ++j) {
    for (int i = 0; i <= 3; ++i) nodes.push_back({static_cast<double>(i), static_cast<double>(j)});
  }
  const std::vector<std::int64_t> offsets{0, 4, 8, 12};
  const std::vector<std::int64_t> element_nodes{0, 1, 5, 4, 1, 2, 6, 5, 2, 3, 7, 6};
  return vof::Mesh(std::move(nodes), 3, offsets, element_nodes, 0);
}

TEST(FractionRepair, MovesDeficitAndExcessToNeighboursConservatively) {
  const vof::Mesh mesh = row_of_three();
  const std::vector<double> volumes_after{1.0, 1.0, 1.0};
  // Element 1 has material 0 at -1e-15 (deficit) and material 1 at
  // 1 + 1e-15 (excess); its neighbours hold both materials.
  const std::vector<double> material_volumes{0.5, 0.5, -1e-15, 1.0 + 1e-15, 0.25, 0.75};
  std::vector<double> f(6), unplaced(2, -1.0);
  const double repaired = vof::repair_fractions(mesh, volumes_after, 2, material_volumes, f, unplaced);
  const double excess = (1.0 + 1e-15) - 1.0;  // as represented
  EXPECT_NEAR(repaired, 1e-15 + excess, 1e-30);
  for (int e = 0; e < 3; ++e) {
    EXPECT_GE(f[2 * e], 0.0);
    EXPECT_LE(f[2 * e + 1], 1.0);
    EXPECT_NEAR(f[2 * e] + f[2 * e + 1], 1.0, 1e-16);
  }
  EXPECT_EQ(f[2], 0.0);
  EXPECT_EQ(f[3], 1.0);
  // The deficit of material 0 was taken from elements 0 and 2 in proportion
  // to their holdings (0.5 : 0.25), the excess of material 1 given in
  // proportion to their room (0.5 : 0.25), so every material's total
  // (sum f V) is kept up to the renormalisation.
  double total0 = 0.0, total1 = 0.0;
  for (int e = 0; e < 3; ++e) {
    total0 += f[2 * e];
    total1 += f[2 * e + 1];
  }
  EXPECT_NEAR(total0, 0.5 - 1e-15 + 0.25, 2e-16);
  EXPECT_NEAR(total1, 0.5 + (1.0 + 1e-15) + 0.75, 1e-15);
  EXPECT_LE(std::abs(unplaced[0]), 3e-16);  // placed, up to round-off
  EXPECT_LE(std::abs(unplaced[1]), 3e-16);
}

// Where the neighbours cannot take the overshoot (none holds material 0 to
// cover the deficit, none has room for the excess of material 1), the repair
// clamps the element and reports what it could not place.
TEST(FractionRepair, ReportsWhatTheNeighboursCannotTake) {
  const vof::Mesh mesh = row_of_three();
  const std::vector<double> volumes_after{1.0, 1.0, 1.0};
  const std::vector<double> material_volumes{0.0, 1.0, -1e-3, 1.0 + 1e-3, 0.0, 1.0};
  std::vector<double> f(6), unplaced(2);
  EXPECT_EQ(vof::repair_fractions(mesh, volumes_after, 2, material_volumes, f, unplaced), 0.0);
  EXPECT_EQ(f, (std::vector<double>{0.0, 1.0, 0.0, 1.0, 0.0, 1.0}));
  EXPECT_NEAR(unplaced[0], -1e-3, 1e-18);  // created: the deficit stayed uncovered
  EXPECT_NEAR(unplaced[1], 1e-3, 1e-15);   // lost: the excess found no room
}

TEST(FractionRepair, LeavesValidFractionsAlone) {
  const vof::Mesh mesh = row_of_three();
  const std::vector<double> volumes_after{2.0, 1.0, 0.5};
  const std::vector<double> material_volumes{0.5, 1.5, 1.0, 0.0, 0.125, 0.375};
  std::vector<double> f(6), unplaced(2, -1.0);
  EXPECT_EQ(vof::repair_fractions(mesh, volumes_after, 2, material_volumes, f, unplaced), 0.0);
  EXPECT_EQ(f, (std::vector<double>{0.25, 0.75, 1.0, 0.0, 0.25, 0.75}));
  EXPECT_EQ(unplaced, (std::vector<double>{0.0, 0.0}));
}

}  // namespace
