// Independent, adversarial verification of the propagation and conservative
// remap of Sect. 5.4 (eq. (73), Alg. 6) through the C API only:
//  - an oracle for the material transport volumes: every swept region
//    (split into its two lobes where the edge turns) intersected, by the
//    general polygon Boolean operation, with the donor's material regions
//    (the half-planes of its nested-dissection cuts, extended to a large
//    box), then eq. (73);
//  - conservation and bounds over many back-and-forth relocations near the
//    CFL limit, 3 and 4 materials, Youngs and LVIRA, triangles, perturbed
//    quadrilaterals and the non-convex mixed mesh;
//  - index base 1 against base 0, partitioned against unpartitioned;
//  - the second-order field remap (no new extrema, exact for linear fields
//    under translation) and the nodal momentum remap (conservation with
//    densities differing by 1e3, void regions).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "vof/vof.h"

namespace {

using Poly = std::vector<std::array<double, 2>>;

// ---------------------------------------------------------------- handles

struct Mesh {
  vof_mesh* m = nullptr;
  Mesh() = default;
  Mesh(const Mesh&) = delete;
  Mesh& operator=(const Mesh&) = delete;
  Mesh(Mesh&& o) noexcept : m(o.m) { o.m = nullptr; }
  ~Mesh() { vof_mesh_destroy(&m); }
};

struct Transport {
  vof_transport* t = nullptr;
  Transport() = default;
  Transport(const Transport&) = delete;
  Transport& operator=(const Transport&) = delete;
  ~Transport() { vof_transport_destroy(&t); }
};

// ---------------------------------------------------------------- meshes

/// Mesh arrays with 0-based connectivity; owned elements come first.
struct Arrays {
  std::vector<double> xy;
  std::vector<std::int64_t> offsets{0};
  std::vector<std::int64_t> nodes;
  std::int64_t n_owned = -1;  // -1: all

  std::int64_t n_nodes() const { return static_cast<std::int64_t>(xy.size() / 2); }
  std::int64_t n_elements() const { return static_cast<std::int64_t>(offsets.size()) - 1; }
  void add(std::initializer_list<std::int64_t> element) {
    for (std::int64_t x : element) nodes.push_back(x);
    offsets.push_back(static_cast<std::int64_t>(nodes.size()));
  }
  Poly polygon(std::int64_t e, const std::vector<double>& at) const {
    Poly p;
    for (auto k = offsets[static_cast<std::size_t>(e)]; k < offsets[static_cast<std::size_t>(e) + 1]; ++k) {
      const auto x = static_cast<std::size_t>(nodes[static_cast<std::size_t>(k)]);
      p.push_back({at[2 * x], at[2 * x + 1]});
    }
    return p;
  }
};

Mesh create(const Arrays& a, int base = 0) {
  std::vector<std::int64_t> off = a.offsets, nod = a.nodes;
  for (auto& x : off) x += base;
  for (auto& x : nod) x += base;
  Mesh mesh;
  const std::int64_t owned = a.n_owned < 0 ? a.n_elements() : a.n_owned;
  EXPECT_EQ(vof_mesh_create(a.n_nodes(), a.xy.data(), a.n_elements(), owned, off.data(), nod.data(), base, &mesh.m),
            VOF_SUCCESS)
      << vof_last_error_message();
  return mesh;
}

Mesh moved(const Mesh& mesh, const std::vector<double>& xy) {
  Mesh out;
  EXPECT_EQ(vof_mesh_create_moved(mesh.m, xy.data(), &out.m), VOF_SUCCESS) << vof_last_error_message();
  return out;
}

/// nx x ny squares of size h, interior nodes moved by up to `jitter` h per
/// component; split into triangles (alternating diagonals) if `triangles`.
Arrays grid(int nx, int ny, double h, double jitter, bool triangles, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-jitter * h, jitter * h);
  Arrays a;
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      const bool interior = i > 0 && j > 0 && i < nx && j < ny;
      a.xy.push_back(i * h + (interior ? u(rng) : 0.0));
      a.xy.push_back(j * h + (interior ? u(rng) : 0.0));
    }
  }
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const std::int64_t n0 = i + (nx + 1) * j, n1 = n0 + 1, n2 = n0 + nx + 2, n3 = n0 + nx + 1;
      if (!triangles) {
        a.add({n0, n1, n2, n3});
      } else if ((i + j) % 2 == 0) {
        a.add({n0, n1, n2});
        a.add({n0, n2, n3});
      } else {
        a.add({n0, n1, n3});
        a.add({n1, n2, n3});
      }
    }
  }
  return a;
}

/// data/meshes/mixed_tri_quad_pentagon.mesh (format: data/meshes/README.md).
Arrays read_mesh_file(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  Arrays a;
  std::string line, word;
  std::int64_t remaining_nodes = 0, remaining_elements = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    if (remaining_nodes > 0) {
      double x, y;
      s >> x >> y;
      a.xy.push_back(x), a.xy.push_back(y);
      --remaining_nodes;
    } else if (remaining_elements > 0) {
      int n;
      s >> n;
      for (int i = 0; i < n; ++i) {
        std::int64_t x;
        s >> x;
        a.nodes.push_back(x);
      }
      a.offsets.push_back(static_cast<std::int64_t>(a.nodes.size()));
      --remaining_elements;
    } else {
      s >> word;
      if (word == "nodes") s >> remaining_nodes;
      if (word == "elements") s >> remaining_elements;
    }
  }
  return a;
}

std::vector<double> volumes(const Mesh& mesh) {
  std::int64_t n_el = 0;
  vof_mesh_sizes(mesh.m, nullptr, &n_el, nullptr, nullptr, nullptr);
  std::vector<double> v(static_cast<std::size_t>(n_el));
  EXPECT_EQ(vof_mesh_element_volumes(mesh.m, v.data()), VOF_SUCCESS);
  return v;
}

std::vector<int> boundary_node_flags(const Mesh& mesh, const Arrays& a) {
  std::int64_t n_b = 0;
  vof_mesh_sizes(mesh.m, nullptr, nullptr, nullptr, nullptr, &n_b);
  std::vector<std::int64_t> el(static_cast<std::size_t>(n_b));
  std::vector<std::int32_t> loc(static_cast<std::size_t>(n_b));
  EXPECT_EQ(vof_mesh_boundary_edges(mesh.m, el.data(), loc.data()), VOF_SUCCESS);
  std::vector<int> flag(static_cast<std::size_t>(a.n_nodes()), 0);
  for (std::size_t g = 0; g < el.size(); ++g) {
    const auto b = a.offsets[static_cast<std::size_t>(el[g])];
    const auto n = a.offsets[static_cast<std::size_t>(el[g]) + 1] - b;
    flag[static_cast<std::size_t>(a.nodes[static_cast<std::size_t>(b + loc[g])])] = 1;
    flag[static_cast<std::size_t>(a.nodes[static_cast<std::size_t>(b + (loc[g] + 1) % n)])] = 1;
  }
  return flag;
}

// ---------------------------------------------------------------- geometry

double signed_area(const Poly& p) {
  double s = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % p.size()];
    s += a[0] * b[1] - a[1] * b[0];
  }
  return 0.5 * s;
}

/// Sutherland-Hodgman: convex ∩ {n . x <= d}.
Poly clip(const Poly& convex, const double n[2], double d) {
  Poly out;
  for (std::size_t i = 0; i < convex.size(); ++i) {
    const auto& a = convex[i];
    const auto& b = convex[(i + 1) % convex.size()];
    const double sa = n[0] * a[0] + n[1] * a[1] - d, sb = n[0] * b[0] + n[1] * b[1] - d;
    if (sa <= 0.0) out.push_back(a);
    if ((sa <= 0.0) != (sb <= 0.0)) {
      const double t = sa / (sa - sb);
      out.push_back({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])});
    }
  }
  return out.size() >= 3 ? out : Poly{};
}

std::vector<double> flat(const Poly& p) {
  std::vector<double> xy;
  for (const auto& v : p) xy.push_back(v[0]), xy.push_back(v[1]);
  return xy;
}

/// |a ∩ b| by vof_polygon_boolean_area (a without repeated vertices).
double intersection_area(Poly a, const Poly& b) {
  a.erase(std::unique(a.begin(), a.end()), a.end());
  while (a.size() > 1 && a.front() == a.back()) a.pop_back();
  if (a.size() < 3 || b.size() < 3) return 0.0;
  const std::vector<double> xa = flat(a), xb = flat(b);
  double area = 0.0;
  EXPECT_EQ(vof_polygon_boolean_area(VOF_BOOLEAN_INTERSECTION, static_cast<std::int64_t>(a.size()), xa.data(),
                                     static_cast<std::int64_t>(b.size()), xb.data(), &area),
            VOF_SUCCESS)
      << vof_last_error_message();
  return area;
}

int orient(const std::array<double, 2>& a, const std::array<double, 2>& b, const std::array<double, 2>& c) {
  std::int32_t o = 0;
  vof_orient2d(a.data(), b.data(), c.data(), &o);
  return o;
}

/// The shape class of a swept quadrilateral (a-, b-, b+, a+).
enum Shape { kDegenerate, kConvex, kNonConvex, kBowTie, kShapes };

// ---------------------------------------------------------------- oracle

struct Oracle {
  std::vector<double> fractions_after;  ///< n_el * n_mat, by eq. (73)
  bool overdrawn = false;  ///< a material leaves a donor beyond what it has (the limiter would act)
  bool out_of_range = false;  ///< some f+ outside [0, 1] (the repair would act)
  int shapes[kShapes] = {};
};

