# libFuzzer targets (tests/fuzz/README.md): the case reader, the Gmsh
# reader, the polygon Booleans of vof.h and the material step of mixture.h.
# The preset "fuzz" compiles everything with -fsanitize=fuzzer-no-link
# (coverage for the fuzzer) plus ASan and UBSan; the targets link libFuzzer's
# main here. `cmake --build --preset fuzz` builds the target `fuzzers`: these
# four and the libraries they need, nothing else.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "MMALE_BUILD_FUZZERS needs clang (libFuzzer is part of clang's compiler-rt), "
                      "not ${CMAKE_CXX_COMPILER_ID}: configure with `cmake --preset fuzz`")
endif()

add_custom_target(fuzzers)
function(mmale_fuzzer name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_features(${name} PRIVATE cxx_std_20)
  add_dependencies(fuzzers ${name})
endfunction()

# The solver's readers live in the application library mmale_app.
mmale_fuzzer(fuzz_case_reader)
target_link_libraries(fuzz_case_reader PRIVATE mmale_app)
target_compile_definitions(fuzz_case_reader PRIVATE MMALE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
mmale_fuzzer(fuzz_gmsh_reader)
target_link_libraries(fuzz_gmsh_reader PRIVATE mmale_app)

# The libraries only through their C APIs.
mmale_fuzzer(fuzz_polygon_boolean)
target_link_libraries(fuzz_polygon_boolean PRIVATE vof::vof)
# The input of the material target is an element-test description
# (data/element_tests/README.md), read by mixture-element-test's own parser.
set(element_test_dir ${PROJECT_SOURCE_DIR}/libmixture/tools/element_test)
mmale_fuzzer(fuzz_material_step ${element_test_dir}/test_description.cpp)
target_include_directories(fuzz_material_step PRIVATE ${element_test_dir})
target_link_libraries(fuzz_material_step PRIVATE mixture::mixture)
