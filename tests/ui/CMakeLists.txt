find_package(Qt6 REQUIRED COMPONENTS Test Widgets)

add_executable(ui_widgets_test widgets_test.cpp)
target_link_libraries(ui_widgets_test PRIVATE cranelab_app Qt6::Test GTest::gtest)
target_include_directories(ui_widgets_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(ui_widgets_test DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS ui ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# The whole window with GL: under xvfb-run (the screenshot lands in this build folder).
add_executable(ui_window_test window_xvfb_test.cpp)
target_link_libraries(ui_window_test PRIVATE cranelab_app Qt6::Test GTest::gtest)
target_compile_definitions(ui_window_test PRIVATE CRANELAB_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_test(NAME ui.window_under_xvfb
         COMMAND xvfb-run -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:ui_window_test>)
set_tests_properties(ui.window_under_xvfb PROPERTIES LABELS "ui;gl" TIMEOUT 120 RUN_SERIAL TRUE
                     ENVIRONMENT "QT_QPA_PLATFORM=xcb")
