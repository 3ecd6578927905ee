# External consumers of the INSTALLED libraries: configured on its own with
#   cmake -S tests/consumer -B b -DCMAKE_PREFIX_PATH=<install prefix>
# It sees nothing of the source tree: only find_package and pkg-config.
cmake_minimum_required(VERSION 3.25)
project(vof_consumers LANGUAGES C Fortran)

find_package(vof 0.2 CONFIG REQUIRED)
find_package(mixture 0.1 CONFIG REQUIRED)
enable_testing()
# libm for the C programs' exp, log, pow (part of libc on some systems).
find_library(MATH_LIBRARY m)
if(NOT MATH_LIBRARY)
  set(MATH_LIBRARY "")
endif()

# A plain C99 program, compiled as strictly as a cautious caller would.
add_executable(c_consumer c_consumer.c c_consumer_materials.c)
target_link_libraries(c_consumer PRIVATE vof::vof mixture::mixture ${MATH_LIBRARY})
set_target_properties(c_consumer PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(c_consumer PRIVATE -std=c99 -Wall -Wextra -pedantic -Werror)
add_test(NAME c_consumer COMMAND c_consumer)

# A Fortran 2008 program using the installed module sources.
add_executable(fortran_consumer ${VOF_FORTRAN_MODULE_SOURCE} ${MIXTURE_FORTRAN_MODULE_SOURCE}
  fortran_consumer_materials.f90 fortran_consumer.f90)
target_link_libraries(fortran_consumer PRIVATE vof::vof mixture::mixture)
target_compile_options(fortran_consumer PRIVATE -std=f2008 -Wall -Werror)
add_test(NAME fortran_consumer COMMAND fortran_consumer)

# The same C program built from pkg-config flags alone.
find_package(PkgConfig REQUIRED)
pkg_check_modules(VOF_PC REQUIRED IMPORTED_TARGET vof)
pkg_check_modules(MIXTURE_PC REQUIRED IMPORTED_TARGET mixture)
add_executable(c_consumer_pkgconfig c_consumer.c c_consumer_materials.c)
target_link_libraries(c_consumer_pkgconfig PRIVATE PkgConfig::VOF_PC PkgConfig::MIXTURE_PC ${MATH_LIBRARY})
target_compile_options(c_consumer_pkgconfig PRIVATE -std=c99 -Wall -Wextra -pedantic -Werror)
set_target_properties(c_consumer_pkgconfig PROPERTIES BUILD_RPATH "${VOF_PC_LIBDIR}")
add_test(NAME c_consumer_pkgconfig COMMAND c_consumer_pkgconfig)
