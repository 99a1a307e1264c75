#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz (clang, ASan + UBSan) into build-fuzz/
# and runs each for a bounded time; any finding (a crash, a sanitizer report, a
# violated invariant, a timeout, running out of memory) fails the run. Prints one
# summary line per target. See docs/testing.md ("Fuzzing").
#
#   tests/fuzz/run_fuzz.sh [--seconds N] [--only TARGET]
#       fuzz for N seconds in all (default 48, split between the targets by weight)
#   tests/fuzz/run_fuzz.sh --reproduce TARGET FILE...
#       run TARGET once on each FILE (a saved finding, a regression input) and show
#       its output; exit status 0 when none of them fails
# Targets: stream_decoder gains_json parameters_json json_object.
# Seeds: tests/fuzz/corpus/TARGET/ (read only) and tests/fuzz/regressions/TARGET/
# (inputs of past findings, run first); what the fuzzer finds is kept in
# build-fuzz/corpus/TARGET/, findings in build-fuzz/artifacts/TARGET/.
# Environment: CRANELAB_FUZZ_BUILD (build directory), JOBS (parallel build jobs,
# default 1), CLANGXX (the compiler, default clang++).
set -euo pipefail

source_dir=$(cd "$(dirname "$0")/../.." && pwd)
fuzz_dir=$source_dir/tests/fuzz
build_dir=${CRANELAB_FUZZ_BUILD:-$source_dir/build-fuzz}
jobs=${JOBS:-1}
clangxx=${CLANGXX:-clang++}

# target:weight (its share of the time) and its dictionary.
all_targets=(stream_decoder:4 gains_json:3 parameters_json:3 json_object:2)
dictionary() {
  case "$1" in
    stream_decoder) echo "$fuzz_dir/protocol.dict" ;;
    *) echo "$fuzz_dir/json.dict" ;;
  esac
}
max_len() {
  case "$1" in
    stream_decoder) echo 1024 ;;
    *) echo 8192 ;;
  esac
}
known_target() {
  local t
  for t in "${all_targets[@]}"; do [ "${t%%:*}" = "$1" ] && return 0; done
  return 1
}

seconds=48
only=""
reproduce=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds)
      [[ ${2:-} =~ ^[1-9][0-9]*$ ]] || { echo "run_fuzz: --seconds needs a whole number > 0" >&2; exit 2; }
      seconds=$2
      shift 2
      ;;
    --only)
      known_target "${2:-}" || { echo "run_fuzz: --only '${2:-}': not a target (${all_targets[*]%%:*})" >&2; exit 2; }
      only=$2
      shift 2
      ;;
    --reproduce)
      known_target "${2:-}" || { echo "run_fuzz: --reproduce TARGET FILE...: '${2:-}' is not a target (${all_targets[*]%%:*})" >&2; exit 2; }
      [ $# -ge 3 ] || { echo "run_fuzz: --reproduce $2 needs at least one input file" >&2; exit 2; }
      only=$2
      shift 2
      reproduce=("$@")
      shift $#
      ;;
    *)
      echo "run_fuzz: unknown argument '$1' (see the header of $0)" >&2
      exit 2
      ;;
  esac
done

targets=()
for t in "${all_targets[@]}"; do
  [ -z "$only" ] || [ "${t%%:*}" = "$only" ] && targets+=("$t")
done

# libFuzzer ships in clang's runtime package (Debian 12: libclang-rt-14-dev).
if ! command -v "$clangxx" > /dev/null; then
  echo "run_fuzz: $clangxx not found; install clang and libclang-rt-14-dev (Debian 12)" >&2
  exit 1
fi
runtime_dir=$("$clangxx" -print-runtime-dir 2> /dev/null || true)
if ! ls "$runtime_dir"/libclang_rt.fuzzer-*.a > /dev/null 2>&1 &&
  ! ls "$runtime_dir"/libclang_rt.fuzzer.a > /dev/null 2>&1; then
  echo "run_fuzz: libFuzzer is missing from $clangxx's runtime ($runtime_dir);" \
    "install libclang-rt-14-dev (Debian 12)" >&2
  exit 1
