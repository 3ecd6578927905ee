// Corner transport (Alg. 6 line 10 with every swept region intersected with
// the elements it covers on x-). The swept region of edge a -> b lies in the
// donor only where the nodes move across the edge; a displacement along the
// edge (a diagonal translation) carries it into the elements around a and b
// that share no edge with the donor. Cut by the donor's interfaces extended,
// that part would take the donor's material; here each part of the region
// inside an element of the neighbourhood of the edge (the Alg. 3 lists of a
// and b: donor, receiver and their corner neighbours) is cut by that
// element's own material regions (nested dissection), so that interfaces
// reconstructed exactly (a straight line with LVIRA) are transported exactly
// in any direction: the signed swept regions of an element's edges add up to
// the difference of its two positions, point by point.
//
// Beyond the domain boundary of x- the boundary ghosts of these elements
// take their place: the mirror image of an element across its boundary edge,
// cut by the element's own material regions (its interfaces extended, the
// zero-gradient ghost), which tile the outside of a straight boundary. What
// neither covers (outside a corner of the domain, or beyond the neighbours
// where a node moves farther than its elements reach; a part covered twice,
// where the ghosts of a curved boundary overlap, counts negatively) is cut by
// the material regions of one ghost element, its interfaces extended.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "reconstruct/material_interfaces.hpp"
#include "remap/swept_region.hpp"
#include "topology/mesh.hpp"

namespace vof {

/// Storage reused from region to region.
struct CornerScratch {
  std::vector<std::int64_t> neighbourhood;
  std::vector<Vec2> vertices;  ///< of one element, relative to the region's origin
  std::vector<Vec2> polygons;  ///< two working polygons
  std::vector<RegionMoments> slots;
};

/// The elements of x- connected to node a or node b (the union of their
/// Alg. 3 lists, ascending), into `elements`.
void edge_neighbourhood(const Mesh& mesh, std::int64_t a, std::int64_t b, std::vector<std::int64_t>& elements);

/// Whether every vertex of the triangles of `region` lies in element e of
/// `mesh`, e convex (the test, in double, decides only which of two exact
/// computations runs: inside e its interfaces extended are its material
/// regions).
bool region_in_convex_element(const SweptRegion& region, const Mesh& mesh, std::int64_t e, CornerScratch& scratch);

/// Adds to moments[k] (k the 0-based material) the signed volume and first
/// moment, relative to region.origin and signed like the region's
/// triangles, of the part of the region in material k on x-: the parts
/// inside the elements of `neighbourhood` and their boundary ghosts cut by
/// their own material regions, the rest cut by those of `ghost`.
void add_corner_material_moments(const SweptRegion& region, const Mesh& mesh, const MaterialInterfaces& interfaces,
                                 std::span<const std::int64_t> neighbourhood, std::int64_t ghost,
                                 std::span<RegionMoments> moments, CornerScratch& scratch);

}  // namespace vof
