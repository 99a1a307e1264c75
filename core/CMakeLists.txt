# The Qt-free core: dynamics, controllers, simulation, analysis. Eigen and the
# standard library only.
add_library(cranelab_core STATIC
  dynamics/crane_parameters.cpp
  dynamics/plant_model.cpp
  dynamics/paper_model.cpp
  dynamics/lagrange_model.cpp
  dynamics/friction.cpp
  dynamics/forward_dynamics.cpp
  dynamics/lu4.cpp
  dynamics/stiction.cpp
  dynamics/actuator.cpp
  control/gains.cpp
  control/parameter_schema.cpp
  control/controller.cpp
  control/controller_registry.cpp
  control/reduced_dynamics.cpp
  control/sliding_mode_controller.cpp
  control/sliding_mode_plugin.cpp
  control/bumpless_transfer.cpp
  control/zero_force_controller.cpp
  control/pid_controller.cpp
  control/linearization.cpp
  control/riccati.cpp
  control/lqr_controller.cpp
  control/stability.cpp
  control/controller_stability.cpp
  sim/plant.cpp
  sim/sensor_model.cpp
  sim/simulated_crane.cpp
  sim/closed_loop_step.cpp
  sim/closed_loop_simulation.cpp
  trajectory/reference_generator.cpp
  trajectory/scurve_profile.cpp
  trajectory/input_shaper.cpp
  analysis/metrics.cpp
  analysis/comparison.cpp
  analysis/paper_study.cpp
  analysis/paper_claims.cpp
  analysis/study_format.cpp
  analysis/move_metrics_accumulator.cpp
  analysis/run_events.cpp
  experiment/experiment.cpp
  experiment/experiment_sequencer.cpp
)
target_include_directories(cranelab_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cranelab_core PUBLIC Eigen3::Eigen)
# The files of a simulation step at -O3 in the optimised builds (RelWithDebInfo is -O2): 9 %
# fewer instructions per simulated step (callgrind on tests/bench/simulate_bench). It changes
# no result: without -ffast-math GCC keeps every floating-point operation and its order, and
# the baseline x86-64 has no FMA to contract into (tests/bench/simulate_speed.sh compares
# CSVs). Only these files, and not in the sanitizer builds: at -O3 under ASan the dense
# Eigen algebra of riccati.cpp and stability.cpp took minutes and GBs to compile.
if(NOT CRANELAB_SANITIZE AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  set_source_files_properties(
    dynamics/forward_dynamics.cpp dynamics/friction.cpp dynamics/lagrange_model.cpp
    dynamics/lu4.cpp dynamics/paper_model.cpp dynamics/plant_model.cpp dynamics/stiction.cpp
    dynamics/actuator.cpp sim/closed_loop_simulation.cpp sim/closed_loop_step.cpp sim/plant.cpp
    sim/simulated_crane.cpp control/sliding_mode_controller.cpp control/sliding_mode_plugin.cpp
    control/reduced_dynamics.cpp trajectory/reference_generator.cpp
    analysis/move_metrics_accumulator.cpp
    PROPERTIES COMPILE_OPTIONS "$<$<CONFIG:RelWithDebInfo,Release>:-O3>")
endif()
set_target_properties(cranelab_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The real-time runtime (control loop, estimator, telemetry, safety): cranelab_runtime.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/runtime/CMakeLists.txt)
  add_subdirectory(runtime)
endif()
