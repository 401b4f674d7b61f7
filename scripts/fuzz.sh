#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) in build-fuzz/ and runs them (docs/fuzzing.md).
#   scripts/fuzz.sh [TARGET|all] [RUNS]     TARGET: case, csv or wav; RUNS: executions (default 1000000)
# Each target starts from a copy of fuzz/corpus/<target> in a temporary folder ($TMPDIR, else
# /dev/shm, else /tmp; the targets' scratch files go there too), so the repository's corpus is never
# filled with generated inputs; crash, leak and timeout reproducers are written to
# build-fuzz/artifacts/<target>/ (add a minimised one to fuzz/corpus/<target>/ by hand once fixed).
# The log of each run is build-fuzz/logs/<target>.log. Environment: JOBS (build, default 1),
# FUZZ_FLAGS (extra libFuzzer flags, e.g. "-max_total_time=600").
set -euo pipefail

ROOT="$(cd "$(dirname "$0")/.." && pwd)"
BUILD="$ROOT/build-fuzz"
TARGET="${1:-all}"
RUNS="${2:-1000000}"
JOBS="${JOBS:-1}"
ALL=(case csv wav)

if [ "$TARGET" = all ]; then targets=("${ALL[@]}")
elif [[ " ${ALL[*]} " == *" $TARGET "* ]]; then targets=("$TARGET")
else echo "fuzz.sh: unknown target '$TARGET' (case, csv, wav or all)" >&2; exit 2
fi

cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DRAILNOISE_FUZZ=ON \
  -DRAILNOISE_BUILD_BENCH=OFF -DRAILNOISE_NATIVE=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$BUILD" -j "$JOBS" --target "${targets[@]/#/fuzz_}"

# A memory file system if there is one: every execution writes a scratch file (fuzz_csv ran 13
# times slower with them on the disk).
scratch="${TMPDIR:-}"
if [ -z "$scratch" ] && [ -d /dev/shm ] && [ -w /dev/shm ]; then scratch=/dev/shm; fi
scratch="${scratch:-/tmp}"
work=""
trap '[ -n "$work" ] && rm -rf "$work"' EXIT

status=0
for t in "${targets[@]}"; do
  work="$(mktemp -d "$scratch/railnoise-fuzz-$t.XXXXXX")"
  cp -r "$ROOT/fuzz/corpus/$t" "$work/corpus"
  mkdir -p "$BUILD/artifacts/$t" "$BUILD/logs"
  log="$BUILD/logs/$t.log"
  echo "== fuzz_$t: $RUNS executions over a copy of fuzz/corpus/$t ($work), log $log"
  start=$(date +%s)
  # shellcheck disable=SC2086  # FUZZ_FLAGS is a list of flags
  if (cd "$work" && TMPDIR="$work" "$BUILD/fuzz/fuzz_$t" -runs="$RUNS" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
        -artifact_prefix="$BUILD/artifacts/$t/" ${FUZZ_FLAGS:-} corpus) >"$log" 2>&1; then
    result=ok
  else
    result="FAILED (see $log and $BUILD/artifacts/$t/)"
    status=1
  fi
  secs=$(( $(date +%s) - start ))
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  echo "   $result: ${execs:-?} executions in ${secs} s (${rate:-?} exec/s), corpus $(ls "$work/corpus" | wc -l) files"
  rm -rf "$work"
  work=""
done
exit $status
