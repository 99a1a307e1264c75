# The firmware's cross build, a CMake project of its own (configured by
# hal/firmware/CMakeLists.txt with cmake/arm-none-eabi.cmake): the device core and
# hal/protocol's sources compiled for a Cortex-M4F, the STM32F4 board image and the
# QEMU netduinoplus2 image.
cmake_minimum_required(VERSION 3.25)
project(CraneLabFirmware C CXX ASM)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CRANELAB_SOURCE_DIR)
  get_filename_component(CRANELAB_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../../.. ABSOLUTE)
endif()
set(FW_DIR ${CRANELAB_SOURCE_DIR}/hal/firmware)
add_compile_options(-Wall -Wextra -Wpedantic)

# The device core with the protocol it speaks. hal/protocol's sources are compiled from
# where they are, not copied. Not printable_text.cpp (std::string: the host's) nor
# encoder_scale.cpp (doubles; only the QEMU image's chip simulation uses it).
add_library(fw_core STATIC
  ${FW_DIR}/core/device.cpp
  ${FW_DIR}/core/drive.cpp
  ${FW_DIR}/core/encoder.cpp
  ${CRANELAB_SOURCE_DIR}/hal/protocol/crc.cpp
  ${CRANELAB_SOURCE_DIR}/hal/protocol/cobs.cpp
  ${CRANELAB_SOURCE_DIR}/hal/protocol/frames.cpp
  ${CRANELAB_SOURCE_DIR}/hal/protocol/stream_decoder.cpp
  ${CRANELAB_SOURCE_DIR}/hal/protocol/link_statistics.cpp)
target_include_directories(fw_core PUBLIC ${FW_DIR}/core ${CRANELAB_SOURCE_DIR}/hal)

# The STM32F4 family's start-up, clock, UART and system calls, shared by both images.
set(FW_STM32F4_COMMON
  ${FW_DIR}/stm32f4/startup.cpp
  ${FW_DIR}/stm32f4/systick_clock.cpp
  ${FW_DIR}/stm32f4/uart.cpp
  ${FW_DIR}/stm32f4/syscalls.cpp)

# firmware_image(NAME FLASH RAM STACK MIN_HEAP SOURCES...): an ELF with its linker script,
# a map file, a .bin for st-flash, and arm-none-eabi-size's figures after the link.
function(firmware_image name flash ram stack min_heap)
  set(CRANELAB_FLASH_SIZE ${flash})
  set(CRANELAB_RAM_SIZE ${ram})
  set(CRANELAB_STACK_SIZE ${stack})
  set(CRANELAB_MIN_HEAP ${min_heap})
  configure_file(${FW_DIR}/stm32f4/stm32f4.ld.in ${CMAKE_CURRENT_BINARY_DIR}/${name}.ld @ONLY)
  add_executable(${name}.elf ${ARGN} ${FW_STM32F4_COMMON})
  target_include_directories(${name}.elf PRIVATE ${FW_DIR}/stm32f4)
  target_link_libraries(${name}.elf PRIVATE fw_core)
  target_link_options(${name}.elf PRIVATE
    -T${CMAKE_CURRENT_BINARY_DIR}/${name}.ld --specs=nano.specs
    -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/${name}.map -Wl,--print-memory-usage)
  set_target_properties(${name}.elf PROPERTIES LINK_DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/${name}.ld)
  add_custom_command(TARGET ${name}.elf POST_BUILD
    COMMAND ${CMAKE_OBJCOPY} -O binary $<TARGET_FILE:${name}.elf> ${CMAKE_CURRENT_BINARY_DIR}/${name}.bin
    COMMAND ${CMAKE_SIZE} $<TARGET_FILE:${name}.elf>
    VERBATIM)
endfunction()

add_subdirectory(${FW_DIR}/stm32f4 stm32f4)
if(EXISTS ${FW_DIR}/qemu/CMakeLists.txt)
  add_subdirectory(${FW_DIR}/qemu qemu)
endif()
