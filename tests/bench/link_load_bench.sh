#!/usr/bin/env bash
# The serial link under CPU load (issue 12, section 2): `cranelab run --backend serial:PTY`
# against `cranelab-emulator --watchdog wall` (a firmware's 50 ms wall-time watchdog) while
# a busy loop runs on every core. Reports, from one run:
#   - the control loop's period p50/p99/max (cranelab run's own statistics),
#   - the command stream's gaps as the device sees them, p50/p99/max (the emulator's),
#   - false timeouts: faults of the run (the device is healthy, so every fault is false)
#     and trips of the device's watchdog.
# Goal (docs/serial-protocol.md 7.2): command gaps p99 and max no larger than the loop's own
# period p99 and max in the same run, and no false timeout.
#
#   bash tests/bench/link_load_bench.sh [DURATION_S]          (default 60; the goal: 600)
# Environment: CRANELAB, EMULATOR (default build/app/cranelab, build/hal/emulator/
# cranelab-emulator), PRIORITY (SCHED_FIFO priority of the loop and the port thread, default
# 50; 0 = normal scheduling, the comparison without it), EMULATOR_PRIORITY (default 60:
# above the host, as a device is not scheduled against it), LOAD (busy loops, default nproc).
set -u
here=$(cd "$(dirname "$0")/../.." && pwd)
cranelab=${CRANELAB:-$here/build/app/cranelab}
emulator=${EMULATOR:-$here/build/hal/emulator/cranelab-emulator}
duration=${1:-60}
priority=${PRIORITY:-50}
load=${LOAD:-$(nproc)}
work=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null; rm -rf "$work"' EXIT
for bin in "$cranelab" "$emulator"; do
  [[ -x $bin ]] || { echo "link_load_bench: no executable '$bin'" >&2; exit 2; }
done

"$emulator" --watchdog wall --priority "${EMULATOR_PRIORITY:-60}" --x0 0.05 >"$work/emu.out" 2>"$work/emu.err" &
emu=$!
for _ in $(seq 100); do
  pty=$(head -n 1 "$work/emu.out" 2>/dev/null)
  [[ -n $pty && -e $pty ]] && break
  sleep 0.05
done
[[ -n ${pty:-} ]] || { echo "emulator did not start: $(cat "$work/emu.err")" >&2; exit 1; }

busy=()
for ((i = 0; i < load; ++i)); do
  (while :; do :; done) &
  busy+=($!)
done
"$cranelab" run --backend "serial:$pty" --priority "$priority" --duration "$duration" \
  >"$work/run.out" 2>&1
rc=$?
if ((${#busy[@]} > 0)); then  # (a bare `wait` would wait for the emulator too)
  kill "${busy[@]}" 2>/dev/null
  wait "${busy[@]}" 2>/dev/null
fi
kill -INT "$emu" 2>/dev/null
wait "$emu"

python3 - "$work/run.out" "$work/emu.out" "$rc" "$duration" "$priority" "$load" <<'PY'
import json, re, sys
run_out, emu_out, rc, duration, priority, load = sys.argv[1:]
text = open(run_out).read()
loop = re.search(r"loop: (\d+) steps, period p50 (\d+) us, p99 (\d+) us, max (\d+) us", text)
link = re.search(r"^serial:.*$", text, re.M)
emu = json.loads(open(emu_out).read().splitlines()[-1])
faulted = int(rc) != 0
print(f"link under load: {duration} s, {load} busy loops, loop and port thread priority {priority}")
if link: print("  " + link.group(0))
if not loop:
    print("  the run printed no loop statistics:\n" + text); sys.exit(1)
lp50, lp99, lmax = (int(loop.group(i)) for i in (2, 3, 4))
g50, g99, gmax = (emu[k] for k in ("command_gap_p50_us", "command_gap_p99_us", "command_gap_max_us"))
print(f"  {'':34s} {'p50':>8s} {'p99':>8s} {'max':>9s}")
print(f"  {'loop period (cranelab run)':34s} {lp50:6d} us {lp99:6d} us {lmax:7d} us")
print(f"  {'command gaps (device, wall time)':34s} {g50:6d} us {g99:6d} us {gmax:7d} us"
      f"   ({emu['command_gaps']} gaps)")
print(f"  the emulator's own lateness: max {emu['max_late_us']} us, {emu['overruns']} overruns "
      f"(a tick > 20 ms late), realtime {emu['realtime']}")
print(f"  false timeouts: run exit status {rc}{' (a fault)' if faulted else ''}, "
      f"device watchdog trips {emu['watchdog_trips']}")
met = g99 <= lp99 and gmax <= lmax and not faulted and emu["watchdog_trips"] == 0
print("  goal (gaps p99/max <= the loop's, no false timeout): " + ("met" if met else "NOT met"))
if faulted: print("  run output:\n" + text)
PY
