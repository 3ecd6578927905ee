// Exactness of the orientation predicates against integer arithmetic.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/predicates.hpp"
#include "vof/vof.h"

namespace {

using vof::Vec2;

// GCC's 128-bit integer, the exact oracle (__extension__ keeps -Wpedantic quiet).
__extension__ typedef __int128 exact_int;

// Coordinates are multiples of 2^-52 in [0, 32): scaled by 2^52 they are
// integers below 2^57, so determinants fit in 128-bit integers exactly.
exact_int scaled(double v) { return static_cast<exact_int>(std::ldexp(v, 52)); }

int exact_orientation(Vec2 a, Vec2 b, Vec2 c) {
  const exact_int det = (scaled(b.x) - scaled(a.x)) * (scaled(c.y) - scaled(a.y)) -
                       (scaled(b.y) - scaled(a.y)) * (scaled(c.x) - scaled(a.x));
  return (det > 0) - (det < 0);
}

int naive_orientation(Vec2 a, Vec2 b, Vec2 c) {
  const double det = (a.x - c.x) * (b.y - c.y) - (a.y - c.y) * (b.x - c.x);
  return (det > 0) - (det < 0);
}

}  // namespace

TEST(Predicates, Orient2dBasicCases) {
  EXPECT_EQ(vof::orient2d({0, 0}, {1, 0}, {0, 1}), 1);
  EXPECT_EQ(vof::orient2d({0, 0}, {0, 1}, {1, 0}), -1);
  EXPECT_EQ(vof::orient2d({0, 0}, {1, 1}, {3, 3}), 0);
  EXPECT_EQ(vof::orient2d({1, 1}, {1, 1}, {2, 5}), 0);
}

// Shewchuk's classic stress test: points near the line y = x, one ulp apart,
// where the naive determinant gives wrong signs.
TEST(Predicates, Orient2dIsExactNearDegenerateWhereNaiveFails) {
  const Vec2 b{12.0, 12.0}, c{24.0, 24.0};
  const double ulp = std::ldexp(1.0, -52);
  int naive_wrong = 0;
  for (int i = 0; i < 128; ++i) {
    for (int j = 0; j < 128; ++j) {
      const Vec2 a{0.5 + i * ulp, 0.5 + j * ulp};
      const int exact = exact_orientation(a, b, c);
      ASSERT_EQ(vof::orient2d(a, b, c), exact) << i << " " << j;
      naive_wrong += naive_orientation(a, b, c) != exact;
    }
  }
  EXPECT_GT(naive_wrong, 0) << "the stress test no longer stresses anything";
}

TEST(Predicates, Orient2dRandomNearlyCollinearMatchesIntegerOracle) {
  std::mt19937_64 rng(20261214);
  std::uniform_real_distribution<double> coordinate(0.0, 16.0);
  std::uniform_int_distribution<int> jitter(-4, 4);
  const double ulp = std::ldexp(1.0, -52);
  for (int k = 0; k < 200000; ++k) {
    const Vec2 a{std::ldexp(std::round(std::ldexp(coordinate(rng), 40)), -40),
                 std::ldexp(std::round(std::ldexp(coordinate(rng), 40)), -40)};
    const Vec2 b{std::ldexp(std::round(std::ldexp(coordinate(rng), 40)), -40),
                 std::ldexp(std::round(std::ldexp(coordinate(rng), 40)), -40)};
    // c on the segment, then nudged by a few units of 2^-52
    const double t = std::ldexp(std::round(std::ldexp(coordinate(rng) / 16.0, 8)), -8);
    const Vec2 c{a.x + t * (b.x - a.x) + jitter(rng) * ulp, a.y + t * (b.y - a.y) + jitter(rng) * ulp};
    ASSERT_EQ(vof::orient2d(a, b, c), exact_orientation(a, b, c)) << k;
    ASSERT_EQ(vof::orient2d(b, c, a), exact_orientation(a, b, c)) << k;
    ASSERT_EQ(vof::orient2d(b, a, c), -exact_orientation(a, b, c)) << k;
  }
}

TEST(Predicates, DotSignAndCrossSignAreExact) {
  const double ulp = std::ldexp(1.0, -52);
  EXPECT_EQ(vof::dot_sign({0, 0}, {1, 0}, {0, 5}), 0);
  EXPECT_EQ(vof::dot_sign({0.5, 0.5}, {12, 12}, {0.5 - ulp, 0.5 + ulp}), 0);
  EXPECT_EQ(vof::dot_sign({0.5, 0.5}, {12, 12}, {0.5 - ulp, 0.5 + 2 * ulp}), 1);
  EXPECT_EQ(vof::cross_sign({0, 0}, {3, 3}, {1, 0}, {2, 1}), 0);
  EXPECT_EQ(vof::cross_sign({0, 0}, {3, 3}, {1, 0}, {2, 1 + 2 * ulp}), 1);
  EXPECT_TRUE(vof::on_segment({1, 1}, {0, 0}, {2, 2}));
  EXPECT_FALSE(vof::on_segment({3, 3}, {0, 0}, {2, 2}));
  EXPECT_TRUE(vof::on_segment({2, 2}, {2, 2}, {2, 2}));
}

TEST(Predicates, CApiOrient2d) {
  const double a[2] = {0, 0}, b[2] = {1, 0}, c[2] = {0, 1}, bad[2] = {NAN, 0};
  int32_t o = 7;
  EXPECT_EQ(vof_orient2d(a, b, c, &o), VOF_SUCCESS);
  EXPECT_EQ(o, 1);
  EXPECT_EQ(vof_orient2d(a, bad, c, &o), VOF_ERROR_NOT_FINITE);
  EXPECT_EQ(vof_orient2d(a, nullptr, c, &o), VOF_ERROR_NULL_POINTER);
  EXPECT_EQ(o, 1) << "outputs untouched on failure";
}