/// Material transport by intersection of every transported region with the
/// material regions of every element of x- (element ∩ slot, the slot being
/// box ∩ H_s ∩ ¬H_0 ... ∩ ¬H_{s-1}: corner transport), then eq. (73). The
/// regions of these trials stay inside the domain (no ghost).
Oracle oracle(const Arrays& a, const Mesh& before, const std::vector<double>& x1, int n_mat,
              const std::vector<double>& f, vof_interface_method method) {
  const auto n_el = static_cast<std::size_t>(a.n_elements());
  const auto nm = static_cast<std::size_t>(n_mat);
  const std::vector<double>& x0 = a.xy;
  std::vector<std::int32_t> n_cuts(n_el), cut_mat(n_el * nm);
  std::vector<double> normals(2 * n_el * (nm - 1)), d(n_el * (nm - 1));
  EXPECT_EQ(vof_reconstruct_materials(before.m, n_mat, f.data(), method, nullptr, n_cuts.data(), cut_mat.data(),
                                      normals.data(), d.data()),
            VOF_SUCCESS)
      << vof_last_error_message();
  std::vector<std::int64_t> adj(a.nodes.size());
  EXPECT_EQ(vof_mesh_edge_neighbours(before.m, adj.data()), VOF_SUCCESS);
  double lo = 1e300, hi = -1e300;
  for (std::size_t i = 0; i < x0.size(); ++i) lo = std::min({lo, x0[i], x1[i]}), hi = std::max({hi, x0[i], x1[i]});
  const double w = hi - lo + 1.0;
  const Poly box{{lo - w, lo - w}, {hi + w, lo - w}, {hi + w, hi + w}, {lo - w, hi + w}};
  const auto slots = [&](std::size_t e) {
    std::vector<Poly> r;
    Poly outside = box;
    for (int s = 0; s < n_cuts[e]; ++s) {
      const double* n = &normals[2 * (e * (nm - 1) + static_cast<std::size_t>(s))];
      const double c = d[e * (nm - 1) + static_cast<std::size_t>(s)];
      r.push_back(clip(outside, n, c));
      const double m[2] = {-n[0], -n[1]};
      outside = clip(outside, m, -c);
    }
    r.push_back(outside);
    return r;
  };
  std::vector<double> vol(n_el * nm), leaving(n_el * nm, 0.0);
  const std::vector<double> v0 = [&] {
    std::vector<double> v(n_el);
    for (std::size_t e = 0; e < n_el; ++e) v[e] = signed_area(a.polygon(static_cast<std::int64_t>(e), x0));
    return v;
  }();
  for (std::size_t i = 0; i < vol.size(); ++i) vol[i] = f[i] * v0[i / nm];
  std::vector<double> available = vol;
  Oracle out;
  // convex ∩ convex (both counter-clockwise), by the edges of the second.
  const auto clip_by_convex = [](Poly p, const Poly& by) {
    for (std::size_t i = 0; i < by.size() && p.size() >= 3; ++i) {
      const auto& q0 = by[i];
      const auto& q1 = by[(i + 1) % by.size()];
      const double n[2] = {q1[1] - q0[1], q0[0] - q1[0]};
      p = clip(p, n, n[0] * q0[0] + n[1] * q0[1]);
    }
    return p;
  };
  // The region (signed triangles) moves from donor to receiver the part of
  // it in each material region of every element of x- (element ∩ slot).
  const auto move = [&](const std::vector<Poly>& triangles, std::size_t e, std::int64_t nb) {
    double area = 0.0;
    for (const Poly& t : triangles) area += signed_area(t);
    if (area == 0.0) return;
    const auto self = static_cast<std::int64_t>(e);
    const std::int64_t donor = area > 0.0 ? self : (nb >= 0 ? nb : self);
    const std::int64_t receiver = area > 0.0 ? nb : static_cast<std::int64_t>(e);
    const auto du = static_cast<std::size_t>(donor);
    for (std::size_t c = 0; c < n_el; ++c) {
      const Poly element = a.polygon(static_cast<std::int64_t>(c), x0);
      const std::vector<Poly> r = slots(c);
      for (std::size_t s = 0; s < r.size(); ++s) {
        if (r[s].size() < 3) continue;
        const auto k = static_cast<std::size_t>(cut_mat[c * nm + s]);
        double moved_volume = 0.0;
        for (const Poly& t : triangles) {
          const double t_area = signed_area(t);
          if (t_area == 0.0) continue;
          Poly ccw = t;
          if (t_area < 0.0) std::reverse(ccw.begin(), ccw.end());
          moved_volume += std::copysign(intersection_area(clip_by_convex(ccw, r[s]), element), t_area);
        }
        moved_volume *= area > 0.0 ? 1.0 : -1.0;  // oriented as leaving the donor
        if (area > 0.0 || nb >= 0) vol[du * nm + k] -= moved_volume, leaving[du * nm + k] += moved_volume;
        if (receiver >= 0) {
          vol[static_cast<std::size_t>(receiver) * nm + k] += moved_volume;
          available[static_cast<std::size_t>(receiver) * nm + k] += moved_volume;
        }
      }
    }
  };
  for (std::size_t e = 0; e < n_el; ++e) {
    const auto b = static_cast<std::size_t>(a.offsets[e]);
    const auto n = static_cast<std::size_t>(a.offsets[e + 1]) - b;
    for (std::size_t I = 0; I < n; ++I) {
      const std::int64_t nb = adj[b + I];
      if (nb == VOF_HALO_FRONTIER || (nb >= 0 && static_cast<std::size_t>(nb) < e)) continue;
      const auto ia = static_cast<std::size_t>(a.nodes[b + I]), ib = static_cast<std::size_t>(a.nodes[b + (I + 1) % n]);
      const std::array<double, 2> am{x0[2 * ia], x0[2 * ia + 1]}, bm{x0[2 * ib], x0[2 * ib + 1]};
      const std::array<double, 2> ap{x1[2 * ia], x1[2 * ia + 1]}, bp{x1[2 * ib], x1[2 * ib + 1]};
      if (am == ap && bm == bp) continue;
      const Poly quad{am, bm, bp, ap};
      const bool cross = am != ap && bm != bp && orient(am, bm, ap) * orient(am, bm, bp) < 0 &&
                         orient(ap, bp, am) * orient(ap, bp, bm) < 0;
      if (cross) {
        ++out.shapes[kBowTie];
        // p on both edges: am + t (bm - am) = ap + u (bp - ap).
        const double dx = bm[0] - am[0], dy = bm[1] - am[1], ex = bp[0] - ap[0], ey = bp[1] - ap[1];
        const double t = ((ap[0] - am[0]) * ey - (ap[1] - am[1]) * ex) / (dx * ey - dy * ex);
        const std::array<double, 2> p{am[0] + t * dx, am[1] + t * dy};
        move({{am, p, ap}}, e, nb);
        move({{p, bm, bp}}, e, nb);
        continue;
      }
      if (am == ap || bm == bp) {
        ++out.shapes[kDegenerate];
      } else {
        int turns = 0;
        for (std::size_t i = 0; i < 4; ++i) turns += orient(quad[i], quad[(i + 1) % 4], quad[(i + 2) % 4]);
        ++out.shapes[std::abs(turns) == 4 ? kConvex : kNonConvex];
      }
      move({{am, bm, bp}, {am, bp, ap}}, e, nb);
    }
  }
  out.fractions_after.resize(vol.size());
  for (std::size_t e = 0; e < n_el; ++e) {
    const double v1 = signed_area(a.polygon(static_cast<std::int64_t>(e), x1));
    for (std::size_t k = 0; k < nm; ++k) {
      const double fk = vol[e * nm + k] / v1;
      out.fractions_after[e * nm + k] = fk;
      if (fk < -1e-13 || fk > 1.0 + 1e-13) out.out_of_range = true;
      if (leaving[e * nm + k] > available[e * nm + k] + 1e-14 * v0[e]) out.overdrawn = true;
    }
  }
  return out;
}

// ---------------------------------------------------------------- fractions

std::vector<double> two_materials(const std::vector<double>& f0) {
  std::vector<double> f;
  for (double x : f0) f.push_back(x), f.push_back(1.0 - x);
  return f;
}


/// Random mixtures: a random subset of the materials, random shares.
std::vector<double> random_fractions(std::size_t n_el, int n_mat, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> f(n_el * static_cast<std::size_t>(n_mat));
  for (std::size_t e = 0; e < n_el; ++e) {
    double sum = 0.0;
    for (int k = 0; k < n_mat; ++k) {
      const double x = u(rng) < 0.4 ? 0.0 : u(rng);
      f[e * static_cast<std::size_t>(n_mat) + static_cast<std::size_t>(k)] = x, sum += x;
    }
    if (sum == 0.0) f[e * static_cast<std::size_t>(n_mat)] = sum = 1.0;
    for (int k = 0; k < n_mat; ++k) f[e * static_cast<std::size_t>(n_mat) + static_cast<std::size_t>(k)] /= sum;
  }
  return f;
}

/// Exact fractions of a disk (material 0) over a partition of the rest by
/// the lines x = cx (materials 1, 2) and, for 4 materials, y = cy (the
/// upper half of x > cx is material 3). Elements are clipped exactly.
std::vector<double> disk_and_quadrants(const Arrays& a, int n_mat, double cx, double cy, const double centre[2],
                                       double radius) {
  const auto n_el = static_cast<std::size_t>(a.n_elements());
  const auto nm = static_cast<std::size_t>(n_mat);
  std::vector<double> f(n_el * nm, 0.0);
  const auto pieces = [](const std::vector<double>& xy, double nx, double ny, double d) {
    std::vector<std::int64_t> off(33);
    std::vector<double> out(400);
    std::int64_t np = 0, nv = 0;
    const double n[2] = {nx, ny};
    EXPECT_EQ(vof_clip_halfplane(static_cast<std::int64_t>(xy.size() / 2), xy.data(), n, d, 32, 200, off.data(),
                                 out.data(), &np, &nv),
              VOF_SUCCESS);
    std::vector<std::vector<double>> r;
    for (std::int64_t p = 0; p < np; ++p) {
      const auto q = static_cast<std::size_t>(p);
      r.emplace_back(out.begin() + 2 * off[q], out.begin() + 2 * off[q + 1]);
    }
    return r;
  };
  const auto area_minus_disk = [&](const std::vector<double>& xy) {
    double disk = 0.0;
    vof_polygon_disk_area(static_cast<std::int64_t>(xy.size() / 2), xy.data(), centre, radius, &disk);
    return signed_area([&] {
      Poly p;
      for (std::size_t i = 0; i < xy.size(); i += 2) p.push_back({xy[i], xy[i + 1]});
      return p;
    }()) - disk;
  };
  for (std::size_t e = 0; e < n_el; ++e) {
    const std::vector<double> xy = flat(a.polygon(static_cast<std::int64_t>(e), a.xy));
    const double v = area_minus_disk(xy) + [&] {
      double disk = 0.0;
      vof_polygon_disk_area(static_cast<std::int64_t>(xy.size() / 2), xy.data(), centre, radius, &disk);
      f[e * nm] = disk;
      return disk;
    }();
    for (const auto& left : pieces(xy, 1.0, 0.0, cx)) f[e * nm + 1] += area_minus_disk(left);
    for (const auto& right : pieces(xy, -1.0, 0.0, -cx)) {
      if (n_mat == 3) {
        f[e * nm + 2] += area_minus_disk(right);
      } else {
        for (const auto& low : pieces(right, 0.0, 1.0, cy)) f[e * nm + 2] += area_minus_disk(low);
        for (const auto& up : pieces(right, 0.0, -1.0, -cy)) f[e * nm + 3] += area_minus_disk(up);
      }
    }
    double sum = 0.0;
    for (std::size_t k = 0; k < nm; ++k) f[e * nm + k] = std::clamp(f[e * nm + k] / v, 0.0, 1.0), sum += f[e * nm + k];
    for (std::size_t k = 0; k < nm; ++k) f[e * nm + k] /= sum;
  }
  return f;
}

