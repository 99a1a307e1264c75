# The serial backend of the hardware interface: the protocol of
# docs/serial-protocol.md over QSerialPort, driven from a port thread.
find_package(Qt6 REQUIRED COMPONENTS Core SerialPort)

add_library(cranelab_hal_serial STATIC
  wakeup_event.cpp
  serial_port_worker.cpp
  serial_backend.cpp
)
target_include_directories(cranelab_hal_serial PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(cranelab_hal_serial
  PUBLIC cranelab_core cranelab_protocol Qt6::Core
  PRIVATE Qt6::SerialPort)
set_target_properties(cranelab_hal_serial PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
