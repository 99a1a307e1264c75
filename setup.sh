#!/usr/bin/env bash
# CraneLab set-up on Debian 12: installs the Debian packages the project needs,
# builds, then either starts the program or runs the whole test suite.
#   ./setup.sh run [cranelab arguments...]   install, build, start cranelab
#   ./setup.sh test                          install, build, run every test (ctest),
#                                            then the core tests under ASan/UBSan, the
#                                            runtime and Qt-free HAL tests under TSan, and
#                                            48 s of fuzzing (docs/testing.md)
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(cmake g++ make ccache pkg-config libeigen3-dev
  qt6-base-dev qt6-charts-dev qt6-serialport-dev qt6-svg-dev libqt6opengl6-dev libopenscenegraph-dev
  libgtest-dev libbenchmark-dev xvfb xauth libgl1-mesa-dri imagemagick socat
  librsvg2-bin help2man dpkg-dev file desktop-file-utils appstream debootstrap
  clang libclang-rt-14-dev libmatio-dev zlib1g-dev python3-scipy
  gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm)
JOBS=$(nproc)

as_root() { if [ "$(id -u)" = 0 ]; then "$@"; else sudo "$@"; fi; }

install_packages() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then
    echo "setup: all ${#PACKAGES[@]} Debian packages present"
    return
  fi
  echo "setup: installing ${missing[*]}"
  as_root apt-get update
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${PACKAGES[@]}"
}

# What `./setup.sh test` leaves in the tree: build/, build-asan/, build-tsan/, build-fuzz/ and
# the package test's Debian root came to 6.4 GB in a fresh clone (du -sh, 2026-12-16), plus
# ccache's cache (at most 5 GB) and the tests' temporary files. A full disk stops the
# compiler with "No space left on device" well into the run: say so at the start.
check_free_space() {  # check_free_space NEED_GB DIR...
  local need_kb=$(($1 * 1024 * 1024)) dir free_kb
  shift
  for dir in "$@"; do
    free_kb=$(df -Pk "$dir" 2>/dev/null | awk 'NR == 2 {print $4}')
    [ -n "$free_kb" ] || continue
    if [ "$free_kb" -lt "$need_kb" ]; then
      echo "setup: warning: only $((free_kb / 1024)) MB free on the file system of $dir;" \
           "the test run needs about $(($need_kb / 1024 / 1024)) GB there. Free space first, or the" \
           "build will fail with 'No space left on device'." >&2
    fi
  done
}

build() {  # build DIR [cmake options...]
  local dir=$1
  shift
  # ccache hits across clones in other folders (CI builds a fresh clone): hash paths
  # relative to the source tree, not the absolute build directory.
  export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@"
  cmake --build "$dir" -j "$JOBS"
}

case "${1:-}" in
  run)
    shift
    install_packages
    build build
    exec ./build/app/cranelab "$@"
    ;;
  test)
    check_free_space 8 . "${TMPDIR:-/tmp}"
    install_packages
    build build
    ctest --test-dir build --output-on-failure -j "$JOBS"
    # The Qt-free core and runtime once more under AddressSanitizer and UBSan.
    build build-asan -DCRANELAB_CORE_ONLY=ON -DCRANELAB_SANITIZE=ON -DCRANELAB_BENCHMARKS=OFF
    ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
      ctest --test-dir build-asan --output-on-failure -j "$JOBS"
    # The runtime tests and the Qt-free HAL tests under ThreadSanitizer (build-tsan/).
    JOBS=$JOBS bash tests/tsan/run_tsan.sh
    # The frame decoder and the JSON loaders under libFuzzer, 48 s in all (build-fuzz/).
    JOBS=$JOBS bash tests/fuzz/run_fuzz.sh
    ;;
  *)
    echo "usage: ./setup.sh run [cranelab arguments...] | ./setup.sh test" >&2
    exit 2
    ;;
esac
