// Region files of the vof-fractions demonstration: one polygon vertex "x y"
// per line, in order around the region; blank lines and text after '#' are
// ignored. The region is read with the even-odd rule, so the vertex order
// does not matter for its extent.
#pragma once

#include <string>
#include <vector>

namespace mmale::demo {

/// Interleaved coordinates of the polygon; throws std::runtime_error naming
/// the file and line of the first malformed entry, or if fewer than three
/// vertices are given.
std::vector<double> read_region_file(const std::string& path);

}  // namespace mmale::demo