std::vector<double> transport_materials(vof_transport* t, int n_mat, const std::vector<double>& f,
                                        vof_interface_method method, double* repaired,
                                        const std::int32_t* order = nullptr) {
  std::vector<double> out(f.size());
  EXPECT_EQ(vof_transport_materials(t, n_mat, f.data(), method, order, out.data(), repaired), VOF_SUCCESS)
      << vof_last_error_message();
  return out;
}

double max_courant(const vof_transport* t, std::size_t n_el) {
  std::vector<double> co(n_el);
  EXPECT_EQ(vof_transport_volumes(t, nullptr, nullptr, co.data()), VOF_SUCCESS);
  return *std::max_element(co.begin(), co.end());
}

// ====================================================================== oracle

// Random interior-node moves of a perturbed 3x3 mesh (every shape class of
// swept region), and single-edge moves of a 2-element mesh (nodes sliding
// along the boundary: trapezoids, triangles, turning edges), random
// interfaces: f+ equals the oracle's eq. (73) wherever neither the limiter
// nor the repair has to act (checked on the oracle's own figures).
TEST(RemapAdversarial, MaterialTransportMatchesBooleanOracle) {
  std::mt19937_64 rng(20261214);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int shapes[kShapes] = {};
  int compared = 0, skipped = 0;
  double worst = 0.0;
  for (int trial = 0; trial < 600; ++trial) {
    const bool two = trial % 4 == 0, mixed = trial % 4 == 1;
    Arrays a;
    if (two) {
      a.xy = {0, 0, 1, 0, 2, 0, 0, 1, 1, 1, 2, 1};
      a.add({0, 1, 4, 3});
      a.add({1, 2, 5, 4});
    } else if (mixed) {
      a = read_mesh_file(std::string(VOF_TEST_DATA_DIR) + "/meshes/mixed_tri_quad_pentagon.mesh");
    } else {
      a = grid(3, 3, 1.0, 0.15, trial % 3 == 0, rng);
    }
    const int n_mat = 2 + trial % 3;
    const auto method = trial % 2 == 0 ? VOF_INTERFACE_YOUNGS : VOF_INTERFACE_LVIRA;
    const std::vector<double> f = random_fractions(static_cast<std::size_t>(a.n_elements()), n_mat, rng);
    std::vector<double> x1 = a.xy;
    if (two) {
      const int mode = trial % 16;  // at rest / same way / turning
      x1[2] += mode < 4 ? 0.0 : 0.4 * u(rng);
      x1[8] += 0.4 * u(rng);
      if (mode >= 8) x1[8] = -std::copysign(std::abs(x1[8]), x1[2]);
    } else if (mixed) {
      Mesh probe = create(a);
      const std::vector<int> boundary = boundary_node_flags(probe, a);
      for (std::size_t x = 0; x < boundary.size(); ++x) {
        if (boundary[x] || u(rng) < -0.3) continue;
        x1[2 * x] += 0.25 * u(rng);
        x1[2 * x + 1] += 0.25 * u(rng);
      }
    } else {
      const double amp = trial % 5 == 0 ? 0.35 : 0.2;
      for (const std::size_t x : {5u, 6u, 9u, 10u}) {
        if (u(rng) < -0.6) continue;  // some nodes at rest
        x1[2 * x] += amp * u(rng);
        x1[2 * x + 1] += amp * u(rng);
      }
    }
    Mesh before = create(a);
    Mesh after;
    if (vof_mesh_create_moved(before.m, x1.data(), &after.m) != VOF_SUCCESS) continue;  // inverted
    Transport t;
    if (vof_transport_create(before.m, after.m, 1.0, &t.t) != VOF_SUCCESS) continue;
    const Oracle o = oracle(a, before, x1, n_mat, f, method);
    for (int s = 0; s < kShapes; ++s) shapes[s] += o.shapes[s];
    double repaired = -1.0;
    const std::vector<double> f1 = transport_materials(t.t, n_mat, f, method, &repaired);
    if (o.overdrawn || o.out_of_range) {
      ++skipped;
      continue;
    }
    ++compared;
    EXPECT_LE(repaired, 1e-14) << "trial " << trial;  // round-off only
    for (std::size_t i = 0; i < f1.size(); ++i) {
      worst = std::max(worst, std::abs(f1[i] - o.fractions_after[i]));
      ASSERT_NEAR(f1[i], o.fractions_after[i], 1e-12) << "trial " << trial << " entry " << i;
    }
  }
  std::printf("[oracle] compared %d skipped %d worst |df| %.3g shapes: degenerate %d convex %d non-convex %d "
              "turning %d\n",
              compared, skipped, worst, shapes[kDegenerate], shapes[kConvex], shapes[kNonConvex], shapes[kBowTie]);
  EXPECT_GT(compared, 300);
  for (int s = 0; s < kShapes; ++s) EXPECT_GT(shapes[s], 20) << "shape class " << s;
}

// A swept region whose displacement segments cross (the edge a -> b moved
// to b+ left of a+, its swept quadrilateral (a-, b-, b+, a+) a bow tie
// traversed by the displacements) is rejected by the CFL check: a unit
// square turned by half a turn, simple and counter-clockwise before and
// after (every edge's two displacements cross at the centre).
TEST(RemapAdversarial, CrossingDisplacementsAreCflViolation) {
  Arrays a;
  a.xy = {0, 0, 1, 0, 1, 1, 0, 1};
  a.add({0, 1, 2, 3});
  Mesh before = create(a);
  const std::vector<double> x1 = {1, 1, 0, 1, 0, 0, 1, 0};
  Mesh after;
  const vof_status moved_status = vof_mesh_create_moved(before.m, x1.data(), &after.m);
  ASSERT_EQ(moved_status, VOF_SUCCESS) << vof_last_error_message();
  Transport t;
  EXPECT_EQ(vof_transport_create(before.m, after.m, 1.0, &t.t), VOF_ERROR_CFL_VIOLATION);
  EXPECT_NE(std::string(vof_last_error_message()).find("cross"), std::string::npos) << vof_last_error_message();
  EXPECT_EQ(t.t, nullptr);
}

// ====================================================== conservation, bounds

struct RelocationFigures {
  double conservation = 0.0;  ///< max over steps and materials |M_k - M_k^0| / V_total
  double repaired = 0.0;      ///< max per step repaired volume / V_total
  double f_min = 1.0, f_max = 0.0, sum_error = 0.0;
  double courant = 0.0;
  int steps = 0;
};

/// 100 steps x0 -> x_i -> x0 -> x_{i+1} ... with random interior
/// relocations scaled so that the larger Courant number of the pair is
/// `courant` (both steps checked against `cfl`).
void relocate(const Arrays& a, int n_mat, vof_interface_method method, std::vector<double> f, double courant,
              double cfl, std::uint64_t seed, RelocationFigures& fig) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Mesh m0 = create(a);
  const std::vector<int> boundary = boundary_node_flags(m0, a);
  const std::vector<double> v0 = volumes(m0);
  const auto n_el = v0.size(), nm = static_cast<std::size_t>(n_mat);
  double total = 0.0;
  for (double v : v0) total += v;
  const auto material_volumes = [&](const std::vector<double>& fr, const std::vector<double>& v) {
    std::vector<double> mv(nm, 0.0);
    for (std::size_t e = 0; e < n_el; ++e) {
      for (std::size_t k = 0; k < nm; ++k) mv[k] += fr[e * nm + k] * v[e];
    }
    return mv;
  };
  const std::vector<double> m_initial = material_volumes(f, v0);
  for (int pair = 0; pair < 50; ++pair) {
    std::vector<double> dir(a.xy.size(), 0.0);
    for (std::size_t x = 0; x < boundary.size(); ++x) {
      if (boundary[x]) continue;
      dir[2 * x] = u(rng), dir[2 * x + 1] = u(rng);
    }
    // Courant numbers are nearly linear in the amplitude: probe, scale, and
    // shrink until both directions pass.
    const auto at = [&](double s) {
      std::vector<double> x1 = a.xy;
      for (std::size_t i = 0; i < x1.size(); ++i) x1[i] += s * dir[i];
      return x1;
    };
    double s = 1e-3;
    {
      Mesh m1 = moved(m0, at(s));
      Transport t;
      ASSERT_EQ(vof_transport_create(m0.m, m1.m, 1.0, &t.t), VOF_SUCCESS) << vof_last_error_message();
      s *= courant / max_courant(t.t, n_el);
    }
    std::vector<double> x1;
    for (int attempt = 0;; ++attempt, s *= 0.95) {
      ASSERT_LT(attempt, 60);
      x1 = at(s);
      Mesh m1;
      if (vof_mesh_create_moved(m0.m, x1.data(), &m1.m) != VOF_SUCCESS) continue;
      Transport go, back;
      if (vof_transport_create(m0.m, m1.m, courant, &go.t) != VOF_SUCCESS) continue;
      if (vof_transport_create(m1.m, m0.m, courant, &back.t) != VOF_SUCCESS) continue;
      fig.courant = std::max({fig.courant, max_courant(go.t, n_el), max_courant(back.t, n_el)});
      break;
    }
    Mesh m1 = moved(m0, x1);
    const std::vector<double> v1 = volumes(m1);
    for (int leg = 0; leg < 2; ++leg) {
      const Mesh& from = leg == 0 ? m0 : m1;
      const Mesh& to = leg == 0 ? m1 : m0;
      Transport t;
      ASSERT_EQ(vof_transport_create(from.m, to.m, cfl, &t.t), VOF_SUCCESS) << vof_last_error_message();
      double repaired = -1.0;
      f = transport_materials(t.t, n_mat, f, method, &repaired);
      std::vector<double> boundary_exchange(nm, 1.0);
      ASSERT_EQ(vof_transport_boundary_volumes(t.t, boundary_exchange.data()), VOF_SUCCESS);
      for (double b : boundary_exchange) EXPECT_EQ(b, 0.0);
      ++fig.steps;
      fig.repaired = std::max(fig.repaired, repaired / total);
      const std::vector<double> mv = material_volumes(f, leg == 0 ? v1 : v0);
      for (std::size_t k = 0; k < nm; ++k) {
        fig.conservation = std::max(fig.conservation, std::abs(mv[k] - m_initial[k]) / total);
      }
      for (std::size_t e = 0; e < n_el; ++e) {
        double sum = 0.0;
        for (std::size_t k = 0; k < nm; ++k) {
          const double fk = f[e * nm + k];
          EXPECT_TRUE(std::isfinite(fk));
          fig.f_min = std::min(fig.f_min, fk), fig.f_max = std::max(fig.f_max, fk), sum += fk;
        }
        fig.sum_error = std::max(fig.sum_error, std::abs(sum - 1.0));
      }
    }
  }
}

