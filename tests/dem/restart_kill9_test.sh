#!/usr/bin/env bash
# Checkpoint/restart bit-identity: a small silo run killed with SIGKILL mid-discharge and
# resumed (with a different thread count) must produce byte-identical trajectories, fields,
# flow rate and summary to an uninterrupted run. Also: resuming with a different setting is
# refused with exit code 2, and SIGTERM leaves a resumable checkpoint.
#   restart_kill9_test.sh PATH_TO_ANOMDIFF
set -euo pipefail
bin=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The preparation is capped at 6 tau (the outlet opens mid-settling): only the restart matters.
args=(silo --orifice 4 --grains 150 --width 10 --time 4 --seed 3 --quiet --no-png
      --sample-dt 0.02 --max-prep-time 6 --follow-time 1)

"$bin" "${args[@]}" --threads 1 --out "$work/ref"

kill_when_discharging() {  # $1: out dir, $2: signal
  local dir=$1 sig=$2
  "$bin" "${args[@]}" --threads 1 --checkpoint-every 0.25 --out "$dir" &
  local pid=$!
  for _ in $(seq 1 6000); do
    local size
    size=$(stat -c %s "$dir/trajectories.csv.part" 2>/dev/null || echo 0)
    ((size > 20000)) && break
    sleep 0.01
  done
  kill "-$sig" "$pid"
  wait "$pid" || true
  if [[ -f "$dir/summary.json" ]]; then
    echo "FAIL: the run finished before it was killed" >&2
    exit 1
  fi
}

kill_when_discharging "$work/killed" KILL
"$bin" silo --resume "$work/killed" --threads 2 --quiet --no-png
for f in trajectories.csv trajectories.lammpstrj kinetic_energy.csv velocity_field.csv \
         flow_rate.csv exits.csv surface.csv summary.json; do
  cmp "$work/ref/$f" "$work/killed/$f"
done
echo "kill -9 + resume: byte-identical"

kill_when_discharging "$work/termed" TERM
set +e
"$bin" silo --resume "$work/termed" --orifice 5 --quiet --no-png 2>"$work/err.txt"
rc=$?
set -e
if [[ $rc -ne 2 ]]; then
  echo "FAIL: resume with a different --orifice gave exit $rc, expected 2" >&2
  exit 1
fi
grep -q "silo.orifice" "$work/err.txt"
"$bin" silo --resume "$work/termed" --threads 1 --quiet --no-png
cmp "$work/ref/trajectories.csv" "$work/termed/trajectories.csv"
cmp "$work/ref/exits.csv" "$work/termed/exits.csv"
cmp "$work/ref/summary.json" "$work/termed/summary.json"
# Resuming a finished run reports it and rewrites nothing.
"$bin" silo --resume "$work/termed" --quiet --no-png
cmp "$work/ref/trajectories.csv" "$work/termed/trajectories.csv"
cmp "$work/ref/summary.json" "$work/termed/summary.json"
echo "SIGTERM + resume: byte-identical; mismatched resume refused"

# Prepared piles through the CLI: --prepare-pile, then --from-pile gives the direct run's files;
# a pile of another seed is refused with exit 2 naming protocol.seed, and nothing is written.
"$bin" "${args[@]}" --prepare-pile "$work/seed3.pile"
"$bin" "${args[@]}" --threads 2 --from-pile "$work/seed3.pile" --out "$work/from_pile"
for f in trajectories.csv exits.csv kinetic_energy.csv velocity_field.csv flow_rate.csv \
         summary.json; do
  cmp "$work/ref/$f" "$work/from_pile/$f"
done
set +e
other_seed=(silo --orifice 4 --grains 150 --width 10 --time 4 --seed 4 --quiet --no-png
            --sample-dt 0.02 --max-prep-time 6 --follow-time 1)
"$bin" "${other_seed[@]}" --from-pile "$work/seed3.pile" --out "$work/refused" 2>"$work/err2.txt"
rc=$?
set -e
if [[ $rc -ne 2 || -e "$work/refused" ]]; then
  echo "FAIL: a pile of another seed gave exit $rc (expected 2) or left output" >&2
  exit 1
fi
grep -q "protocol.seed" "$work/err2.txt"
echo "prepared pile: byte-identical to the direct run; other seed refused"
