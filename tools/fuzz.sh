#!/usr/bin/env bash
# Runs libFuzzer targets: tools/fuzz.sh TARGET|all SECONDS
#   TARGET: vox_read, blob, build or cli (tests/fuzz/fuzz_TARGET.c); all runs them one after another.
# Builds build/fuzz with clang (-fsanitize=fuzzer,address,undefined) if needed, fuzzes each
# target for SECONDS into a scratch corpus seeded from tests/fuzz/corpus/<dir>/, and prints the
# executions and findings. A finding (crash-*, leak-*, timeout-*, oom-* under build/fuzz/findings/
# TARGET/) means a bug: fix it and copy the input into tests/fuzz/corpus/<dir>/ as a regression.
# Exit status 1 when the build fails or a target found something new (the suite runs it too).
# Environment: FUZZ_JOBS (parallel fuzzers for `all`, default 1; at most 2 on a shared machine),
# FUZZ_NICE (nice level, default 19), FUZZ_ARGS (extra libFuzzer flags), CC (default clang).
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT="$PWD"
BUILD="$ROOT/build/fuzz"
TARGETS=(vox_read blob build cli)

usage() { echo "usage: $0 vox_read|blob|build|cli|all SECONDS" >&2; exit 2; }
[ $# -eq 2 ] || usage
case "$2" in ''|*[!0-9]*) usage ;; esac
SECONDS_PER_TARGET="$2"
if [ "$1" = all ]; then SELECTED=("${TARGETS[@]}")
else
  case " ${TARGETS[*]} " in *" $1 "*) SELECTED=("$1") ;; *) usage ;; esac
fi

corpus_dir() { if [ "$1" = vox_read ]; then echo vox; else echo "$1"; fi; }

if [ ! -f "$BUILD/build.ninja" ]; then
  CC="${CC:-clang}" cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DDACVOX_BUILD_FUZZERS=ON -DDACVOX_BUILD_TESTS=OFF -DDACVOX_BUILD_CLI=OFF -DDACVOX_BUILD_BENCH=OFF \
    -DDACVOX_BUILD_GPU=OFF -DDACVOX_INSTALL=OFF >/dev/null
fi
# quiet when it builds; its output (ninja prints errors on stdout) when it does not
if ! out=$(ninja -C "$BUILD" -j 2 $(printf 'fuzz_%s ' "${SELECTED[@]}") 2>&1); then
  printf '%s\n' "$out" | tail -40 >&2
  echo "fuzz.sh: building the fuzzers in $BUILD failed" >&2
  exit 1
fi

run_one() {  # run_one TARGET: fuzz for the whole time (restarting after a finding), then one summary line
  local t="$1" work="$BUILD/work/$1" found="$BUILD/findings/$1" log="$BUILD/logs/$1.log"
  mkdir -p "$work" "$found" "$(dirname "$log")"
  : >"$log"
  local before; before=$(find "$found" -type f | wc -l)
  local start=$SECONDS execs=0 left="$SECONDS_PER_TARGET"
  while [ "$left" -gt 0 ]; do
    local n; n=$(find "$found" -type f | wc -l)
    # The scratch corpus grows across runs; the committed seeds are read, never written.
    nice -n "${FUZZ_NICE:-19}" "$BUILD/tests/fuzz/fuzz_$t" "$work" "$ROOT/tests/fuzz/corpus/$(corpus_dir "$t")" \
      -max_total_time="$left" -rss_limit_mb=2048 -timeout=25 -print_final_stats=1 \
      -artifact_prefix="$found/" ${FUZZ_ARGS:-} >>"$log" 2>&1 || true
    local e; e=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -1 || true)
    execs=$((execs + ${e:-0}))
    echo "stat::number_of_executed_units: 0" >>"$log"  # so a run that dies early adds nothing twice
    # libFuzzer stops at a finding: go on with what is left of the time
    [ "$(find "$found" -type f | wc -l)" -gt "$n" ] || break
    left=$((SECONDS_PER_TARGET - (SECONDS - start)))
  done
  local after; after=$(find "$found" -type f | wc -l)
  printf '%-9s %6ss  executions %-10s corpus %-5s new findings %s (total %s in %s)\n' "$t" "$SECONDS_PER_TARGET" \
    "$execs" "$(find "$work" -type f | wc -l)" "$((after - before))" "$after" "$found"
  [ "$after" -eq "$before" ] || touch "$BUILD/new-findings"
}

JOBS="${FUZZ_JOBS:-1}"
rm -f "$BUILD/new-findings"
for t in "${SELECTED[@]}"; do
  run_one "$t" &
  while [ "$(jobs -rp | wc -l)" -ge "$JOBS" ]; do wait -n; done
done
wait
if [ -e "$BUILD/new-findings" ]; then
  echo "fuzz.sh: new findings (above): each is a bug" >&2
  exit 1
fi
