# Tests of the real-time runtime (core/runtime) and the simulator backend (hal/sim).
# Qt-free, so they also build in the core-only configurations (sanitizers,
# tests/runtime/run_tsan.sh). hal/ is not part of those builds, so the simulator
# backend is added from here when nobody else has.
if(NOT TARGET cranelab_hal_sim)
  add_subdirectory(${PROJECT_SOURCE_DIR}/hal/sim ${CMAKE_BINARY_DIR}/hal/sim)
endif()

add_executable(runtime_tests
  spsc_ring_test.cpp
  state_estimator_test.cpp
  safety_supervisor_test.cpp
  parameter_exchange_test.cpp
  simulator_backend_test.cpp
  loop_commands_test.cpp
  recorded_run_test.cpp
  loop_faults_test.cpp
  loop_timing_test.cpp
  bumpless_switch_test.cpp
  no_allocation_test.cpp
  closed_loop_simulator_test.cpp
  controller_switch_test.cpp
  loop_experiment_test.cpp
  ghost_run_test.cpp
)
target_link_libraries(runtime_tests PRIVATE cranelab_hal_sim cranelab_runtime GTest::gtest_main)
gtest_discover_tests(runtime_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS runtime)

# Issue 10 section 2: ISMC with the payload mass x2 (live loop and offline plant).
add_executable(heavy_payload_tests heavy_payload_test.cpp)
target_link_libraries(heavy_payload_tests PRIVATE cranelab_hal_sim cranelab_runtime GTest::gtest_main)
gtest_discover_tests(heavy_payload_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS runtime)