fi

export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$source_dir} CCACHE_NOHASHDIR=${CCACHE_NOHASHDIR:-1}
build_start=$(date +%s)
cmake -S "$fuzz_dir" -B "$build_dir" -DCMAKE_CXX_COMPILER="$clangxx" -DCMAKE_BUILD_TYPE=RelWithDebInfo
build_targets=()
for t in "${targets[@]}"; do build_targets+=("fuzz_${t%%:*}"); done
cmake --build "$build_dir" -j "$jobs" --target "${build_targets[@]}"
echo "run_fuzz: built in $(($(date +%s) - build_start)) s"

# The JSON targets write each input to a file here (a RAM disk where there is one);
# removed on exit, also when a target crashed and could not clean up itself.
scratch_base=/dev/shm
[ -d "$scratch_base" ] && [ -w "$scratch_base" ] || scratch_base=${TMPDIR:-/tmp}
CRANELAB_FUZZ_TMPDIR=$(mktemp -d "$scratch_base/cranelab-fuzz.XXXXXX")
export CRANELAB_FUZZ_TMPDIR
trap 'rm -rf "$CRANELAB_FUZZ_TMPDIR"' EXIT

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"

if [ ${#reproduce[@]} -gt 0 ]; then
  # Every input through the file loaders too, whatever its hash.
  CRANELAB_FUZZ_FILE_EVERY=1 "$build_dir/bin/fuzz_$only" "${reproduce[@]}"
  exit 0
fi

total_weight=0
for t in "${targets[@]}"; do total_weight=$((total_weight + ${t##*:})); done

failed=()
fuzz_start=$(date +%s)
for t in "${targets[@]}"; do
  name=${t%%:*}
  budget=$((seconds * ${t##*:} / total_weight))
  [ "$budget" -ge 1 ] || budget=1
  work=$build_dir/corpus/$name
  artifacts=$build_dir/artifacts/$name/
  log=$build_dir/logs/$name.log
  mkdir -p "$work" "$artifacts" "$(dirname "$log")"
  dirs=("$work" "$fuzz_dir/corpus/$name")
  [ -d "$fuzz_dir/regressions/$name" ] && dirs+=("$fuzz_dir/regressions/$name")
  stamp=$build_dir/logs/$name.started
  touch "$stamp"
  t0=$(date +%s)
  status=0
  "$build_dir/bin/fuzz_$name" -max_total_time="$budget" -timeout=10 -rss_limit_mb=2048 \
    -max_len="$(max_len "$name")" -dict="$(dictionary "$name")" -print_final_stats=1 \
    -artifact_prefix="$artifacts" "${dirs[@]}" > "$log" 2>&1 || status=$?
  # (|| true: a run that dies early prints none of these)
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1 || true)
  corpus=$(grep -o 'corp: [0-9]*/[0-9]*[a-zA-Z]*' "$log" | tail -1 | sed 's/corp: //' || true)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | sed 's/cov: //' || true)
  if [ "$status" -eq 0 ]; then
    echo "run_fuzz: $name: ${runs:-?} executions in $(($(date +%s) - t0)) s, corpus ${corpus:-?}" \
      "(inputs/size), coverage ${cov:-?}; no findings"
  else
    failed+=("$name")
    echo "run_fuzz: $name: FINDING (exit $status) after ${runs:-?} executions; log $log" >&2
    grep -E "FUZZ FINDING|ERROR: |SUMMARY: |runtime error|Test unit written" "$log" | head -20 >&2 || true
    find "$artifacts" -type f -newer "$stamp" | while read -r f; do
      echo "run_fuzz:   reproduce: tests/fuzz/run_fuzz.sh --reproduce $name $f" >&2
    done
  fi
done

echo "run_fuzz: fuzzed ${#targets[@]} targets in $(($(date +%s) - fuzz_start)) s"
if [ ${#failed[@]} -gt 0 ]; then
  echo "run_fuzz: FAILED: findings in ${failed[*]}; keep each input under" \
    "tests/fuzz/regressions/TARGET/ once understood (docs/testing.md)" >&2
  exit 1
fi
