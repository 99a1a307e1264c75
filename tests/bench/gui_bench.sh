#!/usr/bin/env bash
# GUI speed under Xvfb (1920x1080) with the loop at 1 kHz on the simulator:
#  1. the loop alone (cranelab run, no GUI), 41 s;
#  2. the GUI, plot and 3D frame rates and GUI-thread CPU averaged over 10 s, in three cases:
#     - rest: one move at 1 s, measured from 31 s (the 30 s plot windows full, the crane at rest);
#     - moving: tests/bench/gui_bench_moves.json (a move every 2.5 s), measured from 31 s;
#     - overlay: six 60 s recordings replayed and overlaid, playing at 1x, measured from 5 s;
#     with BASELINE=DIR (another build tree, e.g. today's code), each case runs for both
#     builds, alternating, so that both see the same machine;
#  3. the GUI's cost to the loop in one process: from 31 s on, 30 + 30 interleaved blocks
#     of 5 s with and without drawing, and the median of the blocks' loop period p99
#     (this build only). Runs 1 and 2 differ by hundreds of µs from run to run on a noisy VM.
# usage: [BASELINE=DIR] [FRAME_MS=16] tests/bench/gui_bench.sh [BUILD_DIR]   (default build)
# The baseline need not know --play (added with this script): its overlay case is then skipped.
set -eu
build=${1:-build}
here=$(cd "$(dirname "$0")" && pwd)
frame_ms=${FRAME_MS:-16}
work=$(mktemp -d)
export CRANELAB_RECORDINGS_DIR=$work/recordings
trap 'rm -rf "$work"' EXIT

gui() {  # gui BUILD_DIR ARGS...: the window's summary line
  local dir=$1
  shift
  xvfb-run -a -s "-screen 0 1920x1080x24" "$dir/app/cranelab" gui --no-settings \
    --frame-ms "$frame_ms" "$@" 2>/dev/null | grep '^over' || echo "(no summary: the run failed)"
}
builds=("$build")
[[ -n ${BASELINE:-} ]] && builds+=("$BASELINE")

echo "== loop alone: cranelab run --backend sim --priority 50, 41 s"
"$build/app/cranelab" run --backend sim --priority 50 --duration 41 | grep '^loop:'

echo "== recordings for the overlay: six 60 s runs (cranelab simulate --out)"
runs=()
k=0
for c in "smc" "ismc" "pid" "lqr" "smc --epsilon 0.5" "ismc --trajectory scurve"; do
  k=$((k + 1))
  read -r -a args <<< "--controller $c"
  "$build/app/cranelab" simulate "${args[@]}" --duration 60 --out "$work/run$k.csv" > /dev/null
  runs+=(--open "$work/run$k.csv")
done

for case in rest moving overlay; do
  echo "== $case, --frame-ms $frame_ms"
  for dir in "${builds[@]}"; do
    case $case in
      rest) line=$(gui "$dir" --move-after 1 --stats-after 31 --quit-after 41) ;;
      moving)
        line=$(gui "$dir" --experiment "$here/gui_bench_moves.json" --run-experiment-after 1 \
          --stats-after 31 --quit-after 41) ;;
      overlay)
        if "$dir/app/cranelab" gui --help 2>/dev/null | grep -q -- '--play'; then
          line=$(gui "$dir" "${runs[@]}" --play --stats-after 5 --quit-after 15)
        else
          line="(skipped: this build has no --play)"
        fi ;;
    esac
    echo "$dir: $line"
  done
done

echo "== GUI drawing vs not drawing, interleaved 5 s blocks ($build)"
xvfb-run -a -s "-screen 0 1920x1080x24" "$build/app/cranelab" gui --no-settings --move-after 1 \
  --frame-ms "$frame_ms" --stats-after 31 --ab-blocks 5 --quit-after 331.5 2>/dev/null |
  grep -A2 '^drawing vs not'
