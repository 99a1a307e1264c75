# The real-time runtime: the control loop and what it needs (state estimator,
# telemetry ring, parameter exchange, safety supervisor). Eigen, the standard
# library and Threads only: no Qt, so it builds in the core-only configuration.
find_package(Threads REQUIRED)

add_library(cranelab_runtime STATIC
  fault.cpp
  state_estimator.cpp
  safety_supervisor.cpp
  parameter_exchange.cpp
  duration_histogram.cpp
  realtime_clock.cpp
  loop_status.cpp
  ghost_run.cpp
  loop_core.cpp
  control_loop.cpp
  recorded_run_figures.cpp
)
target_include_directories(cranelab_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(cranelab_runtime PUBLIC cranelab_core Threads::Threads)
set_target_properties(cranelab_runtime PROPERTIES POSITION_INDEPENDENT_CODE ON)
