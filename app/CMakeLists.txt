# Entry points and wiring.
#   cranelab_cli   everything the headless commands need (Qt Core; no widgets, no OSG)
#   cranelab_app   cranelab_cli plus the GUI; tests link it to call any of it
#   cranelab       main(): the headless commands; `cranelab gui` executes cranelab-gui
#   cranelab-gui   the operator window (installed in libexec: not a command of its own)
#   cranelab-report  `cranelab report` (libexec too): the paper study's report, whose
#                  figures need Qt GUI
# Why two executables: linking Qt Widgets, Charts and OpenSceneGraph into the one that runs
# `simulate` cost every command ~25 ms of dynamic linking before main() (a fifth of
# `simulate --duration 300`); exec() keeps the process, its signals and its exit status.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Widgets)
include(GNUInstallDirs)
# `cranelab export --to mat`: libmatio (Debian libmatio-dev) writes the MAT files; zlib checks
# them before they replace anything (libmatio does not check its own writes).
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
find_package(ZLIB REQUIRED)

add_library(cranelab_cli STATIC
  cli/argument_parser.cpp
  cli/command_dispatch.cpp
  cli/compare_command.cpp
  cli/controller_options.cpp
  cli/helper_program.cpp
  cli/params_command.cpp
  cli/run_command.cpp
  cli/simulate_command.cpp
  cli/simulation_summary.cpp
  config/json_file.cpp
  config/gains_json.cpp
  config/experiment_json.cpp
  config/parameters_json.cpp
  config/resource_paths.cpp
  output/atomic_file.cpp
  output/generated_part.cpp
  output/report_json.cpp
  output/experiment_events_json.cpp
  output/row_file.cpp
  output/trajectory_csv.cpp
  recording/recording_file.cpp
  recording/replay_loader.cpp
  recording/run_recorder.cpp
  session/runtime_session.cpp
  session/session_simulator_controls.cpp
  session/session_experiment_controls.cpp
  signals/stop_signals.cpp
)
target_include_directories(cranelab_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cranelab_cli PUBLIC cranelab_core cranelab_runtime cranelab_hal_factory
                                          cranelab_ui_runtime_link Qt6::Core)
target_compile_definitions(cranelab_cli PRIVATE CRANELAB_VERSION="${PROJECT_VERSION}")
add_library(cranelab_app STATIC
  gui/drawing_ab_benchmark.cpp
  gui/gui_app.cpp
  gui/preset_io.cpp
)
target_link_libraries(cranelab_app PUBLIC cranelab_cli cranelab_ui cranelab_ui_view3d Qt6::Widgets)
target_compile_definitions(cranelab_app PRIVATE CRANELAB_VERSION="${PROJECT_VERSION}")

add_executable(cranelab-gui gui/gui_main.cpp)
target_link_libraries(cranelab-gui PRIVATE cranelab_app)

# Where `cranelab gui` finds cranelab-gui: next to cranelab (the build tree), else
# bin/<this>/cranelab-gui (installed: /usr/bin/../libexec/cranelab/cranelab-gui).
set(CRANELAB_GUI_LIBEXEC_DIR ${CMAKE_INSTALL_LIBEXECDIR}/cranelab)
set(CRANELAB_GUI_LIBEXEC_DIR ${CRANELAB_GUI_LIBEXEC_DIR} PARENT_SCOPE)
file(RELATIVE_PATH gui_from_bindir ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_PREFIX}/${CRANELAB_GUI_LIBEXEC_DIR})

add_executable(cranelab main.cpp gui/gui_launcher.cpp)
target_link_libraries(cranelab PRIVATE cranelab_cli)
target_compile_definitions(cranelab PRIVATE CRANELAB_GUI_FROM_BINDIR="${gui_from_bindir}")
add_dependencies(cranelab cranelab-gui)

# `cranelab report` (cli/report_command.h) executes cranelab-report, found where cranelab-gui
# is (cli/helper_program.h). Qt GUI draws its PNGs (QImage, QPainter, fonts) and is linked
# here only: in cranelab it would load with every command (+5 ms of start-up measured on a
# Qt Core probe with and without Qt GUI). ui/plots/nice_ticks.cpp is compiled in for its
# axis ticks: cranelab_ui, its library, links Qt Widgets.
find_package(Qt6 6.4 REQUIRED COMPONENTS Gui)
set_property(SOURCE cli/helper_program.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             CRANELAB_LIBEXEC_FROM_BINDIR="${gui_from_bindir}")
add_library(cranelab_report STATIC
  cli/report_command.cpp
  report/plot_scene.cpp
  report/report_data_json.cpp
  report/report_html.cpp
  report/scene_painter.cpp
  report/study_figures.cpp
  report/study_tables.cpp
  report/svg_writer.cpp
  ${PROJECT_SOURCE_DIR}/ui/plots/nice_ticks.cpp
)
target_link_libraries(cranelab_report PUBLIC cranelab_cli Qt6::Gui)
target_compile_definitions(cranelab_report PRIVATE CRANELAB_VERSION="${PROJECT_VERSION}")
add_executable(cranelab-report report/report_main.cpp)
target_link_libraries(cranelab-report PRIVATE cranelab_report)
add_dependencies(cranelab cranelab-report)

# `cranelab export` executes cranelab-export, found the same way: libmatio brings HDF5, curl
# and GnuTLS, which in cranelab would load with every command (most of its start-up).
add_library(cranelab_export STATIC cli/export_command.cpp)
target_link_libraries(cranelab_export PUBLIC cranelab_cli PRIVATE PkgConfig::MATIO ZLIB::ZLIB)
target_compile_definitions(cranelab_export PRIVATE CRANELAB_VERSION="${PROJECT_VERSION}")
add_executable(cranelab-export export/export_main.cpp)
target_link_libraries(cranelab-export PRIVATE cranelab_export)
add_dependencies(cranelab cranelab-export)
