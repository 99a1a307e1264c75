# Entry points and wiring. cranelab_cli holds everything but main() so tests can call it.
add_library(cranelab_cli STATIC
  cli/argument_parser.cpp
  cli/command_dispatch.cpp
  cli/params_command.cpp
  cli/simulate_command.cpp
  cli/simulation_summary.cpp
  config/json_file.cpp
  config/gains_json.cpp
  config/parameters_json.cpp
  output/trajectory_csv.cpp
  output/report_json.cpp
)
target_include_directories(cranelab_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cranelab_cli PUBLIC cranelab_core Qt6::Core)
target_compile_definitions(cranelab_cli PRIVATE CRANELAB_VERSION="${PROJECT_VERSION}")

add_executable(cranelab main.cpp)
target_link_libraries(cranelab PRIVATE cranelab_cli)
