find_package(benchmark REQUIRED)

add_executable(core_bench core_bench.cpp)
target_link_libraries(core_bench PRIVATE cranelab_core benchmark::benchmark)

# --- runtime bench ---
add_executable(loop_bench loop_bench.cpp)
target_link_libraries(loop_bench PRIVATE cranelab_hal_sim cranelab_runtime)
# --- end runtime bench ---
