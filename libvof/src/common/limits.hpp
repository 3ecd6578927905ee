// The range of coordinates libvof accepts. Areas, first moments, the exact
// predicates and the clipping multiply coordinate differences and sum those
// products over many vertices: beyond about 1e154 they overflow or vanish
// (the intersection area of two squares of size 1e154 came out as 0, the
// area of a square of size 1e200 as inf), and the disk areas square areas
// (the discriminant of a chord, fourth powers of lengths: inf beyond about
// 1e77). Coordinates up to 1e50 keep sixth powers of lengths below 1e301.
// At the other end, products of tiny coordinates and of the round-off
// terms of their differences underflow: orient2d((1e-200, 0), (0, 0),
// (1, 1e-160)) came out 0, not -1, and a Boolean operation then failed. A
// non-zero coordinate must be at least 1e-140 in magnitude (products of two
// stay above 1e-280, the range in which the predicates are exact).
// Constructed coordinates (intersection points) below it are written as 0,
// an absolute change below 1e-140, so that every output is a valid input.
// Radii and semi-axes must be at least 1e-50: the disk areas take fourth
// powers of lengths.
#pragma once

namespace vof {

constexpr double max_coordinate = 1e50;
constexpr const char* max_coordinate_text = "1e+50";
constexpr double min_coordinate = 1e-140;
constexpr const char* min_coordinate_text = "1e-140";
constexpr double min_length = 1e-50;
constexpr const char* min_length_text = "1e-50";

/// Whether x is 0 or min_coordinate <= |x| <= max_coordinate (false for NaN).
constexpr bool within_coordinate_range(double x) {
  const double magnitude = x < 0.0 ? -x : x;
  return x == 0.0 || (magnitude >= min_coordinate && magnitude <= max_coordinate);
}

/// Why x is outside the range (for x with !within_coordinate_range(x)).
constexpr const char* coordinate_range_reason(double x) {
  return (x < 0.0 ? -x : x) > max_coordinate
             ? "beyond the supported range of +-1e+50 (areas and moments would overflow)"
             : "below 1e-140 and not 0 (the exact predicates would underflow; write 0)";
}

/// A constructed coordinate as libvof writes it: 0 below min_coordinate.
constexpr double output_coordinate(double x) { return (x < 0.0 ? -x : x) < min_coordinate ? 0.0 : x; }

}  // namespace vof
