#!/usr/bin/env bash
# The start-up floor of this machine: an empty main() linked against the libraries singscope
# needs, next to `singscope --version` and `analyze puma560`. It shows how much of the program's
# start-up is the dynamic loading of its dependencies (FLINT and libSingular are shipped by Debian
# as shared libraries only, linked BIND_NOW) rather than its own work.
# It also times first-touch page faults against one bulk MADV_POPULATE_WRITE of the same pages:
# on a VM where a fault is expensive, the loader's faults are most of a short run's time.
# Usage: bench/startup/floor.sh [path/to/singscope] [repetitions]   (needs g++ and perf)
set -euo pipefail
program=${1:-build/singscope}
reps=${2:-30}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo 'int main() { return 0; }' >"$work/empty.cpp"
build() {  # name, libraries...
  local name=$1
  shift
  g++ -O2 "$work/empty.cpp" -o "$work/$name" -Wl,--no-as-needed "$@"
}
build plain
build flint -lflint
build singular -lsingular-Singular -lsingular-polys -lsingular-factory -lsingular-omalloc
build flint_singular -lflint -lsingular-Singular -lsingular-polys -lsingular-factory \
  -lsingular-omalloc -lgmp -lmpfr -lntl
measure() {  # label, command...
  local label=$1
  shift
  perf stat -r "$reps" -x, -e task-clock,page-faults "$@" >/dev/null 2>"$work/stat" || true
  awk -F, -v label="$label" '
    $3 == "task-clock" { ms = $1 }
    $3 == "page-faults" { faults = $1 }
    END { printf "| %s | %.1f ms | %d |\n", label, ms, faults }' "$work/stat"
}
cat >"$work/faults.cpp" <<'CPP'
#include <sys/mman.h>

#include <chrono>
#include <cstdio>
#include <initializer_list>
#ifndef MADV_POPULATE_WRITE
#define MADV_POPULATE_WRITE 23
#endif
int main() {
  const std::size_t bytes = std::size_t{16} << 20, page = 4096;
  for (const bool bulk : {false, true}) {
    auto* p = static_cast<char*>(
        mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0));
    const auto start = std::chrono::steady_clock::now();
    if (bulk)
      madvise(p, bytes, MADV_POPULATE_WRITE);
    else
      for (std::size_t i = 0; i < bytes; i += page) p[i] = 1;
    const double us = std::chrono::duration<double, std::micro>(
                          std::chrono::steady_clock::now() - start).count();
    std::printf("%s: %.2f us a page (%zu pages)\n",
                bulk ? "one MADV_POPULATE_WRITE" : "first touch, one fault a page", us / (bytes / page),
                bytes / page);
    munmap(p, bytes);
  }
}
CPP
g++ -O2 "$work/faults.cpp" -o "$work/faults"
"$work/faults"
echo
echo "| run (perf stat -r $reps) | task-clock | page faults |"
echo "| --- | --- | --- |"
measure "empty main()" "$work/plain"
measure "empty main(), linked to FLINT" "$work/flint"
measure "empty main(), linked to libSingular (+ factory, polys, omalloc)" "$work/singular"
measure "empty main(), linked to FLINT, libSingular, GMP, MPFR, NTL" "$work/flint_singular"
measure "singscope --version" "$program" --version
out="$work/puma.json"
measure "singscope analyze puma560 --no-numeric --format json" "$program" analyze puma560 \
  --no-numeric --format json -o "$out"
