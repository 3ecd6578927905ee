"""The cffi declarations of the part of libmixture's C API (mixture.h) that
the package uses, as written in the header (without the MIXTURE_API macro).

tests/test_declarations.py compares every declaration here with the
installed header, so that they cannot drift apart silently. Importing this
module does not load the library.
"""

#: The version the declarations were written for (mixture_version_number()
#: encoding MAJOR * 10000 + MINOR * 100 + PATCH): the oldest accepted
#: (mixture_element_step and mixture_material_project_state are new in 0.4).
REQUIRED_VERSION = 400  # 0.4.0
#: The SONAME is libmixture.so.SONAME_MAJOR.
SONAME_MAJOR = 0

TYPES = """
typedef enum mixture_status {
  MIXTURE_SUCCESS = 0,
  MIXTURE_ERROR_NOT_CONVERGED = 5,
  MIXTURE_STATUS_FORCE_INT32_ = 0x7fffffff
} mixture_status;

typedef struct mixture_material mixture_material;
"""

FUNCTIONS = (
    "const char *mixture_status_string(mixture_status status);",
    "uint32_t mixture_version_number(void);",
    "const char *mixture_version_string(void);",
    "const char *mixture_last_error_message(void);",
    # materials
    """mixture_status mixture_material_create(const char *model, int32_t n_parameters,
                                                   const char *const *names, const double *values,
                                                   mixture_material **material);""",
    "mixture_status mixture_material_destroy(mixture_material **material);",
    "mixture_status mixture_material_model_name(const mixture_material *material, const char **name);",
    "mixture_status mixture_material_parameter_count(const mixture_material *material, int32_t *n);",
    """mixture_status mixture_material_parameter(const mixture_material *material, int32_t index,
                                                      const char **name, const char **unit,
                                                      double *default_value, double *value);""",
    "mixture_status mixture_material_state_size(const mixture_material *material, int32_t *n);",
    "mixture_status mixture_material_state_variable_count(const mixture_material *material, int32_t *n);",
    """mixture_status mixture_material_state_variable(const mixture_material *material, int32_t index,
                                                           const char **name, const char **unit,
                                                           int32_t *components, int32_t *offset);""",
    "mixture_status mixture_material_initial_state(const mixture_material *material, double *state);",
    """mixture_status mixture_material_integrate(const mixture_material *material, const double stress_n[4],
                                                      const double *state_n, const double d[4], double w, double dt,
                                                      double stress_np1[4], double *state_np1, double *tangent);""",
    """mixture_status mixture_material_bulk_modulus(const mixture_material *material, const double stress[4],
                                                         const double *state, double *k);""",
    """mixture_status mixture_material_density(const mixture_material *material, const double *state,
                                                    double *rho);""",
    "mixture_status mixture_material_is_void(const mixture_material *material, int32_t *is_void);",
    """mixture_status mixture_material_project_state(const mixture_material *material, double stress[4],
                                                          double *state, double *correction);""",
    "mixture_status mixture_model_count(int32_t *n);",
    "mixture_status mixture_model_name(int32_t index, const char **name);",
    # the multi-material element step
    """mixture_status mixture_element_step(int32_t n_materials, const mixture_material *const *materials,
                                                const double *fractions, const double *bulk_moduli,
                                                const double *stresses_n, const double *states_n, const double d[4],
                                                double w, double dt, double *stresses_np1, double *states_np1,
                                                double *fractions_np1, double extra_stress[4], double *pressure,
                                                double *density, double *bulk_modulus, double *tangent,
                                                double *spin_tangent);""",
)