struct RelocationCase {
  const char* name;
  int mesh;  // 0 triangles, 1 perturbed quads, 2 mixed mesh
  int n_mat;
  vof_interface_method method;
  bool random_mixture;
};

Arrays case_mesh(int kind, std::mt19937_64& rng) {
  if (kind == 2) return read_mesh_file(std::string(VOF_TEST_DATA_DIR) + "/meshes/mixed_tri_quad_pentagon.mesh");
  return grid(10, 10, 0.1, 0.25, kind == 0, rng);
}

class RelocationTest : public ::testing::TestWithParam<RelocationCase> {};

TEST_P(RelocationTest, ConservesAndBoundsOverBackAndForthRelocations) {
  const RelocationCase c = GetParam();
  std::mt19937_64 rng(77 + static_cast<std::uint64_t>(c.mesh));
  const Arrays a = case_mesh(c.mesh, rng);
  const double scale = c.mesh == 2 ? 6.0 : 1.0;
  const double centre[2] = {0.37 * scale, 0.41 * scale * (c.mesh == 2 ? 0.5 : 1.0)};
  const std::vector<double> f = c.random_mixture
                                    ? random_fractions(static_cast<std::size_t>(a.n_elements()), c.n_mat, rng)
                                    : disk_and_quadrants(a, c.n_mat, 0.55 * scale, 0.5 * (c.mesh == 2 ? 3.0 : 1.0),
                                                         centre, 0.23 * (c.mesh == 2 ? 3.0 : 1.0));
  for (const double target : {0.85, 0.5}) {
    RelocationFigures fig;
    relocate(a, c.n_mat, c.method, f, target, 0.9, 99, fig);
    std::printf("[relocate] %-28s Co<=%.2f (max %.3f) steps %d conservation %.3g repaired/V %.3g f in [%.3g, "
                "1%+.3g] |sum f - 1| %.3g\n",
                c.name, target, fig.courant, fig.steps, fig.conservation, fig.repaired, fig.f_min, fig.f_max - 1.0,
                fig.sum_error);
    EXPECT_EQ(fig.steps, 100);
    EXPECT_LE(fig.conservation, 1e-12);
    EXPECT_GE(fig.f_min, 0.0);
    EXPECT_LE(fig.f_max, 1.0);
    EXPECT_LE(fig.sum_error, 1e-13);
    if (target <= 0.5 && !c.random_mixture) {
      EXPECT_LE(fig.repaired, 1e-10) << c.name;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    RemapAdversarial, RelocationTest,
    ::testing::Values(RelocationCase{"triangles 3 Youngs", 0, 3, VOF_INTERFACE_YOUNGS, false},
                      RelocationCase{"triangles 4 LVIRA", 0, 4, VOF_INTERFACE_LVIRA, false},
                      RelocationCase{"quads 3 LVIRA", 1, 3, VOF_INTERFACE_LVIRA, false},
                      RelocationCase{"quads 4 Youngs", 1, 4, VOF_INTERFACE_YOUNGS, false},
                      RelocationCase{"mixed 3 Youngs", 2, 3, VOF_INTERFACE_YOUNGS, false},
                      RelocationCase{"mixed 4 LVIRA", 2, 4, VOF_INTERFACE_LVIRA, false},
                      RelocationCase{"quads 4 LVIRA random mix", 1, 4, VOF_INTERFACE_LVIRA, true},
                      RelocationCase{"triangles 3 Youngs random", 0, 3, VOF_INTERFACE_YOUNGS, true},
                      RelocationCase{"mixed 4 Youngs random mix", 2, 4, VOF_INTERFACE_YOUNGS, true}),
    [](const auto& info) { return "case" + std::to_string(info.index); });

// The whole mesh translated (boundary edges sweep volume in and out): per
// material, the change of the total volume equals the boundary exchange
// reported by vof_transport_boundary_volumes.
TEST(RemapAdversarial, BoundaryExchangeAccountsForTheChangeOfMaterialVolumes) {
  std::mt19937_64 rng(31);
  for (int kind = 0; kind < 3; ++kind) {
    const Arrays a = kind == 2 ? read_mesh_file(std::string(VOF_TEST_DATA_DIR) + "/meshes/mixed_tri_quad_pentagon.mesh")
                               : grid(7, 6, 0.15, 0.2, kind == 0, rng);
    const double step = kind == 2 ? 0.1 : 0.012;
    const int n_mat = 4;
    const auto n_el = static_cast<std::size_t>(a.n_elements());
    const std::vector<double> f = random_fractions(n_el, n_mat, rng);
    Mesh m0 = create(a);
    std::vector<double> x1 = a.xy;
    for (std::size_t i = 0; i < x1.size(); i += 2) x1[i] += step, x1[i + 1] -= 0.7 * step;
    Mesh m1 = moved(m0, x1);
    Transport t;
    ASSERT_EQ(vof_transport_create(m0.m, m1.m, 0.9, &t.t), VOF_SUCCESS) << vof_last_error_message();
    double repaired = 0.0;
    const std::vector<double> f1 = transport_materials(t.t, n_mat, f, VOF_INTERFACE_LVIRA, &repaired);
    std::vector<double> exchange(static_cast<std::size_t>(n_mat));
    ASSERT_EQ(vof_transport_boundary_volumes(t.t, exchange.data()), VOF_SUCCESS);
    const std::vector<double> v0 = volumes(m0), v1 = volumes(m1);
    double total = 0.0, worst = 0.0, moved_volume = 0.0;
    for (double v : v0) total += v;
    for (std::size_t k = 0; k < static_cast<std::size_t>(n_mat); ++k) {
      double change = 0.0;
      const auto nm = static_cast<std::size_t>(n_mat);
      for (std::size_t e = 0; e < n_el; ++e) change += f1[e * nm + k] * v1[e] - f[e * nm + k] * v0[e];
      worst = std::max(worst, std::abs(change - exchange[k]) / total);
      moved_volume += std::abs(exchange[k]);
    }
    std::printf("[boundary] mesh %d: |exchange| %.3g of V, max |dM_k - exchange_k| / V %.3g, repaired %.3g\n", kind,
                moved_volume / total, worst, repaired / total);
    EXPECT_GT(moved_volume, 1e-4 * total);
    EXPECT_LE(worst, 1e-13);
  }
}

// The C API contract on bad input: a status and a message naming the
// argument, no results from a failed call used later.
TEST(RemapAdversarial, BadInputIsReportedNotUsed) {
  std::mt19937_64 rng(41);
  const Arrays a = grid(3, 3, 1.0, 0.1, false, rng);
  Mesh m0 = create(a), twin = create(a);
  std::vector<double> x1 = a.xy;
  x1[10] += 0.1;
  Mesh m1 = moved(m0, x1);
  Transport t;
  EXPECT_EQ(vof_transport_create(m0.m, m1.m, 0.0, &t.t), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(vof_transport_create(m0.m, m1.m, 1.5, &t.t), VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(vof_transport_create(m0.m, m1.m, std::nan(""), &t.t), VOF_ERROR_NOT_FINITE);
  // Independent meshes of equal arrays: not made from one another.
  const vof_status independent = vof_transport_create(twin.m, m1.m, 0.9, &t.t);
  EXPECT_EQ(independent, VOF_ERROR_INVALID_ARGUMENT);
  vof_transport_destroy(&t.t);
  ASSERT_EQ(vof_transport_create(m0.m, m1.m, 0.9, &t.t), VOF_SUCCESS);
  std::vector<double> field(9, 1.0), out(9, -7.0), vel(32, 0.0), v1(32);
  // Before vof_transport_materials: the material remaps have nothing to use.
  EXPECT_NE(vof_transport_remap_material_field(t.t, 0, 1, nullptr, field.data(), VOF_REMAP_FIRST_ORDER, out.data()),
            VOF_SUCCESS);
  std::vector<double> rho(18, 1.0);
  EXPECT_NE(vof_transport_remap_nodal_velocity(t.t, rho.data(), vel.data(), v1.data(), nullptr), VOF_SUCCESS);
  EXPECT_EQ(vof_transport_remap_field(t.t, 1, nullptr, field.data(), VOF_REMAP_SECOND_ORDER, out.data()), VOF_SUCCESS);
  for (double v : out) EXPECT_NEAR(v, 1.0, 1e-15);  // a uniform field stays uniform
  std::vector<double> f = two_materials({0.2, 0.5, 1, 0, 0.3, 0.9, 0.1, 0, 1}), f1(18);
  ASSERT_EQ(vof_transport_materials(t.t, 2, f.data(), VOF_INTERFACE_LVIRA, nullptr, f1.data(), nullptr), VOF_SUCCESS);
  // A failed call leaves no results behind.
  f[7] = std::nan("");
  EXPECT_EQ(vof_transport_materials(t.t, 2, f.data(), VOF_INTERFACE_LVIRA, nullptr, f1.data(), nullptr),
            VOF_ERROR_NOT_FINITE);
  EXPECT_NE(std::string(vof_last_error_message()).find("element 3"), std::string::npos) << vof_last_error_message();
  EXPECT_NE(vof_transport_remap_material_field(t.t, 0, 1, nullptr, field.data(), VOF_REMAP_FIRST_ORDER, out.data()),
            VOF_SUCCESS);
  f[7] = 0.5;
  const std::int32_t bad_order[2] = {0, 0};
  EXPECT_EQ(vof_transport_materials(t.t, 2, f.data(), VOF_INTERFACE_LVIRA, bad_order, f1.data(), nullptr),
            VOF_ERROR_INVALID_ARGUMENT);
  f[6] = 0.7;  // element 3 sums to 1.2
  EXPECT_EQ(vof_transport_materials(t.t, 2, f.data(), VOF_INTERFACE_YOUNGS, nullptr, f1.data(), nullptr),
            VOF_ERROR_INVALID_ARGUMENT)
      << vof_last_error_message();
  f[6] = 0.5;
  ASSERT_EQ(vof_transport_materials(t.t, 2, f.data(), VOF_INTERFACE_YOUNGS, nullptr, f1.data(), nullptr), VOF_SUCCESS);
  EXPECT_EQ(vof_transport_remap_material_field(t.t, 2, 1, nullptr, field.data(), VOF_REMAP_FIRST_ORDER, out.data()),
            VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(vof_transport_remap_material_field(t.t, 0, 0, nullptr, field.data(), VOF_REMAP_FIRST_ORDER, out.data()),
            VOF_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(vof_transport_remap_material_field(t.t, 0, 1, nullptr, field.data(), static_cast<vof_remap_order>(3),
                                               out.data()),
            VOF_ERROR_INVALID_ARGUMENT);
  field[4] = std::nan("");
  EXPECT_EQ(vof_transport_remap_field(t.t, 1, nullptr, field.data(), VOF_REMAP_FIRST_ORDER, out.data()),
            VOF_ERROR_NOT_FINITE);
  field[4] = 1.0;
  rho[5] = -1.0;
  EXPECT_EQ(vof_transport_remap_nodal_velocity(t.t, rho.data(), vel.data(), v1.data(), nullptr),
            VOF_ERROR_INVALID_ARGUMENT)
      << vof_last_error_message();
  rho[5] = 1.0;
  vel[3] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(vof_transport_remap_nodal_velocity(t.t, rho.data(), vel.data(), v1.data(), nullptr), VOF_ERROR_NOT_FINITE);
  vel[3] = 0.0;
  EXPECT_EQ(vof_transport_remap_nodal_velocity(t.t, rho.data(), vel.data(), vel.data(), nullptr), VOF_SUCCESS)
      << "new_velocity may alias velocity";
  for (double v : vel) EXPECT_EQ(v, 0.0);
}

// The same step far from the origin (shifted by (1e5, -2e5), spacing 0.1):
// f+ agrees with the unshifted step to the round-off of the coordinates
// (1e5 * 2^-52 / 0.1 ~ 2e-10 relative) with Youngs normals; LVIRA's fit,
// whose objective is flat (quadratic) at its minimum, amplifies that
// round-off to ~1e-6 (a property of the reconstruction, reported). A second
// vof_transport_materials call on the same transport replaces the results
// of the first.
TEST(RemapAdversarial, FarFromOriginAndRepeatedCallsGiveTheSameFractions) {
  std::mt19937_64 rng(51);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Arrays a = grid(8, 8, 0.1, 0.2, true, rng);
  Arrays far = a;
  for (std::size_t i = 0; i < far.xy.size(); i += 2) far.xy[i] += 1e5, far.xy[i + 1] -= 2e5;
  Mesh probe = create(a);
  const std::vector<int> boundary = boundary_node_flags(probe, a);
  std::vector<double> dx(a.xy.size(), 0.0);
  for (std::size_t x = 0; x < boundary.size(); ++x) {
    if (!boundary[x]) dx[2 * x] = 0.01 * u(rng), dx[2 * x + 1] = 0.01 * u(rng);
  }
  const auto n_el = static_cast<std::size_t>(a.n_elements());
  const std::vector<double> f = random_fractions(n_el, 4, rng), g = random_fractions(n_el, 4, rng);
  for (auto method : {VOF_INTERFACE_YOUNGS, VOF_INTERFACE_LVIRA}) {
    std::vector<std::vector<double>> results;
    for (const Arrays* mesh : {static_cast<const Arrays*>(&a), static_cast<const Arrays*>(&far)}) {
      std::vector<double> x1 = mesh->xy;
      for (std::size_t i = 0; i < x1.size(); ++i) x1[i] += dx[i];
      Mesh m0 = create(*mesh);
      Mesh m1 = moved(m0, x1);
      Transport t;
      ASSERT_EQ(vof_transport_create(m0.m, m1.m, 0.9, &t.t), VOF_SUCCESS) << vof_last_error_message();
      double repaired = 0.0;
      transport_materials(t.t, 4, g, VOF_INTERFACE_YOUNGS, &repaired);
      results.push_back(transport_materials(t.t, 4, f, method, &repaired));
      std::vector<double> field(n_el), out(n_el);
      for (std::size_t e = 0; e < n_el; ++e) field[e] = u(rng) + 2.0;
      ASSERT_EQ(vof_transport_remap_material_field(t.t, 2, 1, nullptr, field.data(), VOF_REMAP_SECOND_ORDER,
                                                   out.data()),
                VOF_SUCCESS);
      Transport fresh;
      ASSERT_EQ(vof_transport_create(m0.m, m1.m, 0.9, &fresh.t), VOF_SUCCESS);
      EXPECT_EQ(transport_materials(fresh.t, 4, f, method, &repaired), results.back());
      std::vector<double> fresh_out(n_el);
      ASSERT_EQ(vof_transport_remap_material_field(fresh.t, 2, 1, nullptr, field.data(), VOF_REMAP_SECOND_ORDER,
                                                   fresh_out.data()),
                VOF_SUCCESS);
      EXPECT_EQ(out, fresh_out);
    }
    double worst = 0.0;
    for (std::size_t i = 0; i < results[0].size(); ++i) {
      worst = std::max(worst, std::abs(results[0][i] - results[1][i]));
    }
    std::printf("[far] method %d: max |f+(shifted) - f+| %.3g\n", static_cast<int>(method), worst);
    EXPECT_LE(worst, method == VOF_INTERFACE_YOUNGS ? 1e-8 : 1e-5);
  }
}

// ============================================================ base, partition

// Base 1 (Fortran) meshes and material order give bit-identical results.
TEST(RemapAdversarial, IndexBaseOneMatchesBaseZero) {
  std::mt19937_64 rng(5);
  const Arrays a = grid(6, 5, 0.2, 0.2, true, rng);
  const std::vector<double> f = random_fractions(static_cast<std::size_t>(a.n_elements()), 3, rng);
  std::vector<double> x1 = a.xy;
  std::uniform_real_distribution<double> u(-0.04, 0.04);
  Mesh probe = create(a);
  const std::vector<int> boundary = boundary_node_flags(probe, a);
  for (std::size_t x = 0; x < boundary.size(); ++x) {
    if (!boundary[x]) x1[2 * x] += u(rng), x1[2 * x + 1] += u(rng);
  }
  std::vector<std::vector<double>> results[2];
  for (int base = 0; base <= 1; ++base) {
    Mesh m0 = create(a, base);
    Mesh m1 = moved(m0, x1);
    Transport t;
    ASSERT_EQ(vof_transport_create(m0.m, m1.m, 0.9, &t.t), VOF_SUCCESS) << vof_last_error_message();
    const std::int32_t order[3] = {2 + base, 0 + base, 1 + base};
    for (const std::int32_t* o : {static_cast<const std::int32_t*>(nullptr), static_cast<const std::int32_t*>(order)}) {
      for (auto method : {VOF_INTERFACE_YOUNGS, VOF_INTERFACE_LVIRA}) {
        double repaired = 0.0;
        results[base].push_back(transport_materials(t.t, 3, f, method, &repaired, o));
        std::vector<double> field(f.size() / 3), out(field.size());
        for (std::size_t e = 0; e < field.size(); ++e) {
          field[e] = std::sin(7.0 * a.xy[2 * static_cast<std::size_t>(a.nodes[3 * e])]);
        }
        ASSERT_EQ(vof_transport_remap_material_field(t.t, base + 1, 1, nullptr, field.data(), VOF_REMAP_SECOND_ORDER,
                                                     out.data()),
                  VOF_SUCCESS)
            << vof_last_error_message();
        results[base].push_back(out);
      }
    }
  }
  ASSERT_EQ(results[0].size(), results[1].size());
  for (std::size_t r = 0; r < results[0].size(); ++r) EXPECT_EQ(results[0][r], results[1][r]) << "result " << r;
}

// Owned columns 0..3 of an 8x6 quad mesh plus a halo of columns 4..5: on
// owned elements f+ equals that of the whole mesh. Elements of column 3
// (next to the halo) are reported separately.
TEST(RemapAdversarial, PartitionedMeshMatchesWholeMeshOnOwnedElements) {
  std::mt19937_64 rng(11);
  const int nx = 8, ny = 6;
  const Arrays whole = grid(nx, ny, 0.125, 0.2, false, rng);
  const std::vector<double> f = disk_and_quadrants(whole, 3, 0.42, 0.5, std::array<double, 2>{0.3, 0.35}.data(), 0.2);
  std::vector<double> x1 = whole.xy;
  std::uniform_real_distribution<double> u(-0.03, 0.03);
  for (int j = 1; j < ny; ++j) {
    for (int i = 1; i < nx; ++i) {
      const auto x = static_cast<std::size_t>(i + (nx + 1) * j);
      x1[2 * x] += u(rng), x1[2 * x + 1] += u(rng);
    }
  }
  // Partition: elements with column < 4 owned, 4..5 halo, same nodes.
  Arrays part;
  part.xy = whole.xy;
  std::vector<std::size_t> whole_index;
  for (int pass = 0; pass < 2; ++pass) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        if ((pass == 0) != (i < 4) || i >= 6) continue;
        const auto e = static_cast<std::size_t>(i + nx * j);
        std::vector<std::int64_t> n(whole.nodes.begin() + whole.offsets[e], whole.nodes.begin() + whole.offsets[e + 1]);
        part.add({n[0], n[1], n[2], n[3]});
        whole_index.push_back(e);
      }
    }
    if (pass == 0) part.n_owned = part.n_elements();
  }
  // Unused nodes (columns 7, 8) stay in the node list of both meshes.
  for (auto method : {VOF_INTERFACE_YOUNGS, VOF_INTERFACE_LVIRA}) {
    Mesh w0 = create(whole), p0 = create(part);
    Mesh w1 = moved(w0, x1), p1 = moved(p0, x1);
    Transport tw, tp;
    ASSERT_EQ(vof_transport_create(w0.m, w1.m, 0.9, &tw.t), VOF_SUCCESS) << vof_last_error_message();
    ASSERT_EQ(vof_transport_create(p0.m, p1.m, 0.9, &tp.t), VOF_SUCCESS) << vof_last_error_message();
    double rw = 0.0, rp = 0.0;
    const std::vector<double> fw = transport_materials(tw.t, 3, f, method, &rw);
    std::vector<double> fpart;
    for (std::size_t e : whole_index) {
      for (int k = 0; k < 3; ++k) fpart.push_back(f[3 * e + static_cast<std::size_t>(k)]);
    }
    const std::vector<double> fp = transport_materials(tp.t, 3, fpart, method, &rp);
    // The interfaces themselves, element by element (columns 0 .. 4).
    double normal_difference = 0.0;
    {
      const auto rec = [&](const Mesh& m, const std::vector<double>& fr, std::size_t n) {
        std::vector<std::int32_t> cuts(n), mats(3 * n);
        std::vector<double> normals(4 * n), d(2 * n);
        EXPECT_EQ(vof_reconstruct_materials(m.m, 3, fr.data(), method, nullptr, cuts.data(), mats.data(),
                                            normals.data(), d.data()),
                  VOF_SUCCESS);
        return normals;
      };
      const std::vector<double> nw = rec(w0, f, static_cast<std::size_t>(nx * ny));
      const std::vector<double> np = rec(p0, fpart, whole_index.size());
      for (std::size_t pe = 0; pe < whole_index.size(); ++pe) {
        const std::size_t e = whole_index[pe];
        if (e % nx > 4) continue;
        for (std::size_t c = 0; c < 4; ++c) {
          normal_difference = std::max(normal_difference, std::abs(nw[4 * e + c] - np[4 * pe + c]));
        }
      }
    }
    double interior = 0.0, frontier = 0.0;
    for (std::int64_t pe = 0; pe < part.n_owned; ++pe) {
      const std::size_t e = whole_index[static_cast<std::size_t>(pe)];
      const bool next_to_halo = e % nx == 3;
      for (int k = 0; k < 3; ++k) {
        const auto uk = static_cast<std::size_t>(k);
        const double diff = std::abs(fp[3 * static_cast<std::size_t>(pe) + uk] - fw[3 * e + uk]);
        (next_to_halo ? frontier : interior) = std::max(next_to_halo ? frontier : interior, diff);
      }
    }
    std::printf("[partition] method %d: owned away from halo max |df| %.3g, owned next to halo %.3g, repaired %.3g / "
                "%.3g, interface normals (columns 0-4) max difference %.3g\n",
                static_cast<int>(method), interior, frontier, rw, rp, normal_difference);
    // Youngs: identical to round-off. LVIRA: the fit's minimum is flat (the
    // objective is quadratic in the angle), so the summation order of the
    // renumbered stencil moves the converged normal by ~1e-9 rad.
    const double tolerance = method == VOF_INTERFACE_YOUNGS ? 1e-14 : 1e-9;
    EXPECT_LE(interior, tolerance);
    EXPECT_LE(frontier, tolerance);
    EXPECT_LE(normal_difference, method == VOF_INTERFACE_YOUNGS ? 1e-15 : 1e-8);
  }
}

// =============================================================== field remap

// Random fields (uniform in [-1, 1], or +-1 jumps) on random moves, random
// 2-material mixtures: no remapped value outside [min, max] of the old
// values (global, over the elements where the field is present), and the
// count of values outside the local bounds (the elements within two node
// rings, the donors' limiter stencils).
struct ExtremaFigures {
  int values = 0, local_violations = 0;
  double global = 0.0, local = 0.0;
};

void extrema(bool material, vof_remap_order order, ExtremaFigures& fig) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    const Arrays a = grid(8, 8, 0.125, 0.2, trial % 2 == 0, rng);
    Mesh m0 = create(a);
    const std::vector<int> boundary = boundary_node_flags(m0, a);
    std::vector<double> x1 = a.xy;
    for (std::size_t x = 0; x < boundary.size(); ++x) {
      if (!boundary[x]) x1[2 * x] += 0.04 * u(rng), x1[2 * x + 1] += 0.04 * u(rng);
    }
    const auto n_el = static_cast<std::size_t>(a.n_elements());
    const std::vector<double> f = random_fractions(n_el, 2, rng);
    std::vector<double> field(n_el);
    for (auto& x : field) x = trial % 3 == 0 ? (u(rng) > 0.0 ? 1.0 : -1.0) : u(rng);
    Mesh m1;
    if (vof_mesh_create_moved(m0.m, x1.data(), &m1.m) != VOF_SUCCESS) continue;
    Transport t;
    if (vof_transport_create(m0.m, m1.m, 0.9, &t.t) != VOF_SUCCESS) continue;
    double repaired = 0.0;
    const std::vector<double> f1 = transport_materials(t.t, 2, f, VOF_INTERFACE_YOUNGS, &repaired);
    const auto present = [&](std::size_t e) { return !material || f[2 * e] > 0.0; };
    std::vector<std::vector<std::size_t>> node_elements(boundary.size()), ring(n_el);
    for (std::size_t e = 0; e < n_el; ++e) {
      for (auto k = a.offsets[e]; k < a.offsets[e + 1]; ++k) {
        node_elements[static_cast<std::size_t>(a.nodes[static_cast<std::size_t>(k)])].push_back(e);
      }
    }
    for (std::size_t e = 0; e < n_el; ++e) {
      for (auto k = a.offsets[e]; k < a.offsets[e + 1]; ++k) {
        const auto x = static_cast<std::size_t>(a.nodes[static_cast<std::size_t>(k)]);
        for (std::size_t g : node_elements[x]) ring[e].push_back(g);
      }
    }
    double g_lo = 1e300, g_hi = -1e300;
    for (std::size_t e = 0; e < n_el; ++e) {
      if (present(e)) g_lo = std::min(g_lo, field[e]), g_hi = std::max(g_hi, field[e]);
    }
    std::vector<double> out(n_el);
    if (!material) {
      ASSERT_EQ(vof_transport_remap_field(t.t, 1, nullptr, field.data(), order, out.data()), VOF_SUCCESS)
          << vof_last_error_message();
    } else {
      ASSERT_EQ(vof_transport_remap_material_field(t.t, 0, 1, nullptr, field.data(), order, out.data()), VOF_SUCCESS)
          << vof_last_error_message();
    }
    for (std::size_t e = 0; e < n_el; ++e) {
      if (material && f1[2 * e] == 0.0) continue;
      ASSERT_TRUE(std::isfinite(out[e]));
      fig.global = std::max({fig.global, out[e] - g_hi, g_lo - out[e]});
      double lo = 1e300, hi = -1e300;
      for (std::size_t g : ring[e]) {
        for (std::size_t h : ring[g]) {
          if (present(h)) lo = std::min(lo, field[h]), hi = std::max(hi, field[h]);
        }
      }
      const double excess = std::max(out[e] - hi, lo - out[e]);
      ++fig.values;
      if (excess > 1e-13) {
        ++fig.local_violations, fig.local = std::max(fig.local, excess);
        std::printf("[extrema] trial %d %s order %d element %zu: value %.17g bounds [%.6g, %.6g] f- %.17g f+ %.17g\n",
                    trial, material ? "material 0" : "mixture", static_cast<int>(order), e, out[e], lo, hi,
                    material ? f[2 * e] : 1.0, material ? f1[2 * e] : 1.0);
      }
    }
  }
  std::printf("[extrema] %s order %d: %d values, global overshoot %.3g, local-bound violations %d (worst %.3g)\n",
              material ? "material field" : "mixture field", static_cast<int>(order), fig.values, fig.global,
              fig.local_violations, fig.local);
}

TEST(RemapAdversarial, MixtureFieldRemapCreatesNoNewExtrema) {
  for (auto order : {VOF_REMAP_FIRST_ORDER, VOF_REMAP_SECOND_ORDER}) {
    ExtremaFigures fig;
    extrema(false, order, fig);
    EXPECT_GT(fig.values, 1000);
    EXPECT_LE(fig.global, 1e-13);
    EXPECT_EQ(fig.local_violations, 0);
  }
}

// Material passing through an element (more of it leaving than the element
// held on x-) must carry the inflow's state, not extrapolate the donor's.
TEST(RemapAdversarial, MaterialFieldRemapCreatesNoNewExtrema) {
  for (auto order : {VOF_REMAP_FIRST_ORDER, VOF_REMAP_SECOND_ORDER}) {
    ExtremaFigures fig;
    extrema(true, order, fig);
    EXPECT_GT(fig.values, 1000);
    EXPECT_LE(fig.global, 1e-13);
    EXPECT_EQ(fig.local_violations, 0);
  }
}

// A linear field under a uniform translation (every node, Co ~ 0.3): the
// remapped value of an element at distance >= 2 from the boundary is the
// mean of the translated linear field over the new element, i.e. its value
// at the new centroid.
TEST(RemapAdversarial, SecondOrderFieldRemapIsExactForLinearFieldsUnderTranslation) {
  std::mt19937_64 rng(8);
  for (int kind = 0; kind < 2; ++kind) {
    const int n = 10;
    const double h = 0.1;
    const Arrays a = grid(n, n, h, 0.2, kind == 0, rng);
    Mesh m0 = create(a);
    std::vector<double> x1 = a.xy;
    for (std::size_t i = 0; i < x1.size(); i += 2) x1[i] += 0.008, x1[i + 1] -= 0.006;
    Mesh m1 = moved(m0, x1);
    Transport t;
    ASSERT_EQ(vof_transport_create(m0.m, m1.m, 0.9, &t.t), VOF_SUCCESS) << vof_last_error_message();
    const auto n_el = static_cast<std::size_t>(a.n_elements());
    const auto centroid = [&](std::size_t e, const std::vector<double>& at) {
      const Poly p = a.polygon(static_cast<std::int64_t>(e), at);
      double A = 0.0, cx = 0.0, cy = 0.0;
      for (std::size_t i = 0; i < p.size(); ++i) {
        const auto& q = p[i];
        const auto& r = p[(i + 1) % p.size()];
        const double c = q[0] * r[1] - r[0] * q[1];
        A += c, cx += c * (q[0] + r[0]), cy += c * (q[1] + r[1]);
      }
      return std::array<double, 2>{cx / (3.0 * A), cy / (3.0 * A)};
    };
    const auto linear = [](std::array<double, 2> x) { return 1.5 - 2.0 * x[0] + 3.0 * x[1]; };
    std::vector<double> field(n_el);
    for (std::size_t e = 0; e < n_el; ++e) field[e] = linear(centroid(e, a.xy));
    std::vector<double> f(n_el * 2);
    for (std::size_t e = 0; e < n_el; ++e) f[2 * e] = 1.0;  // material 0 everywhere
    double repaired = 0.0;
    transport_materials(t.t, 2, f, VOF_INTERFACE_YOUNGS, &repaired);
    std::vector<double> out(n_el), out_material(n_el);
    ASSERT_EQ(vof_transport_remap_field(t.t, 1, nullptr, field.data(), VOF_REMAP_SECOND_ORDER, out.data()),
              VOF_SUCCESS);
    ASSERT_EQ(vof_transport_remap_material_field(t.t, 0, 1, nullptr, field.data(), VOF_REMAP_SECOND_ORDER,
                                                 out_material.data()),
              VOF_SUCCESS);
    double worst = 0.0;
    for (std::size_t e = 0; e < n_el; ++e) {
      // Element (i, j) of the block (triangles: two per square).
      const std::size_t square = kind == 0 ? e / 2 : e;
      const std::size_t i = square % n, j = square / n;
      if (i < 2 || j < 2 || i + 2 >= n || j + 2 >= n) continue;
      const double exact = linear(centroid(e, x1));
      worst = std::max({worst, std::abs(out[e] - exact), std::abs(out_material[e] - exact)});
    }
    std::printf("[linear] %s: interior max error %.3g\n", kind == 0 ? "triangles" : "quads", worst);
    EXPECT_LE(worst, 1e-12);
  }
}

// Conservation of the remapped fields (fixed boundary, no exchange), 3
// materials of random mixtures on triangles: sum u+ W+ = sum u- W- with
// W = V (mixture), f_k V (material, volume-weighted) and rho_k f_k V with
// rho_k+ the volume-weighted remap of rho_k of the same order (material,
// mass-weighted), f+ being the fractions returned by vof_transport_materials.
void field_conservation(double worst[3]) {
  std::mt19937_64 rng(61);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Arrays a = grid(8, 8, 0.125, 0.2, trial % 2 == 0, rng);
    const auto n_el = static_cast<std::size_t>(a.n_elements());
    Mesh m0 = create(a);
    const std::vector<int> boundary = boundary_node_flags(m0, a);
    std::vector<double> x1 = a.xy;
    for (std::size_t x = 0; x < boundary.size(); ++x) {
      if (!boundary[x]) x1[2 * x] += 0.03 * u(rng), x1[2 * x + 1] += 0.03 * u(rng);
    }
    Mesh m1;
    if (vof_mesh_create_moved(m0.m, x1.data(), &m1.m) != VOF_SUCCESS) continue;
    Transport t;
    if (vof_transport_create(m0.m, m1.m, 0.9, &t.t) != VOF_SUCCESS) continue;
    const std::vector<double> f = random_fractions(n_el, 3, rng);
    double repaired = 0.0;
    const std::vector<double> f1 = transport_materials(t.t, 3, f, VOF_INTERFACE_LVIRA, &repaired);
    const std::vector<double> v0 = volumes(m0), v1 = volumes(m1);
    std::vector<double> field(2 * n_el), rho(n_el);
    for (auto& x : field) x = 2.0 + u(rng);
    for (auto& x : rho) x = 1.5 + u(rng);
    const auto order = trial % 4 < 2 ? VOF_REMAP_SECOND_ORDER : VOF_REMAP_FIRST_ORDER;
    std::vector<double> out(2 * n_el), rho1(n_el);
    // Mixture, 2 components.
    ASSERT_EQ(vof_transport_remap_field(t.t, 2, nullptr, field.data(), order, out.data()), VOF_SUCCESS);
    for (std::size_t c = 0; c < 2; ++c) {
      double before = 0.0, after = 0.0, scale = 0.0;
      for (std::size_t e = 0; e < n_el; ++e) {
        before += field[2 * e + c] * v0[e], after += out[2 * e + c] * v1[e];
        scale += std::abs(field[2 * e + c]) * v0[e];
      }
      worst[0] = std::max(worst[0], std::abs(after - before) / scale);
    }
    for (std::int32_t k = 0; k < 3; ++k) {
      const auto uk = static_cast<std::size_t>(k);
      std::vector<double> one(n_el), one1(n_el);
      for (std::size_t e = 0; e < n_el; ++e) one[e] = field[2 * e];
      ASSERT_EQ(vof_transport_remap_material_field(t.t, k, 1, nullptr, one.data(), order, one1.data()),
                VOF_SUCCESS);
      ASSERT_EQ(vof_transport_remap_material_field(t.t, k, 1, nullptr, rho.data(), order, rho1.data()),
                VOF_SUCCESS);
      double before = 0.0, after = 0.0, scale = 0.0;
      for (std::size_t e = 0; e < n_el; ++e) {
        before += one[e] * f[3 * e + uk] * v0[e], after += one1[e] * f1[3 * e + uk] * v1[e];
        scale += std::abs(one[e]) * f[3 * e + uk] * v0[e];
      }
      worst[1] = std::max(worst[1], std::abs(after - before) / scale);
      ASSERT_EQ(vof_transport_remap_material_field(t.t, k, 1, rho.data(), one.data(), order, one1.data()),
                VOF_SUCCESS);
      before = after = scale = 0.0;
      for (std::size_t e = 0; e < n_el; ++e) {
        before += one[e] * rho[e] * f[3 * e + uk] * v0[e], after += one1[e] * rho1[e] * f1[3 * e + uk] * v1[e];
        scale += std::abs(one[e]) * rho[e] * f[3 * e + uk] * v0[e];
      }
      worst[2] = std::max(worst[2], std::abs(after - before) / scale);
    }
  }
  std::printf("[field conservation] relative error: mixture %.3g, material %.3g, material per mass %.3g\n", worst[0],
              worst[1], worst[2]);
}

