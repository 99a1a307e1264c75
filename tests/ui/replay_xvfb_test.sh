#!/usr/bin/env bash
# Replay and overlay in the real window under Xvfb (GL, the 3D view on): two simulated runs,
# SMC replayed and ISMC overlaid, through `cranelab gui --open A --open B --screenshot`. The
# screenshot lands in the build folder (look at it: replay-overlay-xvfb.png); the overlay's
# colour (orange, LivePlotPanel::overlayColor(0)) must be drawn, and not without the overlay.
# usage: replay_xvfb_test.sh CRANELAB OUTPUT_DIR
set -euo pipefail
cranelab=$1
out=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export XDG_CONFIG_HOME=$work/config CRANELAB_RECORDINGS_DIR=$work/recordings
"$cranelab" simulate --controller smc --duration 15 --out "$work/smc.csv" >/dev/null
"$cranelab" simulate --controller ismc --duration 15 --out "$work/ismc.csv" >/dev/null

orange_pixels() {  # pixels within 10 % of the first overlay's colour
  convert "$1" -fuzz 10% -fill white +opaque '#ff7f0e' -fill black -opaque '#ff7f0e' -negate \
    -format '%[fx:round(mean*w*h)]' info:
}
shoot() {  # shoot PNG ARGS...: the window after 4 s
  local png=$1
  shift
  timeout 90 xvfb-run -a -s "-screen 0 1920x1080x24" "$cranelab" gui --no-settings "$@" \
    --quit-after 4 --screenshot "$png" >/dev/null 2>"$work/gui.err" ||
    { echo "FAIL: cranelab gui $*: exit $?"; cat "$work/gui.err"; exit 1; }
}

shoot "$out/replay-overlay-xvfb.png" --open "$work/smc.csv" --open "$work/ismc.csv"
size=$(identify -format '%wx%h' "$out/replay-overlay-xvfb.png")
[ "$size" = "1500x950" ] || { echo "FAIL: the screenshot is $size, expected the window's 1500x950"; exit 1; }
with=$(orange_pixels "$out/replay-overlay-xvfb.png")
shoot "$work/replay-alone.png" --open "$work/smc.csv"
without=$(orange_pixels "$work/replay-alone.png")
echo "orange pixels: $with with the overlay, $without without"
[ "$with" -gt 1000 ] || { echo "FAIL: the overlay is not drawn ($with orange pixels)"; exit 1; }
[ "$without" -lt 100 ] || { echo "FAIL: orange without an overlay ($without pixels)"; exit 1; }
echo "ok: $out/replay-overlay-xvfb.png"
