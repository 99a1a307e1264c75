# Backends of the hardware interface (core/runtime/hardware_interface.h).
foreach(part protocol sim serial emulator factory firmware)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
