#!/usr/bin/env bash
# The "performance at scale" table of BENCHMARKS.md in one run, singscope beside its peers on the
# same machine: the PUMA 560 analysis against SymPy and Maxima computing det J, the general 6R and
# 7R, random nR arms for n = 2 ... 8, the sampler against KDL + Eigen's JacobiSVD, and the 3R with
# a symbolic length. CPU times (user + sys of the whole process) are the figures to compare; the
# machine is usually shared, so compare ratios within one run.
# Usage: bench/scale_table.sh [build-dir]   (Release build with bench_numeric; needs perf, python3
# with SymPy, and maxima for the peer rows; a missing peer is reported, not fatal)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
program=$build/singscope
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cpu() {  # command... -> "user+sys" seconds on stdout (the command's own output discarded)
  /usr/bin/time -f "%U %S" -o "$work/time" "$@" >/dev/null 2>"$work/stderr" || true
  tail -n 1 "$work/time" | awk '{ printf "%.2f", $1 + $2 }'  # after any "exited with" line
}
outcome() {  # report.json -> one line: the singular set's state, else the genericity verdicts
  python3 - "$1" <<'PY'
import json, sys
try:
    d = json.load(open(sys.argv[1]))
except Exception as e:
    print(f"no report ({e.__class__.__name__})"); sys.exit()
s = d.get("singular_set")
verdicts = sorted({g.get("verdict", "?") for g in d.get("genericity", [])})
if s and s.get("rank", 0) and len(d.get("jacobian", {}).get("columns", [])) != s.get("rank"):
    state = "complete" if s.get("complete") else "complete: false"
    print(f"{len(s.get('components', []))} families, {state}; genericity {', '.join(verdicts)}")
else:
    print("genericity " + ", ".join(verdicts))
PY
}

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)," \
  "load average $(cut -d' ' -f1-3 /proc/loadavg), $(date -u +%F)"
echo

# Row 1: the PUMA 560, whole process, against the peers.
perf stat -r 20 -x, -e task-clock "$program" analyze puma560 --no-numeric --format json \
  -o "$work/puma.json" 2>"$work/stat" >/dev/null
puma_ms=$(awk -F, '$3 == "task-clock" { printf "%.1f", $1 }' "$work/stat")
sympy=$(cpu python3 bench/peers/sympy_det.py puma560)
if command -v maxima >/dev/null; then
  maxima=$(cpu maxima --very-quiet --batch=bench/peers/maxima_det.mac)
else
  maxima=""
fi
echo "| run | CPU | outcome |"
echo "| --- | --- | --- |"
echo "| \`analyze puma560 --no-numeric --format json\` (perf stat -r 20, task-clock) | $puma_ms ms | $(outcome "$work/puma.json") |"
echo "| SymPy \`bench/peers/sympy_det.py puma560\` (det J, trigsimp, factor) | $sympy s | singscope $(python3 -c "print(f'{$sympy * 1000 / $puma_ms:.0f}')")x faster |"
if [ -n "$maxima" ]; then
  echo "| Maxima \`bench/peers/maxima_det.mac\` (det J, trigsimp, factor) | $maxima s | singscope $(python3 -c "print(f'{$maxima * 1000 / $puma_ms:.0f}')")x faster |"
else
  echo "| Maxima | not installed | |"
fi

# Rows 2-4: random nR arms (exact rationals, no parallel or intersecting axes), the 3R with L.
for n in 2 3 4 5 6 7 8; do
  python3 bench/growth/random_arm.py "$n" >"$work/r$n.yaml"
  t=$(cpu "$program" analyze "$work/r$n.yaml" --no-numeric --format json -o "$work/r$n.json")
  if [ -s "$work/r$n.json" ]; then
    o=$(outcome "$work/r$n.json")
  else
    o="no report: $(grep -m1 -o 'error: [^:]*' "$work/stderr" || echo 'no message')"
  fi
  echo "| random ${n}R (\`random_arm.py $n\`), \`analyze --no-numeric\` | $t s | $o |"
done
cat >"$work/arm9.yaml" <<'YAML'
name: random 3R with a symbolic length (tests/cli/test_robustness, seed 1, arm 9)
convention: standard
parameters: {L: 0.35}
joints:
  - {type: R, a: L, alpha: -atan(5/12), d: 3/10}
  - {type: R, a: 3/10, alpha: -atan(5/12), d: 3/10}
  - {type: R, a: 3/10, alpha: -pi/2, d: L}
task: position
YAML
t=$(cpu "$program" analyze "$work/arm9.yaml" --no-numeric --format json -o "$work/arm9.json")
echo "| 3R with \`a: L\`, \`d: L\` (L = 0.35), \`analyze --no-numeric\` | $t s | $(outcome "$work/arm9.json") |"

# Row 5: the sampler against KDL + JacobiSVD (CPU time per sample, medians of 5).
"$build/bench/bench_numeric" \
  --benchmark_filter='puma6x6/(kdl_jacobian\+eigen_jacobisvd|batch8|sampler_threads/1)' \
  --benchmark_repetitions=5 --benchmark_min_time=0.3 --benchmark_report_aggregates_only=true \
  --benchmark_format=json >"$work/bench.json" 2>/dev/null
python3 - "$work/bench.json" <<'PY'
import json, sys
# items_per_second counts configurations (samples) in each of these benchmarks.
rate = {b["run_name"].split("/repeats")[0]: b["items_per_second"]
        for b in json.load(open(sys.argv[1]))["benchmarks"] if b.get("aggregate_name") == "median"}
find = lambda prefix: next(v for k, v in rate.items() if k.startswith(prefix))
kdl, kernel = find("puma6x6/kdl_jacobian"), find("puma6x6/batch8")
sampler = find("puma6x6/sampler_threads/1")
print(f"| `sample puma560 --threads 1` (bench_numeric, medians of 5) | {1e9 / sampler:.0f} ns a "
      f"sample | {sampler / kdl:.1f}x KDL + Eigen JacobiSVD ({1e9 / kdl:.0f} ns); the kernel alone "
      f"{kernel / kdl:.1f}x |")
PY
