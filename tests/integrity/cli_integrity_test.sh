#!/usr/bin/env bash
# Issue 8, process level: every observation of "recordings lost in silence" and of inputs
# that crashed or hung cranelab, run against the real executable. A full disk is a file
# size limit (ulimit -f, RLIMIT_FSIZE: writes past it fail with EFBIG, as ENOSPC would),
# so the test needs no mount and no root.
# usage: cli_integrity_test.sh PATH/TO/cranelab
set -u
bin=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }

# expect STATUS PATTERN ARGS...: run (10 s at most), check the exit status and that stderr
# matches PATTERN.
expect() {
  local want=$1 pattern=$2
  shift 2
  timeout 10 "$bin" "$@" >"$work/out" 2>"$work/err"
  local got=$?
  if [ "$got" = "$want" ] && grep -qE -- "$pattern" "$work/err"; then ok; else
    bad "cranelab $* -> status $got (want $want), stderr: $(head -c 300 "$work/err")"
  fi
}

# Runs cranelab with a file size limit of LIMIT KiB ("full disk"); SIGXFSZ is ignored so
# the write fails with EFBIG instead of killing the process.
limited() {
  local limit=$1
  shift
  (ulimit -f "$limit" && trap '' XFSZ && exec timeout 30 "$bin" "$@")
}

# wait_rows CSV N: waits (15 s at most) until CSV has N data rows: the run is under way and
# its signal handlers are installed, however loaded the machine is.
wait_rows() {
  for _ in $(seq 150); do
    [ -f "$1" ] && [ "$(wc -l <"$1")" -gt "$2" ] && return 0
    sleep 0.1
  done
  return 1
}

# check_recording CSV: whole rows only, and the side file's samples equal the data rows.
check_recording() {
  python3 - "$1" <<'PY'
import csv, json, sys
path = sys.argv[1]
data = open(path, newline='').read()
assert data.endswith('\n'), 'last row torn (no newline at the end)'
rows = list(csv.reader(data.splitlines()))
widths = {len(r) for r in rows}
assert widths == {23}, f'rows of widths {widths}: a torn row'
times = [float(r[0]) for r in rows[1:]]
assert all(b > a for a, b in zip(times, times[1:])), 'time not increasing: rows lost or mixed'
gaps = [b - a for a, b in zip(times, times[1:])]
# A stalled machine makes the loop skip periods (gaps of up to ~0.2 s by design); a lost
# batch would be a gap of 100 ms of rows or more after a failure, which the row counts catch.
assert not gaps or max(gaps) < 1.0, f'a gap of {max(gaps):.3f} s inside the recording'
side = json.load(open(path[:-4] + '.json'))
assert side['samples'] == len(rows) - 1, f"side file says {side['samples']}, CSV has {len(rows) - 1}"
print(len(rows) - 1, side.get('write_failed'), side.get('end'))
PY
}

# --- Recording integrity 1: an unwritable target refuses the run before the first step.
expect 2 "--record: cannot write '/proc/x.csv': No such file or directory" \
  run --duration 0.5 --record /proc/x.csv
mkdir "$work/folder.csv"
expect 2 "--record: cannot write '$work/folder.csv': Is a directory" \
  run --duration 0.5 --record "$work/folder.csv"
expect 2 "--record: cannot write '$work/missing/r.csv': No such file or directory" \
  run --duration 0.5 --record "$work/missing/r.csv"
long=$(printf 'a%.0s' $(seq 5000))
expect 2 "--record: cannot write '$work/a+\.csv': File name too long" \
  run --duration 0.5 --record "$work/$long.csv"
expect 2 "--record expects a file path, got an empty string" run --duration 0.5 --record ""
[ ! -e "$work/missing" ] && ok || bad "a refused recording created files"

# --- Recording integrity 2 and 3: the disk fills during a run (for good, or for a moment:
# after the failure nothing more is written, so no torn row and no gap can follow).
printf 'old' >"$work/full.json"
limited 200 run --duration 5 --record "$work/full.csv" >"$work/out" 2>"$work/err"
status=$?
[ "$status" = 5 ] && ok || bad "disk full during a run: exit $status (want 5): $(cat "$work/err")"
[ "$(grep -c 'recording failed' "$work/err")" = 1 ] && ok || bad "the failure is not said once: $(cat "$work/err")"
grep -q "recording failed: cannot write '$work/full.csv': File too large; recording stopped after [0-9]* rows" "$work/err" &&
  ok || bad "message: $(cat "$work/err")"
