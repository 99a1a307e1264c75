# The crane's firmware (docs/firmware.md): the portable device core, built here for the
# host (its unit tests are tests/firmware), and the cross builds for the STM32F4 board
# (hal/firmware/stm32f4) and for QEMU's netduinoplus2 (hal/firmware/qemu), configured as a
# separate CMake project with the arm-none-eabi toolchain (hal/firmware/cmake/).
add_subdirectory(core)

option(CRANELAB_FIRMWARE "Cross-build the firmware images when arm-none-eabi-g++ is found" ON)
find_program(CRANELAB_ARM_GXX arm-none-eabi-g++)
set(CRANELAB_FIRMWARE_BUILD_DIR ${CMAKE_CURRENT_BINARY_DIR}/cross)
if(CRANELAB_FIRMWARE AND CRANELAB_ARM_GXX)
  # Does the toolchain have newlib and its libstdc++ (the headers of <array>, <variant>)?
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/probe.cpp "#include <variant>\n#include <cmath>\nint main(){}\n")
  execute_process(
    COMMAND ${CRANELAB_ARM_GXX} -mcpu=cortex-m4 -mthumb -std=c++20 -fsyntax-only
            ${CMAKE_CURRENT_BINARY_DIR}/probe.cpp
    RESULT_VARIABLE _fw_headers OUTPUT_QUIET ERROR_QUIET)
  if(NOT _fw_headers EQUAL 0)
    message(STATUS "firmware: ${CRANELAB_ARM_GXX} cannot compile C++20 with <variant> for a "
                   "Cortex-M4 (libnewlib-arm-none-eabi and libstdc++-arm-none-eabi-newlib "
                   "missing?): the firmware images are not built")
    set(CRANELAB_ARM_GXX "")
  endif()
endif()
if(CRANELAB_FIRMWARE AND CRANELAB_ARM_GXX)
  include(ExternalProject)
  ExternalProject_Add(cranelab_firmware_cross
    SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/cross
    BINARY_DIR ${CRANELAB_FIRMWARE_BUILD_DIR}
    CMAKE_ARGS
      -DCMAKE_TOOLCHAIN_FILE=${CMAKE_CURRENT_SOURCE_DIR}/cmake/arm-none-eabi.cmake
      -DCMAKE_BUILD_TYPE=MinSizeRel
      -DCRANELAB_SOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DEIGEN3_INCLUDE_DIR=${EIGEN3_INCLUDE_DIR}
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    USES_TERMINAL_BUILD ON)
  set(CRANELAB_FIRMWARE_IMAGES ON CACHE INTERNAL "")
  set(CRANELAB_FIRMWARE_QEMU_ELF ${CRANELAB_FIRMWARE_BUILD_DIR}/qemu/cranelab-fw-qemu.elf
      CACHE INTERNAL "")
  message(STATUS "firmware: cross build with ${CRANELAB_ARM_GXX} in ${CRANELAB_FIRMWARE_BUILD_DIR}")
elseif(NOT CRANELAB_FIRMWARE)
  set(CRANELAB_FIRMWARE_IMAGES OFF CACHE INTERNAL "")
  message(STATUS "firmware: CRANELAB_FIRMWARE is OFF: the firmware images and their QEMU "
                 "tests are skipped; the device core's host tests still run")
else()
  set(CRANELAB_FIRMWARE_IMAGES OFF CACHE INTERNAL "")
  message(STATUS "firmware: arm-none-eabi-g++ not found (Debian: gcc-arm-none-eabi "
                 "libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib): the firmware images "
                 "and their QEMU tests are skipped; the device core's host tests still run")
endif()
