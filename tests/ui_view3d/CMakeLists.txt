# Tests of the 3-D crane view (ui/view3d). The rendering cases need a real X server: GL
# windows do not work on the offscreen platform. So ctest runs the executable under
# xvfb-run; the rendering cases QSKIP on "offscreen"/"minimal", the geometry cases run anywhere.
# The screenshots land in this folder of the build tree: view3d.png, view3d-rotated.png,
# view3d-reparented.png, view3d-screen.png, view3d-home-theta0.png (the default camera at θ = 0),
# view3d-stale.png (no signal).
find_package(Qt6 6.4 REQUIRED COMPONENTS Test Widgets OpenGL)
find_program(XVFB_RUN xvfb-run)

add_executable(ui_view3d_tests crane_view_3d_test.cpp)
target_link_libraries(ui_view3d_tests PRIVATE cranelab_ui_view3d Qt6::Test Qt6::Widgets Qt6::OpenGL)
target_compile_definitions(ui_view3d_tests PRIVATE
  CRANELAB_VIEW3D_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")

if(XVFB_RUN)
  add_test(NAME ui.view3d
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:ui_view3d_tests>)
  # Under Xvfb the xcb platform is the right one, whatever the caller's environment says.
  set_tests_properties(ui.view3d PROPERTIES ENVIRONMENT QT_QPA_PLATFORM=xcb)
else()
  message(STATUS "xvfb-run not found: ui.view3d runs offscreen and skips its rendering cases")
  add_test(NAME ui.view3d COMMAND ui_view3d_tests)
  set_tests_properties(ui.view3d PROPERTIES ENVIRONMENT QT_QPA_PLATFORM=offscreen)
endif()
set_tests_properties(ui.view3d PROPERTIES
  LABELS "ui;gl" TIMEOUT 120 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# MoveTracker (ui/session) is Qt-free: tested here with GoogleTest, from its own source file, so
# that the test needs neither Qt nor the GUI library.
add_executable(move_tracker_tests move_tracker_test.cpp ${PROJECT_SOURCE_DIR}/ui/session/move_tracker.cpp)
target_include_directories(move_tracker_tests PRIVATE ${PROJECT_SOURCE_DIR}/ui)
target_link_libraries(move_tracker_tests PRIVATE cranelab_runtime GTest::gtest_main)
gtest_discover_tests(move_tracker_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ui)
