#!/usr/bin/env bash
# ThreadSanitizer build and run of the runtime tests and the Qt-free HAL tests.
#
# Configures tests/tsan (a wrapper project: CraneLab core-only, no Qt, plus the
# Qt-free HAL tests) with -fsanitize=thread into build-tsan/ next to the sources,
# builds runtime_tests and hal_tsan_tests and runs them; any data race (or other
# TSan report) fails the run (halt_on_error). Why the serial backend tests are not
# part of it: docs/testing.md.
#
#   tests/tsan/run_tsan.sh [--only runtime|hal] [--qt-probe] [GTEST_ARGS...]
#     --only runtime|hal   build and run just runtime_tests or hal_tsan_tests
#     --qt-probe           also build and run tests/tsan/qt_probe.cpp (needs Qt):
#                          shows TSan's false reports over Qt (expected to FAIL;
#                          informative only, does not change the exit status)
#     GTEST_ARGS           go to every test binary, e.g. --gtest_filter='LoopTiming.*'
# Environment: CRANELAB_TSAN_BUILD (build directory), JOBS (parallel jobs, default 1),
# TSAN_OPTIONS (appended to the defaults below).
set -euo pipefail

source_dir=$(cd "$(dirname "$0")/../.." && pwd)
project_dir=$source_dir/tests/tsan
build_dir=${CRANELAB_TSAN_BUILD:-$source_dir/build-tsan}
jobs=${JOBS:-1}

only=""
qt_probe=OFF
gtest_args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --only)
      [ $# -ge 2 ] || { echo "run_tsan: --only needs 'runtime' or 'hal'" >&2; exit 2; }
      case "$2" in
        runtime | hal) only=$2 ;;
        *) echo "run_tsan: --only '$2': expected 'runtime' or 'hal'" >&2; exit 2 ;;
      esac
      shift 2
      ;;
    --qt-probe) qt_probe=ON; shift ;;
    *) gtest_args+=("$1"); shift ;;
  esac
done

binaries=()
[ "$only" != hal ] && binaries+=(cranelab/tests/runtime/runtime_tests)
[ "$only" != runtime ] && binaries+=(hal_tsan_tests)
targets=()
for b in "${binaries[@]}"; do targets+=("$(basename "$b")"); done
[ "$qt_probe" = ON ] && targets+=(qt_tsan_probe)

# Until issue 8 this directory was a core-only build of the top-level project
# (tests/runtime/run_tsan.sh); CMake refuses a cache made for another source tree.
cache=$build_dir/CMakeCache.txt
if [ -f "$cache" ] && ! grep -qx "CMAKE_HOME_DIRECTORY:INTERNAL=$project_dir" "$cache"; then
  echo "run_tsan: $build_dir was configured for another source tree; reconfiguring it"
  rm -rf "$build_dir/CMakeCache.txt" "$build_dir/CMakeFiles"
fi

# ccache: the same hashing as setup.sh (paths relative to the source tree).
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$source_dir} CCACHE_NOHASHDIR=${CCACHE_NOHASHDIR:-1}

start=$(date +%s)
cmake -S "$project_dir" -B "$build_dir" \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS="-fsanitize=thread -fno-omit-frame-pointer" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" \
  -DCRANELAB_TSAN_QT_PROBE="$qt_probe"
cmake --build "$build_dir" -j "$jobs" --target "${targets[@]}"
built=$(date +%s)
echo "run_tsan: configured and built ${targets[*]} in $((built - start)) s"

export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 ${TSAN_OPTIONS:-}"
# Kernels with 32 bits of mmap randomisation break GCC 12's TSan runtime
# ("unexpected memory mapping"); running without address randomisation avoids it.
prefix=()
if command -v setarch > /dev/null; then
  prefix=(setarch "$(uname -m)" -R)
fi

for b in "${binaries[@]}"; do
  t0=$(date +%s)
  if ! "${prefix[@]}" "$build_dir/$b" "${gtest_args[@]}"; then
    echo "run_tsan: FAILED: $(basename "$b") (a test failed or ThreadSanitizer reported; see above)" >&2
    exit 1
  fi
  echo "run_tsan: $(basename "$b") passed without reports in $(($(date +%s) - t0)) s"
done

if [ "$qt_probe" = ON ]; then
  for mode in "" --spawn; do
    log=$build_dir/qt_tsan_probe${mode}.log
    status=0
    TSAN_OPTIONS="second_deadlock_stack=1" "${prefix[@]}" "$build_dir/qt_tsan_probe" $mode \
      > "$log" 2>&1 || status=$?
    ours=$(grep -c "SUMMARY: ThreadSanitizer.*spsc_ring.h" "$log" || true)
    all=$(grep -c "SUMMARY: ThreadSanitizer" "$log" || true)
    echo "run_tsan: qt_tsan_probe ${mode:-(no child)}: exit $status, $all TSan reports," \
      "$ours of them in spsc_ring.h (log: $log)"
  done
fi

echo "ThreadSanitizer: ${binaries[*]##*/} passed without reports (total $(($(date +%s) - start)) s)"
