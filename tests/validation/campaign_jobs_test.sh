#!/usr/bin/env bash
# The campaign without MPI, through the CLI, on a tiny spec (2 orifices x 2 runs x 80 grains,
# preparation capped at 3 tau, 2 tau of discharge: one velocity-field window):
#  - --jobs 2 (two worker processes) and --jobs 1 give byte-identical merged outputs;
#  - re-running a finished campaign recomputes no run;
#  - a directory made with other settings is refused with exit 2, naming the run and setting;
#  - a run killed before its first checkpoint (config.json only) is restarted;
#  - SIGTERM to the campaign stops it with exit 130 and no merged/; re-running the same
#    command resumes from the checkpoints and gives the same merged outputs.
#   campaign_jobs_test.sh PATH_TO_ANOMDIFF
set -euo pipefail
bin=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
args=(campaign --orifices 3,4 --runs 2 --grains 80 --width 10 --time 2 --max-prep-time 3
      --sample-dt 0.05 --quiet)

same_merged() {  # $1, $2: campaign directories
  (cd "$1/merged" && ls) >"$work/la"
  (cd "$2/merged" && ls) >"$work/lb"
  cmp "$work/la" "$work/lb"
  grep -q '^D3_velocity_field.png$' "$work/la"
  while read -r f; do cmp "$1/merged/$f" "$2/merged/$f"; done <"$work/la"
}

"$bin" "${args[@]}" --jobs 1 --out "$work/j1"
"$bin" "${args[@]}" --jobs 2 --out "$work/j2"
grep -q '"mode": "jobs"' "$work/j2/campaign_timing.json"
same_merged "$work/j1" "$work/j2"
echo "--jobs 2 and --jobs 1: merged outputs byte-identical"

before=$(stat -c %Y.%s "$work"/j1/runs/*/*/trajectories.csv "$work"/j1/runs/*/*/timing.json)
sleep 1.1  # a rewritten file would get a later modification time
"$bin" "${args[@]}" --jobs 2 --out "$work/j1"
after=$(stat -c %Y.%s "$work"/j1/runs/*/*/trajectories.csv "$work"/j1/runs/*/*/timing.json)
[[ "$before" == "$after" ]] || { echo "FAIL: a finished run was recomputed" >&2; exit 1; }
grep -q '"runs_computed_now": 0' "$work/j1/campaign_timing.json"
echo "re-run of a finished campaign: no run recomputed"

set +e
"$bin" "${args[@]/#80/90}" --out "$work/j1" 2>"$work/err.txt"  # --grains 90
rc=$?
set -e
[[ $rc -eq 2 ]] || { echo "FAIL: mismatching settings gave exit $rc, expected 2" >&2; exit 1; }
grep -q "D3/seed0001" "$work/err.txt"
grep -q "silo.grains" "$work/err.txt"
echo "mismatching directory refused: $(head -c 160 "$work/err.txt")"

mkdir -p "$work/part/runs/D4/seed0002"
cp "$work/j1/runs/D4/seed0002/config.json" "$work/part/runs/D4/seed0002/"
"$bin" "${args[@]}" --out "$work/part"
same_merged "$work/j1" "$work/part"
echo "run with config.json but no checkpoint: restarted, same result"

# --checkpoint-every changes no result file, so this directory still matches the others.
"$bin" "${args[@]}" --jobs 2 --checkpoint-every 0.1 --out "$work/int" &
pid=$!
for _ in $(seq 1 3000); do
  compgen -G "$work/int/runs/*/*/checkpoint.bin" >/dev/null && break
  sleep 0.01
done
kill -TERM "$pid"
set +e
wait "$pid"
rc=$?
set -e
[[ $rc -eq 130 ]] || { echo "FAIL: SIGTERM gave exit $rc, expected 130" >&2; exit 1; }
[[ ! -e "$work/int/merged" ]] || { echo "FAIL: merged/ after an interruption" >&2; exit 1; }
"$bin" "${args[@]}" --jobs 2 --checkpoint-every 0.1 --out "$work/int"
same_merged "$work/j1" "$work/int"
echo "SIGTERM (exit 130) + re-run: resumed, merged outputs byte-identical"
