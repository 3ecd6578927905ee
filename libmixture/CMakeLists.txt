# libmixture: three-scale mixture rules and constitutive models (Sect. 3-4 of
# the reference paper). A CMake project of its own: `cmake -S libmixture -B b`.
# 0.2 brought the mixture rules of the homogeneous equilibrium model
# (Sect. 3.3) and the effective stress principle (Sect. 4); 0.3 adds the
# materials and constitutive models (C API mixture_material_*,
# mixture_element_integrate) and the element-test driver in tools/; 0.4 the
# element step with pressure equilibrium, its consistent and spin tangents
# (mixture_element_step) and the projection onto the admissible states
# (mixture_material_project_state).
# User documentation: doc/materials.md, doc/models.md (CHANGELOG.md).
cmake_minimum_required(VERSION 3.25)
project(mixture VERSION 0.4.0 DESCRIPTION "Three-scale mixture rules and constitutive models for geomaterials"
        LANGUAGES C CXX)

set(MIXTURE_SOVERSION 0)

include(GNUInstallDirs)
include(GenerateExportHeader)
include(CMakePackageConfigHelpers)

add_library(mixture_objects OBJECT
  src/capi/status.cpp
  src/capi/guard.cpp
  src/capi/moduli.cpp
  src/capi/averages.cpp
  src/capi/evolution.cpp
  src/capi/effective_stress.cpp
  src/common/validate.cpp
  src/rules/gassmann.cpp
  src/rules/averages.cpp
  src/rules/volume_fraction.cpp
  src/rules/porosity.cpp
  src/rules/compression.cpp
  src/rules/effective_stress.cpp
  # --- material framework and simple models ---
  src/models/model.cpp
  src/models/parameters.cpp
  src/models/registry.cpp
  src/models/material.cpp
  src/models/objective_rotation.cpp
  src/models/numerical_tangent.cpp
  src/models/elasticity.cpp
  src/models/linear_elastic.cpp
  src/models/void_material.cpp
  src/models/von_mises.cpp
  src/models/drucker_prager.cpp
  src/models/newtonian_fluid.cpp
  src/models/granular_viscosity.cpp
  src/models/saturated_granular.cpp
  src/models/element_step.cpp
  src/capi/material.cpp
  src/capi/element_mixture.cpp
  # --- end material framework and simple models ---
  src/rules/reuss.cpp
  # --- hypoplasticity ---
  src/models/hypoplastic_parameters.cpp
  src/models/hypoplastic_rate.cpp
  src/models/intergranular_strain.cpp
  src/models/hypoplastic_substepping.cpp
  src/models/hypoplastic_tangent.cpp
  src/models/hypoplastic.cpp
  # --- end hypoplasticity ---
)
target_compile_features(mixture_objects PUBLIC cxx_std_20)
set_target_properties(mixture_objects PROPERTIES
  CXX_EXTENSIONS OFF
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
configure_file(include/mixture/mixture_version.h.in include/mixture/mixture_version.h @ONLY)
generate_export_header(mixture_objects
  BASE_NAME MIXTURE
  EXPORT_MACRO_NAME MIXTURE_API
  EXPORT_FILE_NAME include/mixture/mixture_export.h)
target_include_directories(mixture_objects
  PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR}/src)

if(DEFINED BUILD_SHARED_LIBS AND NOT BUILD_SHARED_LIBS)
  target_compile_definitions(mixture_objects PUBLIC MIXTURE_STATIC_DEFINE)
  add_library(mixture STATIC $<TARGET_OBJECTS:mixture_objects>)
  target_compile_definitions(mixture INTERFACE MIXTURE_STATIC_DEFINE)
else()
  target_compile_definitions(mixture_objects PRIVATE mixture_objects_EXPORTS)
  add_library(mixture SHARED $<TARGET_OBJECTS:mixture_objects>)
endif()
add_library(mixture::mixture ALIAS mixture)
# Hidden visibility keeps our own symbols local; the version script also
# keeps template instantiations from the standard library headers out of
# the dynamic symbol table, so the ABI is exactly the C API.
get_target_property(mixture_type mixture TYPE)
if(mixture_type STREQUAL "SHARED_LIBRARY" AND CMAKE_SYSTEM_NAME STREQUAL "Linux")
  target_link_options(mixture PRIVATE "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/cmake/mixture.map")
  set_property(TARGET mixture APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/mixture.map)
endif()
set_target_properties(mixture PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${MIXTURE_SOVERSION}
  EXPORT_NAME mixture)
target_include_directories(mixture PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

# Command-line tools on the public C API (mixture-element-test). Installed,
# they find the library next to them: bin/../lib.
if(APPLE)
  set(CMAKE_INSTALL_RPATH "@loader_path/../${CMAKE_INSTALL_LIBDIR}")
else()
  set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif()
add_subdirectory(tools)

install(TARGETS mixture EXPORT mixtureTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES
  include/mixture/mixture.h
  ${CMAKE_CURRENT_BINARY_DIR}/include/mixture/mixture_version.h
  ${CMAKE_CURRENT_BINARY_DIR}/include/mixture/mixture_export.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mixture)
# The Fortran module ships as source: .mod files are compiler-specific, so the
# caller compiles mixture.f90 with its own compiler.
install(FILES fortran/mixture.f90 DESTINATION ${CMAKE_INSTALL_DATADIR}/mixture/fortran)
install(FILES CHANGELOG.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
# The user reference (doc/*.md); the directory is read at install time, so a
# new page needs no re-configure.
install(DIRECTORY doc/ DESTINATION ${CMAKE_INSTALL_DOCDIR} FILES_MATCHING PATTERN "*.md")

set(MIXTURE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/mixture)
install(EXPORT mixtureTargets NAMESPACE mixture:: DESTINATION ${MIXTURE_CMAKE_DIR})
configure_package_config_file(cmake/mixtureConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/mixtureConfig.cmake
  INSTALL_DESTINATION ${MIXTURE_CMAKE_DIR}
  PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/mixtureConfigVersion.cmake
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMajorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/mixtureConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/mixtureConfigVersion.cmake
  DESTINATION ${MIXTURE_CMAKE_DIR})
# The prefix relative to the installed .pc file, right for a libdir of any depth
# (lib, lib64, lib/x86_64-linux-gnu).
file(RELATIVE_PATH PC_PREFIX_FROM_PCFILEDIR "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
string(REGEX REPLACE "/$" "" PC_PREFIX_FROM_PCFILEDIR "${PC_PREFIX_FROM_PCFILEDIR}")
configure_file(cmake/mixture.pc.in ${CMAKE_CURRENT_BINARY_DIR}/mixture.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/mixture.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