TEST(RemapAdversarial, MixtureFieldRemapConservesItsQuantity) {
  double worst[3] = {0.0, 0.0, 0.0};
  field_conservation(worst);
  EXPECT_LE(worst[0], 1e-13);
}

// Guards the flow-through rule: with the donor's own value for material
// passing through, the quantity was off by 1.3e-3 relative.
TEST(RemapAdversarial, MaterialFieldRemapConservesItsQuantity) {
  double worst[3] = {0.0, 0.0, 0.0};
  field_conservation(worst);
  EXPECT_LE(worst[1], 1e-13);
  EXPECT_LE(worst[2], 1e-13);
}

// ============================================================ nodal velocity

struct MomentumFigures {
  double momentum = 0.0, mass = 0.0, mass_sharing = 0.0;
  double min_mass_ratio = 1.0;  ///< min over nodes of m+ / m- (nodes with m- > 0)
  double min_corner_mass = 0.0;  ///< min node mass on x- (negative: a corner share < 0)
  double uniform = 0.0;  ///< max |v+ - v| for a uniform velocity v
  int kept = 0, massless = 0, negative = 0;
};

/// One x0 -> x1 step of the nodal velocity remap; node masses on x- from a
/// step with x+ = x- (which the header says changes nothing).
MomentumFigures momentum_step(const Arrays& a, const std::vector<double>& x1, int n_mat,
                              const std::vector<double>& f, const std::vector<double>& rho,
                              const std::vector<double>& vel) {
  MomentumFigures fig;
  Mesh m0 = create(a);
  Mesh same = moved(m0, a.xy);
  Mesh m1 = moved(m0, x1);
  const auto n_nodes = static_cast<std::size_t>(a.n_nodes());
  const auto n_el = static_cast<std::size_t>(a.n_elements());
  const auto nm = static_cast<std::size_t>(n_mat);
  std::vector<double> mass0(n_nodes), mass1(n_nodes), v_same(2 * n_nodes), v1(2 * n_nodes);
  {
    Transport t;
    EXPECT_EQ(vof_transport_create(m0.m, same.m, 0.9, &t.t), VOF_SUCCESS);
    double r = 0.0;
    transport_materials(t.t, n_mat, f, VOF_INTERFACE_LVIRA, &r);
    EXPECT_EQ(vof_transport_remap_nodal_velocity(t.t, rho.data(), vel.data(), v_same.data(), mass0.data()), VOF_SUCCESS)
        << vof_last_error_message();
    for (std::size_t i = 0; i < v_same.size(); ++i) {
      EXPECT_EQ(v_same[i], vel[i]) << "identity step changed node " << i / 2;
    }
  }
  Transport t;
  EXPECT_EQ(vof_transport_create(m0.m, m1.m, 0.9, &t.t), VOF_SUCCESS) << vof_last_error_message();
  double r = 0.0;
  transport_materials(t.t, n_mat, f, VOF_INTERFACE_LVIRA, &r);
  EXPECT_EQ(vof_transport_remap_nodal_velocity(t.t, rho.data(), vel.data(), v1.data(), mass1.data()), VOF_SUCCESS)
      << vof_last_error_message();
  const std::vector<double> vol0 = volumes(m0);
  double element_mass = 0.0, node_mass = 0.0, node_mass1 = 0.0, p0[2] = {0, 0}, p1[2] = {0, 0}, scale = 0.0;
  for (std::size_t e = 0; e < n_el; ++e) {
    for (std::size_t k = 0; k < nm; ++k) element_mass += rho[e * nm + k] * f[e * nm + k] * vol0[e];
  }
  for (std::size_t x = 0; x < n_nodes; ++x) {
    node_mass += mass0[x], node_mass1 += mass1[x];
    for (int c = 0; c < 2; ++c) {
      EXPECT_TRUE(std::isfinite(v1[2 * x + static_cast<std::size_t>(c)])) << "node " << x;
      p0[c] += mass0[x] * vel[2 * x + static_cast<std::size_t>(c)];
      p1[c] += mass1[x] * v1[2 * x + static_cast<std::size_t>(c)];
      scale += mass0[x] * std::abs(vel[2 * x + static_cast<std::size_t>(c)]);
    }
    if (mass0[x] > 0.0) fig.min_mass_ratio = std::min(fig.min_mass_ratio, mass1[x] / mass0[x]);
    if (mass1[x] < 0.0) ++fig.negative;
    if (mass1[x] == 0.0) {
      ++fig.massless;
      if (v1[2 * x] == vel[2 * x] && v1[2 * x + 1] == vel[2 * x + 1]) ++fig.kept;
    }
  }
  fig.mass_sharing = std::abs(node_mass - element_mass) / element_mass;
  fig.min_corner_mass = *std::min_element(mass0.begin(), mass0.end());
  std::vector<double> uniform(2 * n_nodes), uniform1(2 * n_nodes);
  for (std::size_t x = 0; x < n_nodes; ++x) uniform[2 * x] = 2.5, uniform[2 * x + 1] = -1.25;
  EXPECT_EQ(vof_transport_remap_nodal_velocity(t.t, rho.data(), uniform.data(), uniform1.data(), nullptr), VOF_SUCCESS);
  for (std::size_t i = 0; i < uniform.size(); ++i) {
    fig.uniform = std::max(fig.uniform, std::abs(uniform1[i] - uniform[i]));
  }
  fig.mass = std::abs(node_mass1 - node_mass) / node_mass;
  fig.momentum = std::max(std::abs(p1[0] - p0[0]), std::abs(p1[1] - p0[1])) / scale;
  return fig;
}

