# Script mode (cmake -P): install, configure the consumer project against the
# installed prefix only, build it and run its tests. Fails on the first error.
foreach(var BUILD_DIR PREFIX CONSUMER_SOURCE CONSUMER_BUILD GENERATOR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "RunConsumers.cmake needs -D${var}=...")
  endif()
endforeach()

function(run)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE result)
  if(NOT result EQUAL 0)
    string(REPLACE ";" " " command "${ARGV}")
    message(FATAL_ERROR "consumer test step failed (${result}): ${command}")
  endif()
endfunction()

file(REMOVE_RECURSE ${PREFIX} ${CONSUMER_BUILD})
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX})
# Sanitizer flags of the main build must not leak into the consumers, and
# the consumers must find nothing but the installed prefix.
set(ENV{CFLAGS} "")
set(ENV{CXXFLAGS} "")
set(ENV{FFLAGS} "")
set(ENV{PKG_CONFIG_PATH} "${PREFIX}/lib/pkgconfig:${PREFIX}/lib/x86_64-linux-gnu/pkgconfig")
run(${CMAKE_COMMAND} -S ${CONSUMER_SOURCE} -B ${CONSUMER_BUILD} -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${CONSUMER_BUILD})
run(${CMAKE_CTEST_COMMAND} --test-dir ${CONSUMER_BUILD} --output-on-failure)
