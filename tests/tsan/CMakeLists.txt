# ThreadSanitizer build (tests/tsan/run_tsan.sh configures it into build-tsan/):
#   cmake -S tests/tsan -B build-tsan -DCMAKE_CXX_FLAGS=-fsanitize=thread ...
# A small wrapper project, so that the CraneLab tree stays untouched:
#  - the whole project in its core-only configuration (no Qt): core, runtime,
#    tests/runtime (runtime_tests, with the simulator backend);
#  - the Qt-free part of tests/hal as its own binary, hal_tsan_tests: the wire
#    protocol, the emulator's device logic and the port thread's latest-value slot.
# The serial backend tests (tests/hal/serial_backend_test.cpp) are not built here:
# see docs/testing.md ("ThreadSanitizer") for why TSan cannot check them.
cmake_minimum_required(VERSION 3.25)
project(CraneLabTsan LANGUAGES CXX)

get_filename_component(CRANELAB_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

set(CRANELAB_CORE_ONLY ON CACHE BOOL "Qt-free core only" FORCE)
set(CRANELAB_BENCHMARKS OFF CACHE BOOL "No benchmarks under TSan" FORCE)
set(CRANELAB_SANITIZE OFF CACHE BOOL "ASan/UBSan cannot be combined with TSan" FORCE)

# Found here, in the top directory, so that their imported targets are visible to
# everything below (the CraneLab tree and the HAL pieces added next to it).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
include(GoogleTest)
enable_testing()

add_subdirectory(${CRANELAB_ROOT} cranelab)

add_compile_options(-Wall -Wextra -Wpedantic)
add_subdirectory(${CRANELAB_ROOT}/hal/protocol hal/protocol)
add_subdirectory(${CRANELAB_ROOT}/hal/emulator hal/emulator)

set(hal_tests_dir ${CRANELAB_ROOT}/tests/hal)
add_executable(hal_tsan_tests
  ${hal_tests_dir}/protocol_test.cpp
  ${hal_tests_dir}/emulator_test.cpp
  ${hal_tests_dir}/latest_value_test.cpp
)
# latest_value.h is header-only (std::atomic), found as "serial/latest_value.h"
# through cranelab_protocol's include directory (hal/).
target_link_libraries(hal_tsan_tests PRIVATE cranelab_protocol cranelab_emulator_lib GTest::gtest_main)
gtest_discover_tests(hal_tsan_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS hal)

# Evidence for docs/testing.md: a Qt program with correct lock-free hand-off that
# TSan nevertheless reports once QProcess has started a child (run_tsan.sh --qt-probe).
# Built only on request, and only when Qt is there.
option(CRANELAB_TSAN_QT_PROBE "Build the Qt/TSan probe (tests/tsan/qt_probe.cpp)" OFF)
if(CRANELAB_TSAN_QT_PROBE)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core)
  add_executable(qt_tsan_probe qt_probe.cpp)
  target_link_libraries(qt_tsan_probe PRIVATE cranelab_runtime Qt6::Core)
endif()
