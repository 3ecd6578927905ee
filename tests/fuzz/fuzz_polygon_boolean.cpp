// Fuzz target: the polygon Booleans of libvof's C API (vof.h:
// vof_polygon_boolean_area, vof_polygon_boolean) on two polygons A and B
// decoded from the bytes:
//   byte 0   n_a = 3 + byte % 8, n_b = 3 + (byte / 8) % 8, and the operation
//            whose output polygons are read, (byte / 64) % 3
//   byte 1   coordinate encoding, byte % 3:
//              0: int8 * 2^e (a grid of 256 values: coinciding vertices,
//                 vertices on edges, shared and collinear edges),
//              1: int16 * 2^e,
//              2: raw IEEE doubles (NaN, infinities, values beyond the
//                 +-1e50 range, subnormals);
//   byte 2   e, as int8 (encodings 0 and 1: exact dyadic values of
//            magnitudes from 2^-128 to 2^142);
//   then the 2 n_a coordinates of A and the 2 n_b of B (missing bytes 0).
//
// Checks:
//  - input outside vof.h's contract (a NaN or infinite coordinate, or one
//    beyond +-1e50 or non-zero below 1e-140) gives VOF_ERROR_NOT_FINITE or VOF_ERROR_INVALID_ARGUMENT
//    matching a defect the input has; valid input always succeeds (the
//    operations accept any polygons, self-intersecting ones by the
//    even-odd rule);
//  - with |A| and |B| the areas of A and B, each computed independently of
//    B and A as the intersection with a box around both, the areas of the
//    results satisfy
//      I + U = |A| + |B|,  I + D(A, B) = |A|,  I + D(B, A) = |B|,
//    and none is negative (I = |A n B|, U = |A u B|, D(A, B) = |A \ B|);
//  - vof_polygon_boolean reports its sizes on a capacity query, then writes
//    polygons of at least 3 vertices whose signed areas sum to the area of
//    vof_polygon_boolean_area.
//
// Tolerance: 1e-12 (|A| + |B| + L P) + 1000 d, L the largest coordinate
// magnitude, P the sum of the perimeters of A and B, d = 4.9e-324 the
// smallest subnormal. The predicates are exact and the areas summed
// relative to a vertex, so the error comes from the constructed crossing
// points, each rounded to double: an error of at most ulp(L) ~ 2.2e-16 L
// moves the result boundary by that much along output edges whose total
// length is at most P (a sliver of area ~2.2e-16 L P), and the summation
// adds a few ulps of the areas (bounded by |A| + |B|). 1e-12 leaves a
// factor of ~4000 for the number of vertices and the sums of several
// results, while any wrong region (a missing or extra piece) is far larger
// except for pieces thinner than ~1e-12 of the scale. Areas in the
// subnormal range round to multiples of d: hence the floor, negligible for
// any other input. An exact comparison with CGAL is not made here: the CGAL
// oracle of tests/vof/polygon_boolean_oracle_test.cpp is local to that test.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "vof/vof.h"

