# The QEMU image (netduinoplus2 = STM32F405RG: 1 MiB flash, 128 KiB SRAM): the device core
# with the crane simulated on the chip in place of encoders and PWM. Part of the cross
# build (hal/firmware/cross). core/'s sources are compiled for the target from where they
# are; _DEFAULT_SOURCE makes newlib's <math.h> declare M_PI, which core/ uses.
find_path(FW_EIGEN_INCLUDE Eigen/Core PATHS ${EIGEN3_INCLUDE_DIR} /usr/include/eigen3 NO_CMAKE_FIND_ROOT_PATH)
set(core ${CRANELAB_SOURCE_DIR}/core)
add_library(fw_chip_sim STATIC
  ${core}/dynamics/crane_parameters.cpp
  ${core}/dynamics/plant_model.cpp
  ${core}/dynamics/paper_model.cpp
  ${core}/dynamics/lagrange_model.cpp
  ${core}/dynamics/friction.cpp
  ${core}/dynamics/forward_dynamics.cpp
  ${core}/dynamics/lu4.cpp
  ${core}/dynamics/stiction.cpp
  ${core}/dynamics/actuator.cpp
  ${core}/sim/plant.cpp
  ${core}/sim/sensor_model.cpp
  ${core}/sim/simulated_crane.cpp
  ${core}/sim/closed_loop_step.cpp
  ${core}/trajectory/reference_generator.cpp
  ${core}/trajectory/scurve_profile.cpp
  ${core}/trajectory/input_shaper.cpp
  ${CRANELAB_SOURCE_DIR}/hal/protocol/encoder_scale.cpp)
target_include_directories(fw_chip_sim PUBLIC ${core} ${FW_EIGEN_INCLUDE})
target_compile_definitions(fw_chip_sim PUBLIC _DEFAULT_SOURCE EIGEN_NO_DEBUG)
# core/ is the host's code: its warnings are its own.
target_compile_options(fw_chip_sim PRIVATE -O2 -w)

firmware_image(cranelab-fw-qemu 1024K 128K 8K 32K ${CMAKE_CURRENT_SOURCE_DIR}/netduinoplus2.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/atomic8.cpp)
target_link_libraries(cranelab-fw-qemu.elf PRIVATE fw_chip_sim)
