#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, clang-14 with ASan + UBSan) in build-fuzz and runs each for
# a fixed time, starting from the committed seed corpus. Fails when a target crashes, leaks a
# non-InputError exception, trips a sanitizer or hangs; the reproducer is left in
# build-fuzz/artifacts/ (turn it into a test in tests/manipulators/regressions/).
# Usage: scripts/fuzz.sh [SECONDS]   (default 60 per target)
# SINGSCOPE_FUZZ_SEED (default 0: libFuzzer picks one) and SINGSCOPE_FUZZ_RUNS (default: no limit)
# make a run repeatable: with both set, a target replays the same input sequence up to the time
# limit, so CI reruns exactly what was checked clean (new ground is for runs without them).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
jobs=${SINGSCOPE_JOBS:-2}
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
  -DSINGSCOPE_FUZZ=ON -DSINGSCOPE_BUILD_TESTS=OFF -DSINGSCOPE_BUILD_BENCH=OFF >/dev/null
cmake --build build-fuzz -j"$jobs" --target fuzz_dh_file fuzz_expression >/dev/null
mkdir -p build-fuzz/artifacts
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
for target in dh_file expression; do
  # New inputs go to a scratch copy; the committed corpus stays as it is.
  work=build-fuzz/corpus-$target
  mkdir -p "$work"
  echo "fuzz_$target: ${seconds} s"
  if ! build-fuzz/fuzz/fuzz_$target -max_total_time="$seconds" -seed="${SINGSCOPE_FUZZ_SEED:-0}" \
         ${SINGSCOPE_FUZZ_RUNS:+-runs="$SINGSCOPE_FUZZ_RUNS"} -timeout=10 -rss_limit_mb=2048 -max_len=4096 \
         -artifact_prefix=build-fuzz/artifacts/$target- -print_final_stats=1 \
         "$work" fuzz/corpus/$target >build-fuzz/fuzz_$target.log 2>&1; then
    tail -n 60 build-fuzz/fuzz_$target.log >&2
    echo "fuzz.sh: fuzz_$target failed; reproducer(s): $(ls build-fuzz/artifacts/$target-* 2>/dev/null | tr '\n' ' ')" >&2
    status=1
  else
    grep -E '^stat::number_of_executed_units|^#[0-9]+.*DONE' build-fuzz/fuzz_$target.log | tail -n 2
  fi
done
exit $status
