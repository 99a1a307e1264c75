#!/usr/bin/env bash
# The serial link under CPU load (issue 12, section 2): `cranelab run --backend serial:PTY`
# against `cranelab-emulator --watchdog wall` (a firmware's 50 ms wall-time watchdog) while
# a busy loop runs on every core. Reports, from one run:
#   - the control loop's period p50/p99/max (cranelab run's own statistics),
#   - the gaps between the host's command writes (cranelab run times each write(2)),
#   - the command stream's gaps as the device sees them, p50/p99/max (the emulator's),
#   - timeouts, true and false. The device is healthy, so a fault of the run is false,
#     with one exception: the device's watchdog stopping a run in which the host's loop
#     itself stalled for the watchdog's 50 ms or longer (the host was silent: the watchdog
#     was right). After such a true timeout the run is started again (a new handshake, as
#     a user would) until DURATION_S of link time have passed; a false timeout ends it.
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
# Segments of the run: one, unless a true timeout ends one (see above).
segment=0
start=$SECONDS
while :; do
  left=$((duration - (SECONDS - start)))
  ((left >= 1)) || break
  segment=$((segment + 1))
  "$cranelab" run --backend "serial:$pty" --priority "$priority" --duration "$left" \
    >"$work/run.$segment.out" 2>&1
  echo $? >"$work/run.$segment.rc"
  # Go on only after a true timeout (the device's watchdog, the host's own loop stalled).
  grep -q "device fault WatchdogExpired" "$work/run.$segment.out" || break
  stall=$(sed -n 's/^loop: .* max \([0-9]*\) us.*/\1/p' "$work/run.$segment.out")
  ((${stall:-0} >= 50000)) || break
done
if ((${#busy[@]} > 0)); then  # (a bare `wait` would wait for the emulator too)
  kill "${busy[@]}" 2>/dev/null
  wait "${busy[@]}" 2>/dev/null
fi
kill -INT "$emu" 2>/dev/null
wait "$emu"

python3 - "$work" "$segment" "$duration" "$priority" "$load" <<'PY'
import json, re, sys
work, segments, duration, priority, load = sys.argv[1:]
emu = json.loads(open(f"{work}/emu.out").read().splitlines()[-1])
runs = []
for k in range(1, int(segments) + 1):
    text = open(f"{work}/run.{k}.out").read()
    rc = int(open(f"{work}/run.{k}.rc").read())
    loop = re.search(r"loop: (\d+) steps, period p50 (\d+) us, p99 (\d+) us, max (\d+) us", text)
    writes = re.search(r"(\d+) commands written by the loop's thread, gaps p50 (\d+) us, "
                       r"p99 (\d+) us, max (\d+) us", text)
    if not loop or not writes:
        print(f"segment {k}: the run printed no statistics (exit status {rc}):\n{text}")
        sys.exit(1)
    true_timeout = rc != 0 and "device fault WatchdogExpired" in text and int(loop.group(4)) >= 50000
    runs.append(dict(rc=rc, text=text, steps=int(loop.group(1)), loop=[int(loop.group(i)) for i in (2, 3, 4)],
                     writes=[int(writes.group(i)) for i in (2, 3, 4)], true_timeout=true_timeout))
link = re.search(r"^serial:.*connected.*$", runs[0]["text"], re.M)
print(f"link under load: {duration} s, {load} busy loops, loop and port thread priority {priority}, "
      f"{len(runs)} run(s)")
if link: print("  " + link.group(0))

def spread(key, i):
    # Over several runs a percentile is known to lie between the runs' own: both are shown,
    # and the verdict takes the loop's smallest (the stricter comparison).
    values = [r[key][i] for r in runs]
    return min(values), max(values)
def row(name, key):
    cells = []
    for i in range(3):
        lo, hi = spread(key, i)
        cells.append(f"{hi:6d} us" if i == 2 or lo == hi else f"{lo}-{hi} us")
    print(f"  {name:36s} {cells[0]:>11s} {cells[1]:>11s} {cells[2]:>10s}")
print(f"  {'':36s} {'p50':>11s} {'p99':>11s} {'max':>10s}")
row("loop period (cranelab run)", "loop")
row("host's command writes (cranelab run)", "writes")
g50, g99, gmax = (emu[k] for k in ("command_gap_p50_us", "command_gap_p99_us", "command_gap_max_us"))
print(f"  {'command gaps (device, wall time)':36s} {g50:8d} us {g99:8d} us {gmax:7d} us"
      f"   ({emu['command_gaps']} gaps; 10 us bins)")
print(f"  the emulator's own lateness: max {emu['max_late_us']} us, {emu['overruns']} overruns "
      f"(a tick > 20 ms late), realtime {emu['realtime']}")
true_n = sum(r["true_timeout"] for r in runs)
false_runs = [r for r in runs if r["rc"] != 0 and not r["true_timeout"]]
print(f"  timeouts: {len(false_runs)} false; {true_n} true (the host's loop itself stalled >= 50 ms "
      f"and the device's watchdog stopped the run; restarted)")
lp99 = spread("loop", 1)[0]
lmax = spread("loop", 2)[1]
met = g99 <= lp99 and gmax <= lmax and not false_runs
print("  goal (device-side gaps p99/max <= the loop's, no false timeout): " + ("met" if met else "NOT met"))
# Where an excess arises: before the host's write(2) (the host's) or after it (the pty's
# kernel work, the emulator's process: not a serial line's, nor a microcontroller's).
d99 = [r["writes"][1] - r["loop"][1] for r in runs]
dmax = [r["writes"][2] - r["loop"][2] for r in runs]
print(f"  the host's writes against its loop: p99 {max(d99):+d} us, max {max(dmax):+d} us; "
      f"the device's gaps against the host's writes: p99 {g99 - spread('writes', 1)[1]:+d} us, "
      f"max {gmax - spread('writes', 2)[1]:+d} us")
for r in false_runs: print("  a false timeout; its run's output:\n" + r["text"])
PY
