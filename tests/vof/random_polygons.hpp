// Random test polygons shared by the geometry suites.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "geometry/vec2.hpp"

namespace vof::test {

/// Star-shaped around the origin with random radii: simple, mostly non-convex.
inline std::vector<Vec2> random_star(std::mt19937_64& rng, int m) {
  std::uniform_real_distribution<double> radius(0.2, 1.0);
  std::vector<Vec2> p;
  for (int i = 0; i < m; ++i) {
    const double t = 2 * std::numbers::pi * i / m, r = radius(rng);
    p.push_back({r * std::cos(t), r * std::sin(t)});
  }
  return p;
}

/// Convex: m points at sorted random angles on a random axis-aligned ellipse.
inline std::vector<Vec2> random_convex(std::mt19937_64& rng, int m) {
  std::uniform_real_distribution<double> angle(0, 2 * std::numbers::pi), axis(0.3, 1.5);
  std::vector<double> t(static_cast<std::size_t>(m));
  for (double& a : t) a = angle(rng);
  std::sort(t.begin(), t.end());
  const double ax = axis(rng), ay = axis(rng);
  std::vector<Vec2> p;
  for (double a : t) p.push_back({ax * std::cos(a), ay * std::sin(a)});
  return p;
}

}  // namespace vof::test
