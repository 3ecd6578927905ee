"""The cffi declarations of the part of libvof's C API (vof.h) that the
package uses, as written in the header (without the VOF_API macro).

tests/test_declarations.py compares every declaration here with the
installed header, so that they cannot drift apart silently. Importing this
module does not load the library.
"""

#: The version the declarations were written for (vof_version_number()
#: encoding MAJOR * 10000 + MINOR * 100 + PATCH): the oldest accepted.
REQUIRED_VERSION = 200  # 0.2.0
#: The SONAME is libvof.so.SONAME_MAJOR.
SONAME_MAJOR = 0

TYPES = """
typedef enum vof_status {
  VOF_SUCCESS = 0,
  VOF_ERROR_CFL_VIOLATION = 9,
  VOF_STATUS_FORCE_INT32_ = 0x7fffffff
} vof_status;

typedef enum vof_interface_method {
  VOF_INTERFACE_YOUNGS = 0,
  VOF_INTERFACE_LVIRA = 1
} vof_interface_method;

typedef enum vof_remap_order {
  VOF_REMAP_FIRST_ORDER = 1,
  VOF_REMAP_SECOND_ORDER = 2
} vof_remap_order;

typedef struct vof_mesh vof_mesh;
typedef struct vof_transport vof_transport;

typedef double (*vof_level_set)(double x, double y, void *user_data);
"""

FUNCTIONS = (
    "const char *vof_status_string(vof_status status);",
    "const char *vof_last_error_message(void);",
    "uint32_t vof_version_number(void);",
    "const char *vof_version_string(void);",
    # meshes
    """vof_status vof_mesh_create(int64_t n_nodes, const double *node_xy,
                                   int64_t n_elements, int64_t n_owned_elements,
                                   const int64_t *element_offsets,
                                   const int64_t *element_nodes,
                                   int32_t index_base, vof_mesh **mesh);""",
    "vof_status vof_mesh_destroy(vof_mesh **mesh);",
    """vof_status vof_mesh_sizes(const vof_mesh *mesh, int64_t *n_nodes,
                                  int64_t *n_elements,
                                  int64_t *n_owned_elements,
                                  int64_t *n_connectivity,
                                  int64_t *n_boundary_edges);""",
    "vof_status vof_mesh_edge_neighbours(const vof_mesh *mesh, int64_t *adjacent);",
    """vof_status vof_mesh_create_moved(const vof_mesh *mesh,
                                         const double *node_xy,
                                         vof_mesh **moved);""",
    "vof_status vof_mesh_node_coordinates(const vof_mesh *mesh, double *node_xy);",
    "vof_status vof_mesh_element_volumes(const vof_mesh *mesh, double *volumes);",
    # initial volume fractions, eq. (68)
    """vof_status vof_mesh_volume_fractions_polygon(const vof_mesh *mesh,
                                                     int64_t n,
                                                     const double *region_xy,
                                                     double *fractions);""",
    """vof_status vof_mesh_volume_fractions_disk(const vof_mesh *mesh,
                                                  const double center[2],
                                                  double radius,
                                                  double *fractions);""",
    """vof_status vof_mesh_volume_fractions_ellipse(const vof_mesh *mesh,
                                                     const double center[2],
                                                     const double semi_axes[2],
                                                     double rotation,
                                                     double *fractions);""",
    """vof_status vof_mesh_volume_fractions_implicit(const vof_mesh *mesh,
                                                      vof_level_set phi,
                                                      void *user_data,
                                                      double tolerance,
                                                      double *fractions,
                                                      double *error_estimate);""",
    # reconstruction
    """vof_status vof_reconstruct_youngs_cartesian(
    int64_t nx, int64_t ny, double dx, double dy, const double origin[2],
    const double *fractions, double *normals, double *line_constants,
    double *segments, double *side_fractions);""",
    """vof_status vof_reconstruct_youngs(const vof_mesh *mesh,
                                          const double *fractions,
                                          double *normals,
                                          double *line_constants,
                                          double *segments);""",
    """vof_status vof_reconstruct_elvira_cartesian(
    int64_t nx, int64_t ny, double dx, double dy, const double origin[2],
    const double *fractions, double *normals, double *line_constants,
    double *segments);""",
    """vof_status vof_reconstruct_lvira(const vof_mesh *mesh,
                                         const double *fractions,
                                         double *normals,
                                         double *line_constants,
                                         double *segments);""",
    """vof_status vof_reconstruct_materials(
    const vof_mesh *mesh, int32_t n_materials, const double *fractions,
    vof_interface_method method, const int32_t *material_order,
    int32_t *n_cuts, int32_t *cut_materials, double *normals,
    double *line_constants);""",
    # propagation and remap
    """vof_status vof_transport_create(const vof_mesh *before,
                                        const vof_mesh *after,
                                        double cfl_limit,
                                        vof_transport **transport);""",
    """vof_status vof_transport_update(vof_transport *transport,
                                        const vof_mesh *before,
                                        const vof_mesh *after,
                                        double cfl_limit);""",
    "vof_status vof_transport_destroy(vof_transport **transport);",
    """vof_status vof_transport_volumes(const vof_transport *transport,
                                         double *edge_volumes,
                                         double *new_volumes,
                                         double *courant);""",
    """vof_status vof_transport_materials(vof_transport *transport,
                                           int32_t n_materials,
                                           const double *fractions,
                                           vof_interface_method method,
                                           const int32_t *material_order,
                                           double *new_fractions,
                                           double *repaired_volume);""",
    """vof_status vof_transport_boundary_volumes(const vof_transport *transport,
                                                  double *material_volumes);""",
    """vof_status vof_transport_unplaced_volumes(const vof_transport *transport,
                                                  double *material_volumes);""",
    """vof_status vof_transport_remap_material_field(
    const vof_transport *transport, int32_t material, int32_t n_components,
    const double *density, const double *values, vof_remap_order order,
    double *new_values);""",
    """vof_status vof_transport_remap_field(const vof_transport *transport,
                                             int32_t n_components,
                                             const double *density,
                                             const double *values,
                                             vof_remap_order order,
                                             double *new_values);""",
    """vof_status vof_transport_remap_nodal_velocity(
    const vof_transport *transport, const double *densities,
    const double *velocity, double *new_velocity, double *new_node_masses);""",
)
