# Host tests of the firmware's device core (hal/firmware/core) against a fake board, and
# the firmware end-to-end tests in QEMU (hal/firmware/qemu). ctest shows them as
# firmware.* with the label "firmware": `ctest -L firmware`.
add_executable(firmware_tests device_test.cpp drive_encoder_test.cpp)
# core/ only for the SensorFlag bits of runtime/hardware_interface.h (header only).
target_include_directories(firmware_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(firmware_tests PRIVATE cranelab_firmware_core Eigen3::Eigen GTest::gtest_main)
gtest_discover_tests(firmware_tests TEST_PREFIX "firmware." DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS firmware)

# End to end in QEMU: the firmware image of the cross build (hal/firmware/CMakeLists.txt)
# on netduinoplus2, driven by `cranelab run --backend serial:PTY`.
find_program(CRANELAB_QEMU_ARM qemu-system-arm)
find_package(Python3 COMPONENTS Interpreter)
if(CRANELAB_FIRMWARE_IMAGES AND CRANELAB_QEMU_ARM AND Python3_Interpreter_FOUND AND TARGET cranelab)
  # ctest name : qemu_e2e.py test
  foreach(test IN ITEMS e2e_ismc_reaches_target:ismc watchdog_after_host_killed:watchdog
                        reconnect_after_host_killed:reconnect)
    string(REPLACE ":" ";" parts ${test})
    list(GET parts 0 name)
    list(GET parts 1 mode)
    add_test(NAME firmware.${name}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/qemu_e2e.py ${mode}
                     --qemu ${CRANELAB_QEMU_ARM} --elf ${CRANELAB_FIRMWARE_QEMU_ELF}
                     --cranelab $<TARGET_FILE:cranelab>)
    set_tests_properties(firmware.${name} PROPERTIES LABELS "firmware;e2e" TIMEOUT 240
                         RUN_SERIAL TRUE)
  endforeach()
else()
  message(STATUS "firmware: the QEMU end-to-end tests are skipped (they need the firmware "
                 "images, qemu-system-arm and python3)")
endif()
