# The portable device core of the firmware (hal/firmware/core): the host build, for the
# unit tests in tests/firmware. The cross builds (hal/firmware/stm32f4, hal/firmware/qemu)
# compile the same sources, and hal/protocol's, with arm-none-eabi-g++.
add_library(cranelab_firmware_core STATIC device.cpp drive.cpp encoder.cpp)
target_include_directories(cranelab_firmware_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cranelab_firmware_core PUBLIC cranelab_protocol)
# The firmware's language: no exceptions, no RTTI (the host tests link it with GoogleTest,
# which needs neither from this library).
target_compile_options(cranelab_firmware_core PRIVATE -fno-exceptions -fno-rtti)
