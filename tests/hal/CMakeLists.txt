# Tests of the hardware abstraction layer: the wire protocol, the emulator's
# device logic, and the serial backend driven against cranelab-emulator over a
# real pseudo-terminal (so the emulator is built first).
add_executable(hal_tests
  qt_test_main.cpp
  protocol_test.cpp
  emulator_test.cpp
  emulator_process.cpp
  scripted_device.cpp
  latest_value_test.cpp
  serial_backend_test.cpp
  simulated_crane_agreement_test.cpp
  backend_factory_test.cpp
)
target_link_libraries(hal_tests PRIVATE
  cranelab_protocol cranelab_emulator_lib cranelab_hal_serial cranelab_hal_factory Qt6::Core
  GTest::gtest)
target_compile_definitions(hal_tests PRIVATE
  CRANELAB_EMULATOR_PATH="$<TARGET_FILE:cranelab-emulator>")
add_dependencies(hal_tests cranelab-emulator)
gtest_discover_tests(hal_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS hal)