if summary=$(check_recording "$work/full.csv"); then
  ok
  case "$summary" in *" True write failed") ok ;; *) bad "side file does not record the failure: $summary" ;; esac
else bad "recording after a full disk: $summary"; fi
grep -q "^recorded:" "$work/out" && bad "says 'recorded:' after a failed recording" || ok

# --- Recording integrity 4: every file the CLI writes reports a failed write, exit 2, and
# leaves neither a 0-byte file nor a half-written one under the final name.
printf '{"previous": true}\n' >"$work/p.json"
cp "$work/p.json" "$work/p.keep"
# stderr through a pipe: a file in $work would be limited too.
err=$(limited 0 params --out "$work/p.json" 2>&1 >/dev/null)
status=$?
echo "$err" >"$work/err"
[ "$status" = 2 ] && grep -q "cannot write '$work/p.json': File too large" "$work/err" && ok ||
  bad "params --out on a full disk: exit $status, $(cat "$work/err")"
cmp -s "$work/p.json" "$work/p.keep" && ok || bad "params --out damaged the previous file"
err=$(limited 0 simulate --duration 0.2 --metrics "$work/m.json" 2>&1 >/dev/null)
status=$?
echo "$err" >"$work/err"
[ "$status" = 2 ] && grep -q -- "--metrics: cannot write '$work/m.json'" "$work/err" && ok ||
  bad "simulate --metrics on a full disk: exit $status, $(cat "$work/err")"
[ ! -e "$work/m.json" ] && ok || bad "simulate --metrics left $(stat -c %s "$work/m.json") bytes"
limited 50 simulate --duration 2 --out "$work/o.csv" >/dev/null 2>"$work/err"
status=$?
[ "$status" = 2 ] && grep -q -- "--out: cannot write '$work/o.csv': File too large" "$work/err" && ok ||
  bad "simulate --out on a full disk: exit $status, $(cat "$work/err")"
[ ! -e "$work/o.csv" ] && [ ! -e "$work/o.csv.partial" ] && ok || bad "simulate --out left a file"
ls -A "$work" | grep -q '^\.#cl-' && bad "temporary files left: $(ls -A "$work")" || ok

# --- Input hardening 1: a step budget instead of an up-front reservation.
expect 2 "--duration 0.5 s at --dt 1e-09 s is 5e\+08 steps; at most 4000000 steps" \
  simulate --duration 0.5 --dt 1e-9
expect 2 "--dt 1e-07 s is 5e\+06 steps" simulate --duration 0.5 --dt 1e-7
expect 2 "--duration 3600 s at --dt 0.0001 s is 3.6e\+07 steps" simulate --duration 3600 --dt 1e-4

# --- Input hardening 2: only regular files under 16 MiB are read; nothing blocks.
expect 2 "/dev/zero: not a regular file" params --check /dev/zero
expect 2 "--gains: /dev/zero: not a regular file" simulate --gains /dev/zero
mkfifo "$work/fifo"
expect 2 "--gains: $work/fifo: not a regular file" simulate --gains "$work/fifo"
truncate -s 17M "$work/huge.json"
expect 2 "--params: $work/huge.json: too large: 17825792 bytes, at most 16777216" \
  simulate --params "$work/huge.json"
expect 2 "is a folder, not a file" params --check "$work"

# --- Input hardening 3: empty path options are errors naming the flag.
for flag in --gains --params --out --metrics; do
  expect 2 "$flag expects a file path, got an empty string" simulate "$flag" ""
done
expect 2 "--gains expects a file path" run --gains ""
expect 2 "--check expects a file path" params --check ""
expect 2 "--out expects a file path" params --out ""