TEST(RemapAdversarial, NodalVelocityRemapConservesMomentumWithDensityContrastAndVoid) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 16; ++trial) {
    const bool void_case = trial % 2 == 1;
    const bool mixed = trial >= 12;  // the non-convex mixed mesh, lengths x6
    const Arrays a = mixed ? read_mesh_file(std::string(VOF_TEST_DATA_DIR) + "/meshes/mixed_tri_quad_pentagon.mesh")
                           : grid(8, 8, 0.125, 0.2, trial % 3 == 0, rng);
    const double scale = mixed ? 6.0 : 1.0;
    const auto n_el = static_cast<std::size_t>(a.n_elements());
    const auto n_nodes = static_cast<std::size_t>(a.n_nodes());
    const int n_mat = 3;
    const double centre[2] = {scale * (0.3 + 0.1 * u(rng)), scale * 0.5 * (0.6 + 0.1 * u(rng))};
    const std::vector<double> f =
        disk_and_quadrants(a, n_mat, scale * (0.5 + 0.1 * u(rng)), 0.5, centre, 0.2 * scale * 0.5);
    // Densities 1, 1e3 and 1e-3 or 0 (void), the same in every element (see
    // NegativeNodeMassWithElementwiseDensities for densities that
    // also vary from element to element).
    std::vector<double> rho(n_el * 3);
    for (std::size_t e = 0; e < n_el; ++e) {
      rho[3 * e] = 1.0;
      rho[3 * e + 1] = 1e3;
      rho[3 * e + 2] = void_case ? 0.0 : 1e-3;
    }
    std::vector<double> vel(2 * n_nodes);
    for (auto& v : vel) v = u(rng);
    Mesh m0 = create(a);
    const std::vector<int> boundary = boundary_node_flags(m0, a);
    std::vector<double> x1 = a.xy;
    for (std::size_t x = 0; x < n_nodes; ++x) {
      if (!boundary[x]) x1[2 * x] += 0.02 * scale * 0.5 * u(rng), x1[2 * x + 1] += 0.02 * scale * 0.5 * u(rng);
    }
    const MomentumFigures fig = momentum_step(a, x1, n_mat, f, rho, vel);
    std::printf("[momentum] trial %d%s: momentum %.3g mass %.3g mass sharing %.3g massless nodes %d kept %d, "
                "negative node masses %d, min m+/m- %.3g, min node mass on x- %.3g, uniform velocity error %.3g\n",
                trial, void_case ? " (void)" : "", fig.momentum, fig.mass, fig.mass_sharing, fig.massless, fig.kept,
                fig.negative, fig.min_mass_ratio, fig.min_corner_mass, fig.uniform);
    EXPECT_LE(fig.momentum, 1e-12);
    EXPECT_LE(fig.mass, 1e-12);
    EXPECT_LE(fig.mass_sharing, 1e-12);
    EXPECT_EQ(fig.kept, fig.massless);
    EXPECT_EQ(fig.negative, 0);
    if (void_case) {
      EXPECT_GT(fig.massless, 0);
    }
  }
}

