# The operator GUI (Qt Widgets). Sub-libraries own their folders.
find_package(Qt6 6.4 REQUIRED COMPONENTS Gui Widgets OpenGL OpenGLWidgets Charts SerialPort Svg)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/view3d/CMakeLists.txt)
  add_subdirectory(view3d)  # cranelab_ui_view3d: the OpenSceneGraph crane view
endif()

# The GUI's way into the runtime (session/runtime_link.h, session/simulator_controls.h):
# interfaces only, implemented by app/session, which the headless `cranelab run` uses too,
# so it is a target of its own that pulls in no widget library.
add_library(cranelab_ui_runtime_link INTERFACE)
target_include_directories(cranelab_ui_runtime_link INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cranelab_ui_runtime_link INTERFACE cranelab_runtime)

add_library(cranelab_ui STATIC
  emergency_stop_keys.cpp
  main_window.cpp
  ui_settings.cpp
  panels/connection_panel.cpp
  panels/metrics_panel.cpp
  panels/recording_banner.cpp
  panels/run_controls.cpp
  panels/simulator_panel.cpp
  panels/experiment_panel.cpp
  panels/replay_bar.cpp
  panels/runs_panel.cpp
  plots/comparison_export.cpp
  plots/history_decimator.cpp
  plots/history_level.cpp
  plots/line_pieces.cpp
  plots/live_plot_panel.cpp
  plots/min_max_decimator.cpp
  plots/nice_ticks.cpp
  plots/painted_axes.cpp
  plots/phase_portrait_plot.cpp
  plots/pixel_simplifier.cpp
  plots/plot_export.cpp
  plots/plot_view_state.cpp
  plots/qt_charts_time_plot.cpp
  plots/series_layer.cpp
  plots/tick_grid.cpp
  plots/shortcut_priority.cpp
  plots/signal_history.cpp
  plots/sliding_mode_trace.cpp
  plots/sliding_mode_view.cpp
  plots/sliding_surface_plot.cpp
  plots/time_plot.h
  session/move_tracker.cpp
  session/run_comparison.cpp
  session/runtime_link.h
  tuning/gain_knob.cpp
  tuning/parameter_grid.cpp
  tuning/preset.h
  tuning/reference_box.cpp
  tuning/stability_indicator.cpp
  tuning/tuning_panel.cpp
)
target_include_directories(cranelab_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cranelab_ui
  PUBLIC cranelab_runtime Qt6::Widgets
  PRIVATE cranelab_ui_view3d Qt6::Charts Qt6::SerialPort Qt6::Svg)
target_compile_definitions(cranelab_ui PRIVATE CRANELAB_VERSION="${PROJECT_VERSION}")
