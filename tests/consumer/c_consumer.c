/* An external C99 program linking the installed libvof and libmixture: it
 * calls the C API the way a hydrocode would and checks exact results. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <mixture/mixture.h>
#include <vof/vof.h>

#include "c_consumer.h"

static int failures = 0;
static int checks = 0;

void check(int ok, const char *what) {
  ++checks;
  if (!ok) {
    ++failures;
    fprintf(stderr, "FAILED: %s (last errors: vof \"%s\", mixture \"%s\")\n", what, vof_last_error_message(),
            mixture_last_error_message());
  }
}

int close_to(double a, double b, double tolerance) { return fabs(a - b) <= tolerance * fabs(b); }

static void geometry(void) {
  const double square[8] = {0, 0, 2, 0, 2, 2, 0, 2};
  const double shifted[8] = {1, 1, 3, 1, 3, 3, 1, 3};
  const double normal[2] = {1, 0};
  const double p[2] = {1, 1};
  const double p0[2] = {0, 0}, p1[2] = {2, 2}, q0[2] = {0, 2}, q1[2] = {2, 0};
  double area = 0, centroid[2] = {0, 0}, points[4], d = 0;
  int32_t orientation = 0, n_points = 0;
  vof_segment_relation relation = VOF_SEGMENTS_DISJOINT;
  vof_location location = VOF_OUTSIDE;

  check(vof_polygon_area(4, square, VOF_AREA_REDUCED, &area) == VOF_SUCCESS && area == 4.0, "area eq. (61)");
  check(vof_polygon_centroid(4, square, centroid) == VOF_SUCCESS && centroid[0] == 1.0 && centroid[1] == 1.0,
        "centroid");
  check(vof_orient2d(p0, q1, p1, &orientation) == VOF_SUCCESS && orientation == 1, "orient2d");
  check(vof_segment_intersect(p0, p1, q0, q1, &relation, points, &n_points) == VOF_SUCCESS &&
            relation == VOF_SEGMENTS_CROSSING && n_points == 1 && points[0] == 1.0 && points[1] == 1.0,
        "segment crossing");
  check(vof_point_in_polygon_crossing(p, 4, square, &location) == VOF_SUCCESS && location == VOF_INSIDE,
        "point in polygon");
  check(vof_clip_halfplane_area(4, square, normal, 0.5, &area) == VOF_SUCCESS && area == 1.0, "half-plane clip");
  check(vof_polygon_boolean_area(VOF_BOOLEAN_INTERSECTION, 4, square, 4, shifted, &area) == VOF_SUCCESS &&
            fabs(area - 1.0) < 1e-15,
        "polygon intersection");
  check(vof_polygon_boolean_area(VOF_BOOLEAN_UNION, 4, square, 4, shifted, &area) == VOF_SUCCESS &&
            fabs(area - 7.0) < 1e-15,
        "polygon union");
  check(vof_line_constant(4, square, normal, 0.25, &d) == VOF_SUCCESS && fabs(d - 0.5) < 1e-15,
        "line constant by volume matching");
  check(vof_polygon_disk_area(4, square, centroid, 0.5, &area) == VOF_SUCCESS &&
            fabs(area - 0.785398163397448) < 1e-14,
        "polygon-disk area");
  check(vof_polygon_area(2, square, VOF_AREA_REDUCED, &area) == VOF_ERROR_INVALID_ARGUMENT &&
            strlen(vof_last_error_message()) > 0,
        "error status and message for n = 2");
}

/* 2 x 1 quads:  3---4---5
 *               | 0 | 1 |
 *               0---1---2   */
