#!/usr/bin/env bash
# Kept for old instructions: the ThreadSanitizer run moved to tests/tsan/run_tsan.sh,
# which also runs the Qt-free HAL tests. This runs only runtime_tests there, as this
# script always did; extra arguments go to the test binary, e.g.
#   tests/runtime/run_tsan.sh --gtest_filter='LoopTiming.*'
set -euo pipefail
exec bash "$(dirname "$0")/../tsan/run_tsan.sh" --only runtime "$@"
