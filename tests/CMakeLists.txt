include(GoogleTest)
add_executable(lintel_tests
  core/test_plane.cpp
)
target_link_libraries(lintel_tests PRIVATE lintel GTest::gtest_main)
lintel_warnings(lintel_tests)
gtest_discover_tests(lintel_tests DISCOVERY_TIMEOUT 60)
