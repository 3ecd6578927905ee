#include "remap/truncation_volume.hpp"

#include <utility>

#include "geometry/polygon_area.hpp"

namespace vof {
namespace {

// Splits the convex polygon (vertices, n) by the line normal . x = d: the
// part with normal . x - d <= 0 is accumulated into `inside`, the part beyond
// is written to `beyond` (its count returned). Inside moments are summed on
// the fly by Green's theorem.
int split_convex(const Vec2* vertices, int n, Vec2 normal, double d, RegionMoments& inside, Vec2* beyond) {
  double twice_area = 0.0;
  Vec2 six_moment;
  Vec2 first{}, previous{};
  bool started = false;
  auto emit_inside = [&](Vec2 v) {
    if (started) {
      const double c = cross(previous, v);
      twice_area += c;
      six_moment = six_moment + c * (previous + v);
    } else {
      first = v;
      started = true;
    }
    previous = v;
  };
  int n_beyond = 0;
  Vec2 a = vertices[n - 1];
  double s_a = dot(normal, a) - d;
  for (int i = 0; i < n; ++i) {
    const Vec2 b = vertices[i];
    const double s_b = dot(normal, b) - d;
    if ((s_a <= 0.0) != (s_b <= 0.0)) {
      const Vec2 crossing = lerp(a, b, s_a / (s_a - s_b));
      emit_inside(crossing);
      beyond[n_beyond++] = crossing;
    }
    if (s_b <= 0.0) {
      emit_inside(b);
    } else {
      beyond[n_beyond++] = b;
    }
    a = b;
    s_a = s_b;
  }
  if (started) {
    const double c = cross(previous, first);
    twice_area += c;
    six_moment = six_moment + c * (previous + first);
    inside.volume += 0.5 * twice_area;
    inside.first_moment = inside.first_moment + (1.0 / 6.0) * six_moment;
  }
  return n_beyond;
}

}  // namespace

void add_slot_moments(Vec2* polygon, int n, Vec2* spare, Vec2 origin, const MaterialInterfaces& interfaces,
                      std::int64_t element, std::span<RegionMoments> slot_moments) {
  const int cuts = interfaces.cuts(element);
  Vec2* remaining = polygon;
  Vec2* next = spare;
  for (int s = 0; s < cuts && n >= 3; ++s) {
    const Vec2 normal = interfaces.normal(element, s);
    const double d = interfaces.line_constant(element, s) - dot(normal, origin);
    n = split_convex(remaining, n, normal, d, slot_moments[static_cast<std::size_t>(s)], next);
    std::swap(remaining, next);
  }
  if (n < 3) return;
  const PolygonMoments last = polygon_moments(std::span<const Vec2>(remaining, static_cast<std::size_t>(n)));
  RegionMoments& slot = slot_moments[static_cast<std::size_t>(cuts)];
  slot = {slot.volume + last.area, slot.first_moment + last.first_moment};
}

void add_truncation_volumes(const SweptRegion& region, const MaterialInterfaces& interfaces, std::int64_t donor,
                            std::span<RegionMoments> slot_moments, std::span<Vec2> buffer) {
  const int cuts = interfaces.cuts(donor);
  // Two polygons of at most 3 + cuts + 1 vertices: on the stack for up to
  // stack_cuts cuts, else in the caller's buffer.
  constexpr int stack_cuts = 15;
  constexpr std::size_t stack_capacity = 4 + stack_cuts;
  Vec2 stack[2 * stack_capacity];
  const bool on_stack = cuts <= stack_cuts;
  Vec2* const storage = on_stack ? stack : buffer.data();
  const std::size_t capacity = on_stack ? stack_capacity : buffer.size() / 2;
  for (int i = 0; i < region.n_triangles; ++i) {
    const Vec2* triangle = region.triangles[i];
    Vec2* remaining = storage;
    Vec2* next = storage + capacity;
    int n = 3;
    for (int k = 0; k < 3; ++k) remaining[k] = triangle[k];
    for (int s = 0; s < cuts && n >= 3; ++s) {
      const Vec2 normal = interfaces.normal(donor, s);
      const double d = interfaces.line_constant(donor, s) - dot(normal, region.origin);
      n = split_convex(remaining, n, normal, d, slot_moments[static_cast<std::size_t>(s)], next);
      std::swap(remaining, next);
    }
  }
}

}  // namespace vof
