find_package(Qt6 REQUIRED COMPONENTS Test Widgets)

add_executable(ui_widgets_test widgets_test.cpp)
target_link_libraries(ui_widgets_test PRIVATE cranelab_app Qt6::Test GTest::gtest)
target_include_directories(ui_widgets_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(ui_widgets_test DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS ui ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
