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

# The serial link's part of issue 8 lives in hal_tests; run those cases in this group too:
# device text escaped (a firmware text with ESC/CR/LF), a closed pty as "device closed
# (hang-up)", a stream of invalid bytes as "no valid frame", a forged sequence number.
add_test(NAME integrity.serial_link_messages
         COMMAND hal_tests --gtest_filter=PrintableDeviceText.*:*VersionMismatchShowsTheFirmwareTextEscaped:*ConnectedLinkNamesTheDeviceWithItsTextEscaped:*AKilledDeviceIsReportedAsAHangUp:*ADeviceSendingOnlyGarbageHasNoValidFrame:*ALinkThatTurnsToGarbageHasNoValidFrame:*AForgedJumpIsAResyncNotBillionsOfLostFrames)
set_tests_properties(integrity.serial_link_messages PROPERTIES LABELS integrity TIMEOUT 120)