// ================================================ regression reproducers
// Configurations that exposed the flow-through and corner-share bugs of
// the first remap implementation. 3x3 unit squares, node i + 4 j at (i, j), element i + 3 j; one
// interior node moves; 2 materials, Youngs.

Arrays unit_squares_3x3() {
  Arrays a;
  for (int j = 0; j <= 3; ++j) {
    for (int i = 0; i <= 3; ++i) a.xy.push_back(i), a.xy.push_back(j);
  }
  for (std::int64_t j = 0; j < 3; ++j) {
    for (std::int64_t i = 0; i < 3; ++i) {
      const std::int64_t n0 = i + 4 * j;
      a.add({n0, n0 + 1, n0 + 5, n0 + 4});
    }
  }
  return a;
}

// Node 5 (1, 1) -> (0.5, 1.4): material 0 passes through element 4 (more of
// it leaves than element 4 held), and the first-order (donor-cell!) remap of
// a material field with values 0 and 1 gives element 4 the value 1.0959.
TEST(RemapAdversarial, MaterialFieldRemapStaysInRangeWhereMaterialPassesThrough) {
  const Arrays a = unit_squares_3x3();
  Mesh m0 = create(a);
  std::vector<double> x1 = a.xy;
  x1[10] = 0.5, x1[11] = 1.4;
  Mesh m1 = moved(m0, x1);
  Transport t;
  ASSERT_EQ(vof_transport_create(m0.m, m1.m, 0.9, &t.t), VOF_SUCCESS) << vof_last_error_message();
  double repaired = 0.0;
  transport_materials(t.t, 2, two_materials({0.6, 0, 0, 1, 0.1, 0.5, 0, 0, 0}), VOF_INTERFACE_YOUNGS, &repaired);
  const std::vector<double> field{0, 1, 0, 1, 0, 1, 0, 1, 0};
  for (auto order : {VOF_REMAP_FIRST_ORDER, VOF_REMAP_SECOND_ORDER}) {
    std::vector<double> out(9);
    ASSERT_EQ(vof_transport_remap_material_field(t.t, 0, 1, nullptr, field.data(), order, out.data()), VOF_SUCCESS);
    for (std::size_t e = 0; e < 9; ++e) {
      EXPECT_GE(out[e], 0.0) << "element " << e << " order " << order;
      EXPECT_LE(out[e], 1.0) << "element " << e << " order " << order;
    }
  }
}

