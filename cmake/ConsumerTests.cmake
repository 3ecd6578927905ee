# Registers the consumer test: install this build into a scratch prefix, then
# configure, build and run tests/consumer against that prefix alone, as an
# external hydrocode would (C99 via find_package and pkg-config, Fortran 2008).
set(MMALE_CONSUMER_PREFIX ${CMAKE_BINARY_DIR}/consumer-prefix)
set(MMALE_CONSUMER_BUILD ${CMAKE_BINARY_DIR}/consumer-build)
add_test(NAME consumer_install_and_link
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DPREFIX=${MMALE_CONSUMER_PREFIX}
    -DCONSUMER_SOURCE=${CMAKE_SOURCE_DIR}/tests/consumer
    -DCONSUMER_BUILD=${MMALE_CONSUMER_BUILD}
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_SOURCE_DIR}/cmake/RunConsumers.cmake)
set_tests_properties(consumer_install_and_link PROPERTIES LABELS "consumer" TIMEOUT 600)
