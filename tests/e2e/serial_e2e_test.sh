#!/usr/bin/env bash
# End to end over a real pseudo-terminal: `cranelab run --backend serial:PTY` against
# `cranelab-emulator` (docs/serial-protocol.md).
#   1. ISMC reaches the set-point.
#   2. With 5 % of the sensor frames corrupted it still does, and the host's corrupted
#      count matches what the emulator injected.
#   3. When the emulator disconnects, the loop is in fault with zero PWM within 50 ms.
# The emulator's watchdog measures wall time (--watchdog wall), as a firmware's does.
# Runs 1 and 2 allow 250 ms without a sensor frame (host) and without a command (device
# watchdog): this VM is descheduled for up to ~150 ms at times, and the two processes do
# not always resume together, which the 20 ms / 50 ms defaults report as faults
# (tests/bench/link_load_bench.sh measures it). Those timeouts themselves are tested
# elsewhere (tests/runtime, tests/hal) and in run 3.
# usage: serial_e2e_test.sh CRANELAB CRANELAB_EMULATOR
set -u
cranelab=$1 emulator=$2
work=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null; rm -rf "$work"' EXIT
pass=0 fail=0
check() {  # check NAME CONDITION-EXIT-STATUS
  if [ "$2" = 0 ]; then pass=$((pass + 1)); echo "ok: $1"; else fail=$((fail + 1)); echo "FAIL: $1"; fi
}

# start_emulator NAME ARGS...: starts it, waits for the pty path on its first line.
start_emulator() {
  local name=$1
  shift
  "$emulator" --x0 0.05 "$@" >"$work/$name.emu" 2>"$work/$name.emu.err" &
  emu_pid=$!
  for _ in $(seq 100); do
    pty=$(head -n 1 "$work/$name.emu" 2>/dev/null)
    [ -n "$pty" ] && [ -e "$pty" ] && return 0
    sleep 0.05
  done
  echo "emulator did not start: $(cat "$work/$name.emu.err")"
  return 1
}

# final NAME: "x theta_deg" from the run's summary line.
final() { sed -n 's/^final: x \([-0-9.]*\) m .*theta \([-0-9.]*\) deg.*/\1 \2/p' "$work/$1.out"; }
near() { python3 -c "import sys; x,t=map(float,'$1'.split()); sys.exit(0 if abs(x-0.3)<0.005 and abs(t-135)<0.5 else 1)"; }

# 1. A clean link.
start_emulator clean --duration 20 --watchdog wall --watchdog-ms 250
"$cranelab" run --backend "serial:$pty" --duration 11 --sensor-timeout-ms 250 --record "$work/clean.csv" >"$work/clean.out" 2>&1
rc=$?
kill -INT "$emu_pid" 2>/dev/null; wait "$emu_pid"
check "clean link: run exits 0 (got $rc: $(tail -n 1 "$work/clean.out"))" $([ $rc = 0 ]; echo $?)
check "clean link: ISMC reaches x 0.3 m, theta 135 deg (got $(final clean))" $(near "$(final clean)"; echo $?)
# The host times its own command writes (docs/serial-protocol.md 7.2): every command the
# device applied was written by the loop's thread, about 1 ms apart at the median.
timing=$(sed -n "s/^serial:.*: \([0-9]*\) commands written by the loop's thread, gaps p50 \([0-9]*\) us, .*/\1 \2/p" "$work/clean.out")
applied=$(python3 -c "import json; print(json.loads(open('$work/clean.emu').read().splitlines()[-1])['commands_applied'])" 2>/dev/null)
check "clean link: the loop's thread wrote and timed every command the device applied (got '$timing', device applied ${applied:-?})" \
  $(python3 -c "import sys; w,p=map(int,'$timing'.split()); sys.exit(0 if abs(w-int('$applied'))<=5 and 800<=p<=1200 else 1)" 2>/dev/null; echo $?)

# 2. 5 % corrupted sensor frames. The emulator is stopped as soon as the run ends, so
#    both count over nearly the same frames (a few may be in flight at either end).
start_emulator noisy --duration 20 --watchdog wall --watchdog-ms 250 --corrupt-fraction 0.05 --seed 7
"$cranelab" run --backend "serial:$pty" --duration 11 --sensor-timeout-ms 250 >"$work/noisy.out" 2>&1
rc=$?
kill -INT "$emu_pid" 2>/dev/null; wait "$emu_pid"
check "5 % corruption: run exits 0 (got $rc: $(tail -n 1 "$work/noisy.out"))" $([ $rc = 0 ]; echo $?)
check "5 % corruption: ISMC still reaches the set-point (got $(final noisy))" $(near "$(final noisy)"; echo $?)
host=$(sed -n 's/.* \([0-9]*\) corrupted.*/\1/p' "$work/noisy.out")
injected=$(python3 -c "import json,sys; d=json.loads(open('$work/noisy.emu').read().splitlines()[-1]); print(d['sensor_corrupted'])" 2>/dev/null)
check "5 % corruption: host counted $host corrupted, emulator injected $injected" \
  $(python3 -c "import sys; h,i=int('${host:-0}'),int('${injected:-0}'); sys.exit(0 if i>200 and abs(h-i)<=5+0.01*i else 1)"; echo $?)

# 3. The cable is pulled after 3 s.
start_emulator pulled --disconnect-after 3
"$cranelab" run --backend "serial:$pty" --duration 10 --record "$work/pulled.csv" >"$work/pulled.out" 2>&1
rc=$?
wait
check "disconnect: run exits 4 with the reason (got $rc: $(tail -n 1 "$work/pulled.out"))" \
  $([ $rc = 4 ] && grep -q "fault" "$work/pulled.out"; echo $?)
check "disconnect: fault with zero PWM within 50 ms of the last sensor frame" $(python3 - "$work/pulled.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
last_move = max(i for i in range(1, len(rows)) if rows[i]['x'] != rows[i-1]['x'] or rows[i]['theta'] != rows[i-1]['theta'])
fault = next(i for i, r in enumerate(rows) if r['fault'] != 'none')
dt = float(rows[fault]['t']) - float(rows[last_move]['t'])
zero = all(float(r['U_x']) == 0 and float(r['U_theta']) == 0 for r in rows[fault:])
print(f"fault {rows[fault]['fault']} {dt*1000:.1f} ms after the last change of position; PWM zero after: {zero}", file=sys.stderr)
sys.exit(0 if dt <= 0.050 and zero else 1)
PY
echo $?)
# Nothing after the pull is recorded as measured beyond one sensor timeout (20 ms): a row
# more than 20 ms after the fault (the moment the link was found gone) is marked fresh=0 and
# holds the position instead of extrapolating the velocities. (`cranelab run` ends the
# recording at the fault, so usually no such row exists; the GUI records 1 s more.)
check "disconnect: no row past one sensor timeout is recorded as measured" $(python3 - "$work/pulled.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
fault = next(i for i, r in enumerate(rows) if r['fault'] != 'none')
t_fault = float(rows[fault]['t'])
late = [r for r in rows[fault:] if float(r['t']) > t_fault + 0.020 + 1e-9]
remeasured = [r['t'] for r in late if r['fresh'] != '0']
held = len({(r['x'], r['theta'], r['alpha'], r['beta']) for r in late}) <= 1
print(f"{len(rows) - fault} rows from the fault on, {len(late)} past 20 ms: "
      f"{len(remeasured)} marked measured, positions held: {held}", file=sys.stderr)
sys.exit(0 if all(r['fresh'] in ('0', '1') for r in rows) and not remeasured and held else 1)
PY
echo $?)

echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
