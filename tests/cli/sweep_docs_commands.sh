#!/usr/bin/env bash
# Runs the command lines of docs/sweeps.md locally, as they are written there: the GNU parallel
# block (when parallel is installed), and the Slurm job script and submission through a stand-in
# `sbatch` that runs the job script once per array task with SLURM_ARRAY_TASK_ID set (and a
# --wrap command after it). Both merged outputs must equal the single process's byte for byte.
# Usage: sweep_docs_commands.sh PATH/TO/singscope SOURCE_DIR
set -euo pipefail
exe=$1
doc=$2/docs/sweeps.md
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/bin"
ln -s "$exe" "$work/bin/singscope"
export PATH="$work/bin:$PATH"

# The fenced block right after the line <!-- tested: NAME --> of the page.
block() {
  awk -v name="$1" '
    $0 == "<!-- tested: " name " -->" { armed = 1; next }
    armed && /^```/ { if (inside) exit; inside = 1; next }
    inside { print }' "$doc"
}
for name in parallel slurm-job slurm-submit; do
  [[ -n $(block "$name") ]] || { echo "docs/sweeps.md has no block '$name'" >&2; exit 1; }
done

# The stand-in sbatch: --parsable prints a job id; --array (option or #SBATCH line) runs the
# script once per task, in order; --wrap runs its command; --dependency is met by running in order.
cat >"$work/bin/sbatch" <<'EOF'
#!/usr/bin/env bash
set -euo pipefail
array="" wrap="" script="" parsable=0
for arg in "$@"; do
  case $arg in
    --parsable) parsable=1 ;;
    --array=*) array=${arg#--array=} ;;
    --wrap) wrap=next ;;
    --*) ;;
    *) if [[ $wrap == next ]]; then wrap=$arg; else script=$arg; fi ;;
  esac
done
if [[ -n $wrap && $wrap != next ]]; then
  bash -euo pipefail -c "$wrap"
else
  [[ -n $array ]] || array=$(sed -n 's/^#SBATCH --array=\([0-9-]*\).*/\1/p' "$script")
  [[ $array =~ ^([0-9]+)-([0-9]+)$ ]] || { echo "sbatch stand-in: no --array in $script" >&2; exit 1; }
  for ((id = BASH_REMATCH[1]; id <= BASH_REMATCH[2]; ++id)); do
    SLURM_ARRAY_TASK_ID=$id bash -euo pipefail "$script" >"sweep-$id.log" 2>&1
  done
fi
if ((parsable)); then echo 4242; fi
EOF
chmod +x "$work/bin/sbatch"

# A small sweep (6 points, so shards of 2, 2, 1 and 1) and its single-process output.
cd "$work"
cat >sweep.yaml <<'EOF'
robot: orthogonal3r
parameters:
  a1: {grid: [0, 1, 3]}
  d2: {values: [0, 0.5]}
options: {numeric: false}
EOF
singscope sweep sweep.yaml -o single.jsonl
[[ $(wc -l <single.jsonl) -eq 6 ]] || { echo "expected 6 lines from the single process" >&2; exit 1; }

if command -v parallel >/dev/null; then
  mkdir gnu && cp sweep.yaml gnu/ && (cd gnu && bash -euo pipefail -c "$(block parallel)")
  cmp gnu/merged.jsonl single.jsonl
  grep -q "sweep of 6 design points" gnu/summary.txt
  echo "GNU parallel lines: merged output equals the single process"
else
  echo "GNU parallel is not installed (scripts/setup-debian.sh installs it): its lines were not run"
fi

mkdir slurm && cp sweep.yaml slurm/
(cd slurm && block slurm-job >sweep.sbatch && bash -euo pipefail -c "$(block slurm-submit)")
cmp slurm/merged.jsonl single.jsonl
grep -q "sweep of 6 design points" slurm/summary.txt
for id in 0 1 2 3; do [[ -s slurm/part-$id.jsonl ]]; done
echo "Slurm lines: merged output equals the single process"
