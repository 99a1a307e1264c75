#!/usr/bin/env bash
# GUI speed under Xvfb with the loop at 1 kHz on the simulator, measured once the 30 s plot
# windows are full (from t = 31 s to 41 s), against the same loop without the GUI.
# usage: tests/bench/gui_bench.sh [BUILD_DIR]      (default build)
set -eu
build=${1:-build}
export CRANELAB_RECORDINGS_DIR=$(mktemp -d)
trap 'rm -rf "$CRANELAB_RECORDINGS_DIR"' EXIT
echo "== loop alone: cranelab run --backend sim --priority 50, 41 s"
"$build/app/cranelab" run --backend sim --priority 50 --duration 41 | grep '^loop:'
echo "== GUI: plots, 3D and the loop, averaged over 10 s with the windows full"
xvfb-run -a -s "-screen 0 1920x1080x24" "$build/app/cranelab" gui --no-settings --move-after 1 \
  --stats-after 31 --quit-after 41 2>/dev/null | grep '^over'
