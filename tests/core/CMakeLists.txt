add_executable(core_tests
  dynamics_test.cpp
)
target_link_libraries(core_tests PRIVATE cranelab_core GTest::gtest_main)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)
