// The range of coordinates libvof accepts. Areas, first moments, the exact
// predicates and the clipping multiply coordinate differences and sum those
// products over many vertices: beyond about 1e154 they overflow or vanish
// (the intersection area of two squares of size 1e154 came out as 0, the
// area of a square of size 1e200 as inf), and the disk areas square areas
// (the discriminant of a chord, fourth powers of lengths: inf beyond about
// 1e77). Coordinates up to 1e50 keep sixth powers of lengths below 1e301.
#pragma once

namespace vof {

constexpr double max_coordinate = 1e50;
constexpr const char* max_coordinate_text = "1e+50";

/// Whether |x| <= max_coordinate (false for NaN).
constexpr bool within_coordinate_range(double x) { return x <= max_coordinate && x >= -max_coordinate; }

}  // namespace vof
