#!/usr/bin/env bash
# The campaign's MPI path: a tiny campaign (2 orifices x 2 runs x 80 grains, preparation capped
# at 3 tau, 2 tau of discharge) run with `mpirun -np 2` and with `mpirun -np 1` into two
# directories; the merged outputs must be byte-identical (merge in seed order, static
# assignment), campaign.json's provenance (the command line that merged: --out differs) aside,
# and the 2-rank run must really have used 2 ranks.
#   campaign_mpi_test.sh PATH_TO_ANOMDIFF PATH_TO_MPIEXEC
set -euo pipefail
bin=$1
mpiexec=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# OpenMPI refuses to run as root (as in CI containers) without these two.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
args=(campaign --orifices 3,4 --runs 2 --grains 80 --width 10 --time 2 --max-prep-time 3
      --sample-dt 0.05 --quiet)
# --oversubscribe: 2 ranks on a machine that may have fewer free cores; --bind-to none so the
# ranks' OpenMP threads are not pinned to one core each on a shared CI machine.
mpi=("$mpiexec" --oversubscribe --bind-to none)

"${mpi[@]}" -np 2 "$bin" "${args[@]}" --out "$work/np2"
"${mpi[@]}" -np 1 "$bin" "${args[@]}" --out "$work/np1"

grep -q '"mode": "mpi"' "$work/np2/campaign_timing.json"
grep -q '"processes": 2' "$work/np2/campaign_timing.json"
grep -q '"processes": 1' "$work/np1/campaign_timing.json"
(cd "$work/np1/merged" && ls) >"$work/list1"
(cd "$work/np2/merged" && ls) >"$work/list2"
cmp "$work/list1" "$work/list2"
grep -q '^D3_velocity_field.csv$' "$work/list1"
grep -q '^D4_velocity_field.png$' "$work/list1"  # gnuplot's PNG is deterministic too
grep -q '^campaign.json$' "$work/list1"
without_provenance() {  # campaign.json with its "provenance" key removed
  python3 -c 'import json, sys; j = json.load(open(sys.argv[1])); j.pop("provenance"); print(json.dumps(j, indent=2))' "$1"
}
while read -r f; do
  if [[ $f == campaign.json ]]; then
    cmp <(without_provenance "$work/np1/merged/$f") <(without_provenance "$work/np2/merged/$f")
  else
    cmp "$work/np1/merged/$f" "$work/np2/merged/$f"
  fi
done <"$work/list1"
python3 - "$work/np2" <<'PY'
import json, sys
p = json.load(open(sys.argv[1] + "/merged/campaign.json"))["provenance"]
assert p["program"] == "anomdiff" and sys.argv[1] in p["command_line"], p
PY
echo "mpirun -np 2 and -np 1: merged outputs byte-identical ($(wc -l <"$work/list1") files)"
