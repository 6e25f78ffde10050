#!/usr/bin/env bash
# A campaign made by LAMMPS (issue 17, item 5): `anomdiff silo --lammps-deck` writes a deck per
# orifice (3.8, 11, 16 d) and seed (1, 2), LAMMPS (Debian's lmp) runs each, and `anomdiff validate
# --campaign` analyses the decks' outputs as it analyses anomdiff's runs
# (validation/cases/lammps_run_data.hpp): exit 0, the report says the six runs were made by
# LAMMPS, and every silo claim (6-14) has a verdict computed from them. A minute on 2 cores.
#   lammps_campaign_test.sh PATH_TO_ANOMDIFF
set -euo pipefail
bin=$1
command -v lmp >/dev/null || { echo "lammps_campaign_test: no lmp on PATH (scripts/setup.sh installs lammps)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

for orifice in 3.8 11 16; do
  for seed in 1 2; do
    "$bin" silo --orifice "$orifice" --grains 500 --width 24 --time 12 --max-prep-time 40 \
      --seed "$seed" --lammps-deck "campaign/D$orifice/seed$seed" --quiet
  done
done
pids=()
for deck in campaign/D*/seed*; do
  sh "$deck/run.sh" &
  pids+=($!)
done
for pid in "${pids[@]}"; do wait "$pid"; done

"$bin" validate --campaign campaign --out report --no-verification --quiet >validate.txt
grep -q "3.8 d: 2 runs of 500 grains, 12 tau of discharge, made by LAMMPS; 11 d: 2 runs" report/report.md ||
  { echo "lammps_campaign_test: the report does not name the LAMMPS runs:" >&2; grep "Silo runs" report/report.md >&2; exit 1; }
/usr/bin/python3 - report/claims.json <<'PY'
import json, sys
doc = json.load(open(sys.argv[1]))
orifices = {o["orifice"]: o for o in doc["campaign"]["orifices"]}
assert sorted(orifices) == [3.8, 11, 16], orifices
for o in orifices.values():
    assert o["runs"] == 2 and o["lammps_runs"] == 2, o
claims = {c["id"]: c for c in doc["claims"]}
for i in range(6, 15):
    c = claims[i]
    assert c["verdict"] in ("holds", "fails", "inconclusive"), (i, c["verdict"])
    assert c.get("result"), (i, "no result")
print("lammps_campaign_test: claims 6-14 from 6 LAMMPS runs:",
      " ".join(f"{i}:{claims[i]['verdict']}" for i in range(6, 15)))
PY
