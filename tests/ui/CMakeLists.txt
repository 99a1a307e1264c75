find_package(Qt6 REQUIRED COMPONENTS Test Widgets Svg)

add_executable(ui_widgets_test widgets_test.cpp)
target_link_libraries(ui_widgets_test PRIVATE cranelab_app Qt6::Test GTest::gtest)
target_include_directories(ui_widgets_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(ui_widgets_test DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS ui ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

add_executable(ui_main_window_test main_window_test.cpp)
target_link_libraries(ui_main_window_test PRIVATE cranelab_app Qt6::Test GTest::gtest)
target_include_directories(ui_main_window_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(ui_main_window_test DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS ui ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# The whole window with GL: under xvfb-run (the screenshot lands in this build folder).
add_executable(ui_window_test window_xvfb_test.cpp ${PROJECT_SOURCE_DIR}/tests/hal/emulator_process.cpp)
target_link_libraries(ui_window_test PRIVATE cranelab_app Qt6::Test GTest::gtest)
target_include_directories(ui_window_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/hal)
target_compile_definitions(ui_window_test PRIVATE CRANELAB_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}"
                           CRANELAB_EMULATOR_PATH="$<TARGET_FILE:cranelab-emulator>")
add_dependencies(ui_window_test cranelab-emulator)
add_test(NAME ui.window_under_xvfb
         COMMAND xvfb-run -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:ui_window_test>)
set_tests_properties(ui.window_under_xvfb PROPERTIES LABELS "ui;gl" TIMEOUT 120 RUN_SERIAL TRUE
                     ENVIRONMENT "QT_QPA_PLATFORM=xcb")
# The same window on a laptop's 1366×768 screen: E-stop, Move and the four plots on screen.
add_test(NAME ui.window_fits_a_laptop_screen
         COMMAND xvfb-run -a -s "-screen 0 1366x768x24" $<TARGET_FILE:ui_window_test>
                 --gtest_filter=*FitsALaptopScreen*)
set_tests_properties(ui.window_fits_a_laptop_screen PROPERTIES LABELS "ui;gl" TIMEOUT 120
                     RUN_SERIAL TRUE ENVIRONMENT "QT_QPA_PLATFORM=xcb")

# The live plots offscreen: history, gestures, readout, ticks, stale samples, exports (the
# rendered panel, paused, zoomed, with the cursor readout, lands in this build folder).
add_executable(ui_plots_test plots_test.cpp plot_layers_test.cpp)
target_link_libraries(ui_plots_test PRIVATE cranelab_ui Qt6::Svg Qt6::Test GTest::gtest)
target_compile_definitions(ui_plots_test PRIVATE CRANELAB_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(ui_plots_test DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS ui ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# The tuning panel alone (offscreen): stability verdict and layer check, held-back sets on
# hardware, presets with their controller, knobs, set-points. Screenshots land in this
# build folder.
add_executable(ui_tuning_test tuning_test.cpp)
target_link_libraries(ui_tuning_test PRIVATE cranelab_app Qt6::Test GTest::gtest)
target_compile_definitions(ui_tuning_test PRIVATE CRANELAB_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}"
                                                  CRANELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(ui_tuning_test DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS ui ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# The experiment workbench on the real session and simulator, offscreen (no GL): the
# Experiment panel (a run to its end, the same events as the offline runner, an abort, a bad
# file, a refusal) and the replay of a recording. The panel of a running experiment and the
# replaying window land in this build folder.
add_executable(ui_experiment_test experiment_panel_test.cpp replay_test.cpp runs_panel_test.cpp)
target_link_libraries(ui_experiment_test PRIVATE cranelab_app Qt6::Test GTest::gtest)
target_include_directories(ui_experiment_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(ui_experiment_test PRIVATE CRANELAB_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}"
                                                      CRANELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(ui_experiment_test DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS ui RUN_SERIAL TRUE ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# The sliding-mode view offscreen: its data model, band and line following ε and λ1 (also
# from the tuning panel in the window), a thin layer's chattering on the core simulation and
# what the view draws of it, and a replay's window at the slider's time. Its images (ε 2 and
# ε 0.001, the replaying window) land in this build folder.
add_executable(ui_sliding_mode_test sliding_mode_view_test.cpp)
target_link_libraries(ui_sliding_mode_test PRIVATE cranelab_app Qt6::Test GTest::gtest)
target_include_directories(ui_sliding_mode_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(ui_sliding_mode_test PRIVATE CRANELAB_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(ui_sliding_mode_test DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS ui ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# The window with the Sliding mode dock shown during a move on the simulator, under Xvfb (real
# GL): the screenshot sliding-mode-window.png lands in this build folder.
add_executable(ui_sliding_mode_window_test sliding_mode_window_test.cpp)
target_link_libraries(ui_sliding_mode_window_test PRIVATE cranelab_app Qt6::Test GTest::gtest)
target_compile_definitions(ui_sliding_mode_window_test PRIVATE CRANELAB_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_test(NAME ui.sliding_mode_window_under_xvfb
         COMMAND xvfb-run -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:ui_sliding_mode_window_test>)
set_tests_properties(ui.sliding_mode_window_under_xvfb PROPERTIES LABELS "ui;gl" TIMEOUT 120
                     RUN_SERIAL TRUE ENVIRONMENT "QT_QPA_PLATFORM=xcb")

# Replay and overlay in the real window under Xvfb (GL): the screenshot
# replay-overlay-xvfb.png lands in this build folder.
add_test(NAME ui.replay_overlay_under_xvfb
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/replay_xvfb_test.sh $<TARGET_FILE:cranelab>
                 ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(ui.replay_overlay_under_xvfb PROPERTIES LABELS "ui;gl" TIMEOUT 240
                     RUN_SERIAL TRUE)

# The ghost crane in the window (docs/gui.md 11.2): offscreen, the Simulator panel's switch,
# the ghost samples and the dashed series; under Xvfb (real GL) also the 3D ghost, and the
# screenshot ghost-window.png (SMC main, ISMC ghost) lands in this build folder.
find_package(Qt6 REQUIRED COMPONENTS Charts)
add_executable(ui_ghost_window_test ghost_window_test.cpp)
target_link_libraries(ui_ghost_window_test PRIVATE cranelab_app Qt6::Charts Qt6::Test GTest::gtest)
target_compile_definitions(ui_ghost_window_test PRIVATE CRANELAB_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_test(NAME ui.ghost_window_offscreen
         COMMAND $<TARGET_FILE:ui_ghost_window_test> --gtest_filter=GhostWindow.*)
set_tests_properties(ui.ghost_window_offscreen PROPERTIES LABELS ui TIMEOUT 60 RUN_SERIAL TRUE
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
add_test(NAME ui.ghost_window_under_xvfb
         COMMAND xvfb-run -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:ui_ghost_window_test>
                 --gtest_filter=GhostWindowUnderXvfb.*)
set_tests_properties(ui.ghost_window_under_xvfb PROPERTIES LABELS "ui;gl" TIMEOUT 120
                     RUN_SERIAL TRUE ENVIRONMENT "QT_QPA_PLATFORM=xcb")
