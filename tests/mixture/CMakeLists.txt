# GoogleTest suites of libmixture. Each links the internal object library so
# it can test C++ internals as well as the C API. Labels "unit;mixture": the
# directory label adds "mixture" to every test here, because
# gtest_discover_tests flattens a list-valued LABELS property.
set_property(DIRECTORY PROPERTY LABELS mixture)
function(mixture_unit_test name)
  add_executable(mixture_${name} ${name}.cpp)
  target_link_libraries(mixture_${name} PRIVATE mixture_objects GTest::gtest GTest::gtest_main)
  target_include_directories(mixture_${name} PRIVATE ${CMAKE_SOURCE_DIR}/libmixture/src ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(mixture_${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit")
endfunction()

mixture_unit_test(capi_status_test)
# --- mixture rules ---
mixture_unit_test(validation_test)
mixture_unit_test(moduli_test)
mixture_unit_test(averages_test)
mixture_unit_test(volume_fraction_test)
mixture_unit_test(porosity_compression_test)
mixture_unit_test(effective_stress_test)
mixture_unit_test(capi_rules_test)
# --- end mixture rules ---
# --- material framework and simple models ---
mixture_unit_test(material_capi_test)
mixture_unit_test(elastic_models_test)
mixture_unit_test(plasticity_test)
mixture_unit_test(tangent_test)
mixture_unit_test(saturated_granular_test)
mixture_unit_test(element_mixture_test)
mixture_unit_test(element_step_test)
mixture_unit_test(project_state_test)
mixture_unit_test(inadmissible_state_test)
# --- end material framework and simple models ---
#
# --- hypoplasticity ---
mixture_unit_test(hypoplastic_test)
mixture_unit_test(hypoplastic_triaxial_test)
mixture_unit_test(hypoplastic_integration_test)
mixture_unit_test(hypoplastic_intergranular_test)
mixture_unit_test(hypoplastic_capi_test)
# The element-test driver (libmixture/tools); added here until
# libmixture/CMakeLists.txt adds the tools directory itself.
if(NOT TARGET mixture-element-test)
  add_subdirectory(${CMAKE_SOURCE_DIR}/libmixture/tools ${CMAKE_BINARY_DIR}/libmixture/tools)
endif()
mixture_unit_test(hypoplastic_element_driver_test)
add_dependencies(mixture_hypoplastic_element_driver_test mixture-element-test)
target_compile_definitions(mixture_hypoplastic_element_driver_test PRIVATE
  ELEMENT_TEST_DRIVER="$<TARGET_FILE:mixture-element-test>"
  ELEMENT_TESTS_DIR="${CMAKE_SOURCE_DIR}/data/element_tests"
  ELEMENT_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/element_tests")
# --- end hypoplasticity ---

# The status string of any int passed from C (a C test: UBSan checks the library's side).
add_executable(mixture_status_string_c_test status_string_c_test.c)
target_link_libraries(mixture_status_string_c_test PRIVATE mixture_objects)
set_target_properties(mixture_status_string_c_test PROPERTIES LINKER_LANGUAGE CXX)
add_test(NAME MixtureStatus.StatusStringOfAnyIntFromC COMMAND mixture_status_string_c_test)
set_tests_properties(MixtureStatus.StatusStringOfAnyIntFromC PROPERTIES LABELS "unit")
