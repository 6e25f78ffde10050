#!/usr/bin/env bash
# The campaign without MPI, through the CLI, on a tiny spec (2 orifices x 2 runs x 80 grains,
# preparation capped at 3 tau, 2 tau of discharge: one velocity-field window):
#  - --jobs 2 (two worker processes) and --jobs 1 give byte-identical merged outputs;
#  - re-running a finished campaign recomputes no run;
#  - a directory made with other settings is refused with exit 2, naming the run and setting;
#  - a run killed before its first checkpoint (config.json only) is restarted;
#  - SIGTERM to the campaign stops it with exit 130 and no merged/; re-running the same
#    command resumes from the checkpoints and gives the same merged outputs;
#  - campaign.json's provenance names the command line that merged, and is the only part of
#    merged/ that another command line changes: a resume by another command line (another
#    --checkpoint-every, --jobs) is verified on the physics and not refused (issue 15).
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
  while read -r f; do
    if [[ $f == campaign.json ]]; then
      cmp <(without_provenance "$1/merged/$f") <(without_provenance "$2/merged/$f")
    else
      cmp "$1/merged/$f" "$2/merged/$f"
    fi
  done <"$work/la"
}

without_provenance() {  # campaign.json with its "provenance" key removed, keys in file order
  python3 -c 'import json, sys; j = json.load(open(sys.argv[1])); j.pop("provenance"); print(json.dumps(j, indent=2))' "$1"
}

provenance_has() {  # $1: campaign directory; $2...: words its command line must hold
  python3 - "$@" <<'PY'
import json, sys
p = json.load(open(sys.argv[1] + "/merged/campaign.json"))["provenance"]
assert p["program"] == "anomdiff" and p["version"] and p["commit"] and p["units"], p
missing = [w for w in sys.argv[2:] if w not in p["command_line"]]
assert not missing, f"command line {p['command_line']} lacks {missing}"
PY
}

"$bin" "${args[@]}" --jobs 1 --out "$work/j1"
"$bin" "${args[@]}" --jobs 2 --out "$work/j2"
grep -q '"mode": "jobs"' "$work/j2/campaign_timing.json"
same_merged "$work/j1" "$work/j2"
provenance_has "$work/j1" campaign --jobs 1
provenance_has "$work/j2" campaign --jobs 2
echo "--jobs 2 and --jobs 1: merged outputs byte-identical (campaign.json's provenance aside)"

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
provenance_has "$work/int" --checkpoint-every 0.1
echo "SIGTERM (exit 130) + re-run: resumed, merged outputs byte-identical"

# A resume by another command line and another build: the provenance on disk says another
# program made it; the physics (the spec and each run's config.json) is what is verified.
python3 - "$work/int/merged/campaign.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
j["provenance"]["commit"] = "another-build"
j["provenance"]["command_line"] = ["anomdiff", "campaign", "--somewhere-else"]
json.dump(j, open(sys.argv[1], "w"), indent=2)
PY
rm -rf "$work/int/runs/D4/seed0002"  # one run to redo, so that the resume computes
"$bin" "${args[@]}" --jobs 1 --checkpoint-every 0.5 --out "$work/int"
grep -q '"runs_computed_now": 1' "$work/int/campaign_timing.json"
same_merged "$work/j1" "$work/int"
provenance_has "$work/int" --jobs 1 --checkpoint-every 0.5
echo "resume by another command line and build: verified on the physics, provenance updated"
