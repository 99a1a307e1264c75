# cranelab-emulator: the device side of the serial protocol on a pseudo-terminal,
# with the simulated crane behind it. POSIX and the standard library only.
add_library(cranelab_emulator_lib STATIC
  emulator_options.cpp
  pseudo_terminal.cpp
  emulated_device.cpp
  fault_injector.cpp
  delay_line.cpp
  emulator_loop.cpp
  gap_histogram.cpp
)
target_include_directories(cranelab_emulator_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cranelab_emulator_lib PUBLIC cranelab_protocol cranelab_core util)

add_executable(cranelab-emulator main.cpp)
target_link_libraries(cranelab-emulator PRIVATE cranelab_emulator_lib)
