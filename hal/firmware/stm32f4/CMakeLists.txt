# The Nucleo-F446RE image (STM32F446RE: 512 KiB flash, 128 KiB SRAM). No heap: the
# device core never allocates. Part of the cross build (hal/firmware/cross).
firmware_image(cranelab-fw-f446re 512K 128K 8K 0 ${CMAKE_CURRENT_SOURCE_DIR}/nucleo_f446re.cpp)
