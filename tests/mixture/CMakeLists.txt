# GoogleTest suites of libmixture.
add_executable(mixture_capi_status_test capi_status_test.cpp)
target_link_libraries(mixture_capi_status_test PRIVATE mixture_objects GTest::gtest GTest::gtest_main)
gtest_discover_tests(mixture_capi_status_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;mixture")