// Node 5 (1, 1) -> (0.6, 0.5), material 0 of density 1000 (even elements)
// or 1200 (odd), material 1 of density 1: node 2 gets the mass -1.989 on x+
// and the nodal remap loses momentum.
TEST(RemapAdversarial, NegativeNodeMassWithElementwiseDensities) {
  const Arrays a = unit_squares_3x3();
  std::vector<double> x1 = a.xy;
  x1[10] = 0.6, x1[11] = 0.5;
  std::vector<double> rho(18), vel(32);
  for (std::size_t e = 0; e < 9; ++e) rho[2 * e] = e % 2 == 0 ? 1000.0 : 1200.0, rho[2 * e + 1] = 1.0;
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (auto& v : vel) v = u(rng);
  const MomentumFigures fig = momentum_step(a, x1, 2, two_materials({0.3, 0.1, 0, 0.2, 0.8, 0, 0, 0, 0.7}), rho, vel);
  EXPECT_EQ(fig.negative, 0);
  EXPECT_LE(fig.momentum, 1e-12);
}

// A dart (non-convex quadrilateral, accepted by vof_mesh_create) whose
// centroid lies beyond its reflex node: the median-dual corner of the reflex
// node has the signed area -1/3 of the element, so with the notch filled by
// a void triangle that node's mass is negative (-1/3 of the dart's mass),
// and a step moving that (interior) node loses momentum.
TEST(RemapAdversarial, NodeMassesOfNonConvexElementAreNonNegative) {
  Arrays a;
  a.xy = {0, 0, 4, 1, 0, 2, 3, 1};
  a.add({0, 1, 2, 3});  // dart, reflex node 3
  a.add({0, 3, 2});     // notch filler
  std::vector<double> x1 = a.xy;
  x1[6] = 2.8, x1[7] = 1.05;  // the reflex node (the only interior node) moves
  const std::vector<double> f{1, 0, 0, 1};  // dart: material 0; filler: void
  const std::vector<double> rho{1, 0, 1, 0};
  std::vector<double> vel{0, 0, 1, 0, 0, 0, 0, 1};
  const MomentumFigures fig = momentum_step(a, x1, 2, f, rho, vel);
  std::printf("[dart] min node mass on x- %.6g, momentum error %.3g\n", fig.min_corner_mass, fig.momentum);
  EXPECT_GE(fig.min_corner_mass, 0.0);
  EXPECT_LE(fig.momentum, 1e-12);
}

// The configuration of MaterialFieldRemapStaysInRange...: the
// remapped material-0 field does not depend on the values given in elements
// without material 0 on x- (they carry no material 0), and conserves
// sum u f_0 V here.
TEST(RemapAdversarial, MaterialFieldIgnoresElementsWithoutTheMaterial) {
  const Arrays a = unit_squares_3x3();
  Mesh m0 = create(a);
  std::vector<double> x1 = a.xy;
  x1[10] = 0.5, x1[11] = 1.4;
  Mesh m1 = moved(m0, x1);
  Transport t;
  ASSERT_EQ(vof_transport_create(m0.m, m1.m, 0.9, &t.t), VOF_SUCCESS) << vof_last_error_message();
  const std::vector<double> f0{0.6, 0, 0, 1, 0.1, 0.5, 0, 0, 0};
  double repaired = 0.0;
  const std::vector<double> f1 =
      transport_materials(t.t, 2, two_materials(f0), VOF_INTERFACE_YOUNGS, &repaired);
  const std::vector<double> v0 = volumes(m0), v1 = volumes(m1);
  for (auto order : {VOF_REMAP_FIRST_ORDER, VOF_REMAP_SECOND_ORDER}) {
    std::vector<double> results[2];
    for (int variant = 0; variant < 2; ++variant) {
      std::vector<double> field(9);
      for (std::size_t e = 0; e < 9; ++e) field[e] = f0[e] > 0.0 ? 1.0 + 0.1 * static_cast<double>(e) : 1e3 * variant;
      results[variant].resize(9);
      ASSERT_EQ(vof_transport_remap_material_field(t.t, 0, 1, nullptr, field.data(), order, results[variant].data()),
                VOF_SUCCESS);
      double before = 0.0, after = 0.0;
      for (std::size_t e = 0; e < 9; ++e) {
        before += field[e] * f0[e] * v0[e], after += results[variant][e] * f1[2 * e] * v1[e];
      }
      EXPECT_NEAR(after, before, 1e-13 * before) << "order " << order << " variant " << variant;
    }
    for (std::size_t e = 0; e < 9; ++e) {
      EXPECT_EQ(results[0][e], results[1][e]) << "element " << e << " order " << order;
    }
  }
}

}  // namespace
