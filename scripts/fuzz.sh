#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, clang-14 with ASan + UBSan) in build-fuzz and runs each of
# them (DH files, expressions, URDF, parallel-mechanism files) from the committed seed corpus.
# Fails when a target crashes, leaks a non-InputError exception, trips a sanitizer or hangs; the
# reproducer is left in build-fuzz/artifacts/ (turn it into a test in tests/manipulators/regressions/).
# Usage: scripts/fuzz.sh [SECONDS] [EXPLORE_SECONDS]   (defaults 60 and 0 per target)
# SINGSCOPE_FUZZ_SEED (default 0: libFuzzer picks one) and SINGSCOPE_FUZZ_RUNS (default: no limit)
# make the first run repeatable: with both set, a target replays the same input sequence up to the
# time limit, so CI reruns exactly what was checked clean.
# EXPLORE_SECONDS > 0 adds, after that, an unseeded run of that many seconds per target on new
# ground. It is a report, not a gate: what it finds is printed (with the seed that found it) and its
# reproducers are kept in build-fuzz/artifacts/explore-*, but the script's status stays that of the
# repeatable run, so that CI does not pass or fail by luck. SINGSCOPE_FUZZ_EXPLORE_FAILS=1 makes a
# finding fail the script too.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
explore=${2:-0}
jobs=${SINGSCOPE_JOBS:-2}
targets=(dh_file expression urdf parallel)
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
  -DSINGSCOPE_FUZZ=ON -DSINGSCOPE_BUILD_TESTS=OFF -DSINGSCOPE_BUILD_BENCH=OFF >/dev/null
cmake --build build-fuzz -j"$jobs" --target "${targets[@]/#/fuzz_}" >/dev/null
mkdir -p build-fuzz/artifacts
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

# run TARGET SECONDS SEED RUNS ARTIFACT_PREFIX LOG: one libFuzzer run; prints inputs and inputs/s.
run() {
  local target=$1 time=$2 seed=$3 runs=$4 prefix=$5 log=$6
  # New inputs go to a scratch copy; the committed corpus stays as it is.
  local work=build-fuzz/corpus-$target
  mkdir -p "$work"
  if build-fuzz/fuzz/fuzz_$target -max_total_time="$time" -seed="$seed" ${runs:+-runs="$runs"} -timeout=10 \
       -rss_limit_mb=2048 -max_len=4096 -artifact_prefix="$prefix" -print_final_stats=1 \
       "$work" fuzz/corpus/$target >"$log" 2>&1; then
    local units rate
    units=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
    rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -n 1)
    echo "fuzz_$target: ${units:-?} inputs, ${rate:-?} inputs/s, clean ($(grep -m1 -o 'Seed: [0-9]*' "$log"))"
    return 0
  fi
  return 1
}

status=0
for target in "${targets[@]}"; do
  echo "fuzz_$target: ${seconds} s${SINGSCOPE_FUZZ_RUNS:+ or $SINGSCOPE_FUZZ_RUNS inputs}, seed ${SINGSCOPE_FUZZ_SEED:-0}"
  if ! run "$target" "$seconds" "${SINGSCOPE_FUZZ_SEED:-0}" "${SINGSCOPE_FUZZ_RUNS:-}" \
         "build-fuzz/artifacts/$target-" "build-fuzz/fuzz_$target.log"; then
    tail -n 60 "build-fuzz/fuzz_$target.log" >&2
    echo "fuzz.sh: fuzz_$target failed; reproducer(s): $(ls build-fuzz/artifacts/$target-* 2>/dev/null | tr '\n' ' ')" >&2
    status=1
  fi
done

found=0
if [ "$explore" != 0 ]; then
  for target in "${targets[@]}"; do
    echo "fuzz_$target: exploring ${explore} s, unseeded"
    if ! run "$target" "$explore" 0 "" "build-fuzz/artifacts/explore-$target-" "build-fuzz/explore_$target.log"; then
      tail -n 40 "build-fuzz/explore_$target.log"
      echo "fuzz.sh: FINDING by the exploring run of fuzz_$target ($(grep -m1 -o 'Seed: [0-9]*' "build-fuzz/explore_$target.log")):" \
           "reproducer(s) $(ls build-fuzz/artifacts/explore-$target-* 2>/dev/null | tr '\n' ' ')"
      found=1
    fi
  done
  if [ "$found" = 1 ]; then
    echo "fuzz.sh: the exploring run found input(s) the repeatable run has not seen fail (above);" \
         "this run's status does not depend on it${SINGSCOPE_FUZZ_EXPLORE_FAILS:+ (SINGSCOPE_FUZZ_EXPLORE_FAILS is set: it does)}"
    [ -n "${SINGSCOPE_FUZZ_EXPLORE_FAILS:-}" ] && status=1
  else
    echo "fuzz.sh: the exploring run found nothing in ${explore} s per target (new ground, not a proof)"
  fi
fi
exit $status
