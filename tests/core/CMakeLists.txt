add_executable(core_tests
  dynamics_test.cpp
  friction_mode_test.cpp
  controller_test.cpp
  stability_test.cpp
  simulation_test.cpp
  simulated_crane_test.cpp
  metrics_test.cpp
  rigid_body_terms_test.cpp
  move_metrics_accumulator_test.cpp
  reproduction_test.cpp
  trajectory_test.cpp
  experiment_sequencer_test.cpp
)
target_link_libraries(core_tests PRIVATE cranelab_core GTest::gtest_main)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

# The pid and lqr controllers (their own executable: tests/core/pid_lqr_test.cpp).
add_executable(pid_lqr_tests pid_lqr_test.cpp)
target_link_libraries(pid_lqr_tests PRIVATE cranelab_core GTest::gtest_main)
gtest_discover_tests(pid_lqr_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

# docs/comparison.md: the orderings it states, on the offline runs it tabulates.
add_executable(comparison_tests comparison_test.cpp)
target_link_libraries(comparison_tests PRIVATE cranelab_core GTest::gtest_main)
gtest_discover_tests(comparison_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)