namespace {

constexpr double max_coordinate = 1e50, min_coordinate = 1e-140;  // vof.h, TOLERANCE POLICY
constexpr double relative_tolerance = 1e-12;

class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  // The next n bytes (zeros past the end) as an n-byte value of type T.
  template <class T>
  T next() {
    unsigned char raw[sizeof(T)] = {};
    for (unsigned char& b : raw) b = used_ < size_ ? data_[used_++] : 0;
    T value;
    std::memcpy(&value, raw, sizeof value);
    return value;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_, used_ = 0;
};

using Polygon = std::vector<double>;  // interleaved x, y

double decode_coordinate(Bytes& bytes, int encoding, int exponent) {
  switch (encoding) {
    case 0:
      return std::ldexp(bytes.next<std::int8_t>(), exponent);
    case 1:
      return std::ldexp(bytes.next<std::int16_t>(), exponent);
    default:
      return bytes.next<double>();
  }
}

std::int64_t vertices(const Polygon& p) { return static_cast<std::int64_t>(p.size() / 2); }

double area_of(vof_boolean_op op, const Polygon& a, const Polygon& b) {
  double area = 0.0;
  const vof_status status = vof_polygon_boolean_area(op, vertices(a), a.data(), vertices(b), b.data(), &area);
  fuzz::require(status == VOF_SUCCESS, std::string("valid input failed: ") + vof_last_error_message());
  fuzz::require(std::isfinite(area), "an area not finite");
  return area;
}

// The rectangle around both polygons with a margin of their extent on each
// side (clamped to the coordinate range): A n box = A.
Polygon box_around(const Polygon& a, const Polygon& b) {
  double lo[2] = {max_coordinate, max_coordinate}, hi[2] = {-max_coordinate, -max_coordinate};
  for (const Polygon* p : {&a, &b}) {
    for (std::size_t i = 0; i < p->size(); ++i) {
      lo[i % 2] = std::min(lo[i % 2], (*p)[i]);
      hi[i % 2] = std::max(hi[i % 2], (*p)[i]);
    }
  }
  const double margin = std::max({hi[0] - lo[0], hi[1] - lo[1], 1.0});
  const auto clamp = [](double x) { return std::clamp(x, -max_coordinate, max_coordinate); };
  const double x0 = clamp(lo[0] - margin), x1 = clamp(hi[0] + margin);
  const double y0 = clamp(lo[1] - margin), y1 = clamp(hi[1] + margin);
  return {x0, y0, x1, y0, x1, y1, x0, y1};
}

double perimeter(const Polygon& p) {
  double sum = 0.0;
  for (std::size_t i = 0, n = p.size(); i < n; i += 2) sum += std::hypot(p[(i + 2) % n] - p[i], p[(i + 3) % n] - p[i + 1]);
  return sum;
}

// The polygons of A op B through the output buffers, checked against the
// area-only call.
void check_output(vof_boolean_op op, const Polygon& a, const Polygon& b, double area, double tolerance) {
  std::int64_t n_polygons = -1, n_vertices = -1;
  const vof_status query = vof_polygon_boolean(op, vertices(a), a.data(), vertices(b), b.data(), 0, 0, nullptr,
                                               nullptr, &n_polygons, &n_vertices);
  fuzz::require(query == (n_polygons == 0 ? VOF_SUCCESS : VOF_ERROR_BUFFER_TOO_SMALL) && n_polygons >= 0 &&
                    n_vertices >= 3 * n_polygons,
                "the capacity query did not report the sizes");
  std::vector<std::int64_t> offsets(static_cast<std::size_t>(n_polygons + 1));
  std::vector<double> xy(static_cast<std::size_t>(2 * n_vertices));
  std::int64_t polygons = -1, total = -1;
  fuzz::require(vof_polygon_boolean(op, vertices(a), a.data(), vertices(b), b.data(), n_polygons, n_vertices,
                                    offsets.data(), xy.data(), &polygons, &total) == VOF_SUCCESS &&
                    polygons == n_polygons && total == n_vertices,
                "the result does not fit the sizes the query reported");
  fuzz::require(offsets.front() == 0 && offsets.back() == n_vertices, "offsets do not span the vertices");
  double sum = 0.0;
  for (std::int64_t k = 0; k < n_polygons; ++k) {
    const std::int64_t first = offsets[k], n = offsets[k + 1] - first;
    fuzz::require(n >= 3, "an output polygon of fewer than 3 vertices");
    double signed_area = 0.0;
    fuzz::require(vof_polygon_area(n, xy.data() + 2 * first, VOF_AREA_CROSS_PRODUCT, &signed_area) == VOF_SUCCESS,
                  vof_last_error_message());
    sum += signed_area;
  }
  fuzz::require(std::abs(sum - area) <= tolerance, "the output polygons do not sum to vof_polygon_boolean_area");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes bytes(data, size);
  const auto counts = bytes.next<std::uint8_t>();
  const int encoding = bytes.next<std::uint8_t>() % 3;
  const int exponent = bytes.next<std::int8_t>();
  Polygon a(2 * (3 + counts % 8)), b(2 * (3 + counts / 8 % 8));
  bool not_finite = false, out_of_range = false;
  for (Polygon* p : {&a, &b}) {
    for (double& x : *p) {
      x = decode_coordinate(bytes, encoding, exponent);
      not_finite |= !std::isfinite(x);
      const double magnitude = std::abs(x);
      out_of_range |= std::isfinite(x) && (magnitude > max_coordinate || (x != 0.0 && magnitude < min_coordinate));
    }
  }

  if (not_finite || out_of_range) {
    double area = 0.0;
    const vof_status status =
        vof_polygon_boolean_area(VOF_BOOLEAN_INTERSECTION, vertices(a), a.data(), vertices(b), b.data(), &area);
    fuzz::require((status == VOF_ERROR_NOT_FINITE && not_finite) || (status == VOF_ERROR_INVALID_ARGUMENT && out_of_range),
                  std::string("invalid input not refused as documented: ") + vof_status_string(status));
    return 0;
  }

  const Polygon box = box_around(a, b);
  const double area_a = area_of(VOF_BOOLEAN_INTERSECTION, a, box), area_b = area_of(VOF_BOOLEAN_INTERSECTION, b, box);
  const double i = area_of(VOF_BOOLEAN_INTERSECTION, a, b), u = area_of(VOF_BOOLEAN_UNION, a, b);
  const double d_ab = area_of(VOF_BOOLEAN_DIFFERENCE, a, b), d_ba = area_of(VOF_BOOLEAN_DIFFERENCE, b, a);
  double largest = 0.0;
  for (const Polygon* p : {&a, &b}) {
    for (const double x : *p) largest = std::max(largest, std::abs(x));
  }
  const double tolerance = relative_tolerance * (area_a + area_b + largest * (perimeter(a) + perimeter(b))) +
                           1000 * std::numeric_limits<double>::denorm_min();
  for (const double area : {area_a, area_b, i, u, d_ab, d_ba}) fuzz::require(area >= -tolerance, "a negative area");
  fuzz::require(std::abs(i + u - (area_a + area_b)) <= tolerance, "I + U != |A| + |B|");
  fuzz::require(std::abs(i + d_ab - area_a) <= tolerance, "I + D(A, B) != |A|");
  fuzz::require(std::abs(i + d_ba - area_b) <= tolerance, "I + D(B, A) != |B|");
  // The two top bits of byte 0 choose the operation whose polygons are read.
  const int op = counts / 64 % 3;
  const double area_by_op[3] = {i, u, d_ab};  // in vof_boolean_op order
  check_output(static_cast<vof_boolean_op>(op), a, b, area_by_op[op], tolerance);
  return 0;
}
