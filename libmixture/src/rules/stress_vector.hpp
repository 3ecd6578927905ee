// Symmetric stress in the four components the C API passes:
// {xx, yy, zz, xy} (plane strain keeps zz; xz = yz = 0). SI: Pa.
#pragma once

#include <array>

namespace mixture {

using StressVector = std::array<double, 4>;
inline constexpr std::size_t stress_components = 4;

}  // namespace mixture
