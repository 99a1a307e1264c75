# Wire protocol of the serial link (docs/serial-protocol.md): C++20 and the
# standard library only, so the same sources can go into device firmware.
add_library(cranelab_protocol STATIC
  crc.cpp
  cobs.cpp
  frames.cpp
  encoder_scale.cpp
  stream_decoder.cpp
  link_statistics.cpp
  printable_text.cpp
)
target_include_directories(cranelab_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_features(cranelab_protocol PUBLIC cxx_std_20)
set_target_properties(cranelab_protocol PROPERTIES POSITION_INDEPENDENT_CODE ON)
