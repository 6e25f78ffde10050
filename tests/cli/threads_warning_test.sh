#!/usr/bin/env bash
# `silo --threads N` above the CPUs the process may run on (here 1, by taskset) warns once on
# stderr, even with --quiet, and changes no result; within them it says nothing.
#   threads_warning_test.sh PATH_TO_ANOMDIFF
set -euo pipefail
bin=$(realpath "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
run() {  # $1: threads, $2: output directory
  taskset -c 0 "$bin" silo --orifice 4 --grains 50 --width 10 --max-prep-time 0.01 --time 0.01 \
    --threads "$1" --out "$2" --quiet --no-png --no-lammps-dump 2>"$2.err"
}
run 2 two
run 1 one
grep -q "silo: warning: --threads: 2 threads on 1 CPU run slower than 1 would" two.err ||
  { echo "FAIL: no warning for 2 threads on 1 CPU: $(cat two.err)" >&2; exit 1; }
[[ $(wc -l <two.err) -eq 1 ]] || { echo "FAIL: more than the warning: $(cat two.err)" >&2; exit 1; }
[[ ! -s one.err ]] || { echo "FAIL: 1 thread on 1 CPU wrote: $(cat one.err)" >&2; exit 1; }
for f in trajectories.csv exits.csv summary.json; do
  cmp "one/$f" "two/$f" || { echo "FAIL: $f differs between 1 and 2 threads" >&2; exit 1; }
done
echo "thread warning: ok"
