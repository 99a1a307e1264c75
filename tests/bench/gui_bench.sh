#!/usr/bin/env bash
# GUI speed under Xvfb with the loop at 1 kHz on the simulator, measured once the 30 s plot
# windows are full (from t = 31 s on).
#  1. the loop alone (cranelab run, no GUI), 41 s;
#  2. the GUI: plot and 3D frame rates and GUI-thread CPU, averaged from 31 s to 41 s;
#  3. the GUI's cost to the loop in one process: from 31 s on, 30 + 30 interleaved blocks
#     of 5 s with and without drawing, and the median of the blocks' loop period p99.
#     (Runs 1 and 2 differ by hundreds of µs from run to run on a noisy VM; see README.)
# usage: tests/bench/gui_bench.sh [BUILD_DIR]      (default build)
set -eu
build=${1:-build}
export CRANELAB_RECORDINGS_DIR=$(mktemp -d)
trap 'rm -rf "$CRANELAB_RECORDINGS_DIR"' EXIT
gui() { xvfb-run -a -s "-screen 0 1920x1080x24" "$build/app/cranelab" gui --no-settings --move-after 1 "$@" 2>/dev/null; }
echo "== loop alone: cranelab run --backend sim --priority 50, 41 s"
"$build/app/cranelab" run --backend sim --priority 50 --duration 41 | grep '^loop:'
echo "== GUI: plots, 3D and the loop, averaged over 10 s with the windows full"
gui --stats-after 31 --quit-after 41 | grep '^over'
echo "== GUI drawing vs not drawing, interleaved 5 s blocks"
gui --stats-after 31 --ab-blocks 5 --quit-after 331.5 | grep -A2 '^drawing vs not'