# --- Input hardening 7: SIGHUP, SIGQUIT, SIGTERM stop `cranelab run` like SIGINT: ramp,
# complete the recording, exit 130; the statistics include the ramp.
for sig in HUP QUIT TERM INT; do
  rm -f "$work/sig.csv" "$work/sig.json"
  "$bin" run --record "$work/sig.csv" >"$work/out" 2>"$work/err" &
  pid=$!
  wait_rows "$work/sig.csv" 500 || bad "SIG$sig: the run recorded nothing in 15 s"
  kill -"$sig" "$pid"
  for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  kill -9 "$pid" 2>/dev/null  # still running 10 s after the signal: a failure below
  wait "$pid"
  status=$?
  [ "$status" = 130 ] && grep -q "interrupted by SIG$sig" "$work/err" && ok ||
    bad "SIG$sig: exit $status, $(cat "$work/err")"
  if summary=$(check_recording "$work/sig.csv"); then ok; else bad "SIG$sig recording: $summary"; fi
  steps=$(sed -n 's/^loop: \([0-9]*\) steps.*/\1/p' "$work/out")
  rows=${summary%% *}
  [ -n "$steps" ] && [ "$steps" -ge "$rows" ] && ok || bad "SIG$sig: statistics ($steps steps) before the ramp ($rows rows)"
done

# --- Clearer messages.
printf '{"lambda1":[4,0.6],"lambda2":[6.26,2.32],"lambda3":[0.55,0.18],"alpha":[0.55,1],"K":7}' >"$work/k.json"
expect 2 "^cranelab simulate: --gains: .*field 'K' must be an array, not a number \(an array of two numbers, \[x in \[0, 20\], theta in \[0, 40\]\]\)" \
  simulate --gains "$work/k.json"
"$bin" params --out "$work/params.json" 2>/dev/null
python3 - "$work/params.json" <<'PY'
import json, sys
p = json.load(open(sys.argv[1])); p['motor_x'] = 5; json.dump(p, open(sys.argv[1], 'w'))
PY
expect 2 "^cranelab simulate: --params: .*field 'motor_x' must be an object with the motor's constants, not a number" \
  simulate --params "$work/params.json"
printf '{"lambda1":[1,1],"lambda2":[1,1],"lambda3":[0.6,0.6],"alpha":[0,0],"K":[5,5]}' >"$work/unstable.json"
"$bin" simulate --gains "$work/unstable.json" --duration 0.1 --metrics "$work/u.json" >"$work/out" 2>&1
printed=$(sed -n 's/.*(max Re \([^)]*\)).*/\1/p' "$work/out")
python3 - "$printed" "$work/u.json" <<'PY' && ok || bad "max Re '$printed' is not the value with %g"
import json, sys
printed, value = sys.argv[1], json.load(open(sys.argv[2]))['stability']['max_real_part']
assert printed == '%g' % value, (printed, '%g' % value)
PY

# --- The GUI is the default command: its options work without the word `gui`.
export QT_QPA_PLATFORM=offscreen CRANELAB_RECORDINGS_DIR="$work/rec" XDG_CONFIG_HOME="$work/config"
timeout 30 "$bin" --no-3d --no-settings --quit-after 1 >/dev/null 2>"$work/err" && ok ||
  bad "cranelab --no-3d: $(cat "$work/err")"
timeout 10 "$bin" gui --help >"$work/out" 2>&1 && grep -q "usage: cranelab gui" "$work/out" && ok ||
  bad "gui --help: $(cat "$work/out")"
expect 2 "--screenshot needs --quit-after" gui --no-3d --no-settings --screenshot "$work/s.png"
expect 2 "--play needs --open FILE.csv" gui --no-3d --no-settings --play
expect 2 "--screenshot: cannot write '$work/missing/s.png': No such file or directory" \
  gui --no-3d --no-settings --quit-after 1 --screenshot "$work/missing/s.png"

# SIGTERM to the GUI: its normal shutdown (ramp, recording completed), exit 130.
"$bin" gui --no-3d --no-settings --move-after 0.3 >"$work/out" 2>"$work/err" &
pid=$!
for _ in $(seq 150); do ls "$work"/rec/*.csv >/dev/null 2>&1 && break; sleep 0.1; done
wait_rows "$(ls "$work"/rec/*.csv 2>/dev/null | head -1)" 1000 || bad "GUI: no recording in 15 s"
kill -TERM "$pid"
for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
kill -9 "$pid" 2>/dev/null
wait "$pid"
status=$?
[ "$status" = 130 ] && grep -q "SIGTERM" "$work/err" && ok || bad "GUI on SIGTERM: exit $status, $(cat "$work/err")"
rec=$(ls "$work"/rec/*.csv 2>/dev/null | head -1)
if [ -n "$rec" ] && summary=$(check_recording "$rec"); then
  grep -q '"end": "disconnected"' "${rec%.csv}.json" && ok || bad "GUI recording not completed at SIGTERM"
else bad "GUI on SIGTERM left no whole recording: $summary"; fi

echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
