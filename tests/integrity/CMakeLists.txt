# Issue 8's integrity group (ctest -L integrity): recordings never lost in silence, inputs
# that crashed or hung CraneLab, signals. Each test here failed on the code before it.
find_package(Qt6 REQUIRED COMPONENTS Test Widgets)

add_executable(integrity_tests integrity_test.cpp)
target_link_libraries(integrity_tests PRIVATE cranelab_app Qt6::Test GTest::gtest)
gtest_discover_tests(integrity_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX integrity.
                     PROPERTIES LABELS integrity ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

add_test(NAME integrity.cli_and_signals
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_integrity_test.sh $<TARGET_FILE:cranelab>)
set_tests_properties(integrity.cli_and_signals PROPERTIES LABELS integrity TIMEOUT 300)
