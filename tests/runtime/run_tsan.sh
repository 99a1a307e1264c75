#!/usr/bin/env bash
# ThreadSanitizer build and run of the runtime tests.
#
# Configures a core-only build (no Qt, no benchmarks) with -fsanitize=thread in
# build-tsan/ next to the sources, builds runtime_tests and runs them; any data
# race fails the run (halt_on_error). Extra arguments go to the test binary, e.g.
#   tests/runtime/run_tsan.sh --gtest_filter='LoopTiming.*'
# Environment: CRANELAB_TSAN_BUILD (build directory), JOBS (make -j, default 1).
set -euo pipefail

source_dir=$(cd "$(dirname "$0")/../.." && pwd)
build_dir=${CRANELAB_TSAN_BUILD:-$source_dir/build-tsan}
jobs=${JOBS:-1}

cmake -S "$source_dir" -B "$build_dir" \
  -DCRANELAB_CORE_ONLY=ON \
  -DCRANELAB_BENCHMARKS=OFF \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS="-fsanitize=thread -fno-omit-frame-pointer" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread"
make -C "$build_dir" -j"$jobs" runtime_tests

export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 ${TSAN_OPTIONS:-}"
# Kernels with 32 bits of mmap randomisation break GCC 12's TSan runtime
# ("unexpected memory mapping"); running without address randomisation avoids it.
run=("$build_dir/tests/runtime/runtime_tests" "$@")
if command -v setarch > /dev/null; then
  run=(setarch "$(uname -m)" -R "${run[@]}")
fi
"${run[@]}"
echo "ThreadSanitizer: runtime_tests passed without reports"
