# GoogleTest suites of libvof. Each links the internal object library so it can
# test C++ internals as well as the C API. Labels "unit;vof": the directory
# label adds "vof", as gtest_discover_tests flattens a list-valued LABELS.
set_property(DIRECTORY PROPERTY LABELS vof)
function(vof_unit_test name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE vof_objects GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${VOF_INTERNAL_INCLUDE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit")
endfunction()

vof_unit_test(capi_status_test)
vof_unit_test(predicates_test)
vof_unit_test(polygon_area_test)
vof_unit_test(segment_intersection_test)
vof_unit_test(point_in_polygon_test)
vof_unit_test(halfplane_clip_test)
vof_unit_test(initialize_test)
# --- polygon Boolean operations ---
vof_unit_test(polygon_boolean_test)
find_package(CGAL REQUIRED)
vof_unit_test(polygon_boolean_oracle_test)
target_link_libraries(polygon_boolean_oracle_test PRIVATE CGAL::CGAL)
# CGAL's arrangement code performs a downcast that UBSan's vptr check flags
# (in CGAL, not in libvof); the oracle's own code keeps every other check.
target_compile_options(polygon_boolean_oracle_test PRIVATE -fno-sanitize=vptr)
# --- end polygon Boolean operations ---
# --- interface positioning ---
vof_unit_test(line_constant_test)
# --- end interface positioning ---
# --- Youngs reconstruction ---
vof_unit_test(youngs_test)
# --- end Youngs reconstruction ---
# --- second-order and multi-material reconstruction ---
vof_unit_test(nested_dissection_test)
vof_unit_test(elvira_test)
vof_unit_test(lvira_test)
vof_unit_test(straight_line_reproduction_test)
vof_unit_test(remap_adversarial_test)
target_compile_definitions(remap_adversarial_test PRIVATE VOF_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
# --- end second-order and multi-material reconstruction ---
# --- mesh topology ---
vof_unit_test(topology_test)
target_compile_definitions(topology_test PRIVATE VOF_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
vof_unit_test(mesh_conformity_test)
# --- end mesh topology ---
# --- propagation and remap ---
vof_unit_test(remap_moved_mesh_test)
vof_unit_test(remap_transport_test)
vof_unit_test(remap_materials_test)
vof_unit_test(remap_corner_transport_test)
vof_unit_test(remap_handle_lifetime_test)
vof_unit_test(coordinate_range_test)
vof_unit_test(remap_field_test)
vof_unit_test(remap_repair_test)
vof_unit_test(initialize_exact_test)
vof_unit_test(remap_transport_update_test)
# --- end propagation and remap ---

# The status string of any int passed from C (a C test: UBSan checks the library's side).
add_executable(vof_status_string_c_test status_string_c_test.c)
target_link_libraries(vof_status_string_c_test PRIVATE vof_objects)
set_target_properties(vof_status_string_c_test PROPERTIES LINKER_LANGUAGE CXX)
add_test(NAME CapiStatus.StatusStringOfAnyIntFromC COMMAND vof_status_string_c_test)
set_tests_properties(CapiStatus.StatusStringOfAnyIntFromC PROPERTIES LABELS "unit")