static void topology(void) {
  const double xy[12] = {0, 0, 1, 0, 2, 0, 0, 1, 1, 1, 2, 1};
  const int64_t offsets[3] = {0, 4, 8};
  const int64_t nodes[8] = {0, 1, 4, 3, 1, 2, 5, 4};
  const int64_t inverted[8] = {0, 3, 4, 1, 1, 2, 5, 4};
  vof_mesh *mesh = NULL;
  int64_t n_nodes = 0, n_elements = 0, n_owned = 0, n_conn = 0, n_boundary = 0;
  int64_t adjacent[8];
  const double values[2] = {0.25, 0.75};
  double ghosts[6];
  /* material 0 fills element 0 and half of element 1 */
  const double fractions[4] = {1.0, 0.0, 0.5, 0.5};
  int32_t n_cuts[2] = {-1, -1}, cut_materials[4] = {9, 9, 9, 9};
  double normals[4] = {9, 9, 9, 9}, line_constants[2] = {9, 9};

  check(vof_mesh_create(6, xy, 2, 2, offsets, nodes, 0, &mesh) == VOF_SUCCESS && mesh != NULL, "mesh create");
  check(vof_mesh_sizes(mesh, &n_nodes, &n_elements, &n_owned, &n_conn, &n_boundary) == VOF_SUCCESS &&
            n_nodes == 6 && n_elements == 2 && n_conn == 8 && n_boundary == 6,
        "mesh sizes");
  check(vof_mesh_edge_neighbours(mesh, adjacent) == VOF_SUCCESS && adjacent[1] == 1 && adjacent[7] == 0 &&
            adjacent[0] == VOF_NO_ELEMENT,
        "edge neighbours, Alg. 4");
  check(vof_mesh_ghost_values(mesh, values, ghosts) == VOF_SUCCESS && ghosts[0] == 0.25 && ghosts[5] == 0.75,
        "zero-gradient ghosts");
  /* Nested dissection: equal gradients, so material 0 is cut first; its
   * interface in element 1 is the line x = 1.5 (normal out of material 0). */
  check(vof_reconstruct_materials(mesh, 2, fractions, VOF_INTERFACE_YOUNGS, NULL, n_cuts, cut_materials, normals,
                                  line_constants) == VOF_SUCCESS &&
            n_cuts[0] == 0 && n_cuts[1] == 1 && cut_materials[0] == 0 && cut_materials[1] == -1 &&
            cut_materials[2] == 0 && cut_materials[3] == 1,
        "multi-material reconstruction: cuts and order");
  check(fabs(normals[2] - 1.0) < 1e-12 && fabs(normals[3]) < 1e-12 && fabs(line_constants[1] - 1.5) < 1e-12 &&
            normals[0] == 0.0 && normals[1] == 0.0 && line_constants[0] == 0.0,
        "multi-material reconstruction: interface x = 1.5");
  check(vof_mesh_destroy(&mesh) == VOF_SUCCESS && mesh == NULL, "mesh destroy");
  check(vof_mesh_destroy(&mesh) == VOF_SUCCESS, "destroy of NULL");
  check(vof_mesh_create(6, xy, 2, 2, offsets, inverted, 0, &mesh) == VOF_ERROR_INVALID_MESH && mesh == NULL &&
            strstr(vof_last_error_message(), "element 0 is inverted") != NULL,
        "inverted element rejected");
}

#if VOF_VERSION_AT_LEAST(0, 2, 0)
/* One remap step (functions of 0.2.0): the nodes of the middle edge of two
 * unit squares slide by 0.25 along the boundary into element 1, whose left
 * half is material 0 (interface x = 1.5): element 0 takes 0.25 of material 0
 * (f+ = 1), element 1 keeps 0.25 of its 0.75 (f+ = 1/3). The transport
 * keeps its meshes alive after their handles are destroyed. */
static void remap_step(void) {
  const double xy[12] = {0, 0, 1, 0, 2, 0, 0, 1, 1, 1, 2, 1};
  const double moved_xy[12] = {0, 0, 1.25, 0, 2, 0, 0, 1, 1.25, 1, 2, 1};
  const int64_t offsets[3] = {0, 4, 8};
  const int64_t nodes[8] = {0, 1, 4, 3, 1, 2, 5, 4};
  const double fractions[4] = {1.0, 0.0, 0.5, 0.5};
  double new_fractions[4] = {-1, -1, -1, -1}, repaired = -1, unplaced[2] = {-1, -1};
  vof_mesh *before = NULL, *after = NULL;
  vof_transport *transport = NULL;
  check(vof_mesh_create(6, xy, 2, 2, offsets, nodes, 0, &before) == VOF_SUCCESS &&
            vof_mesh_create_moved(before, moved_xy, &after) == VOF_SUCCESS &&
            vof_transport_create(before, after, 1.0, &transport) == VOF_SUCCESS,
        "transport create");
  vof_mesh_destroy(&before);
  vof_mesh_destroy(&after);
  check(vof_transport_materials(transport, 2, fractions, VOF_INTERFACE_YOUNGS, NULL, new_fractions, &repaired) ==
                VOF_SUCCESS &&
            new_fractions[0] == 1.0 && fabs(new_fractions[2] - 1.0 / 3.0) < 1e-15 && repaired == 0.0,
        "transport materials, eq. (73)");
  check(vof_transport_unplaced_volumes(transport, unplaced) == VOF_SUCCESS && fabs(unplaced[0]) < 1e-16 &&
            fabs(unplaced[1]) < 1e-16,
        "nothing left unplaced by the repair");
  vof_transport_destroy(&transport);
}
#endif

int main(void) {
  check(vof_version_number() == VOF_VERSION_NUMBER, "vof header and library versions agree");
  check(mixture_version_number() == MIXTURE_VERSION_NUMBER, "mixture header and library versions agree");
  check(strcmp(mixture_status_string(MIXTURE_SUCCESS), "success") == 0, "mixture status string");
  geometry();
  topology();
#if VOF_VERSION_AT_LEAST(0, 2, 0)
  remap_step();
#endif
  linear_elastic_material();
  hypoplastic_material();
  element_mixture();
  projected_state();
  printf("%d passed, %d failed\n", checks - failures, failures);
  return failures == 0 ? 0 : 1;
}
