#!/usr/bin/env bash
# `anomdiff silo --lammps-deck DIR` (dem/lammps_deck.hpp, issue 17 item 5), end to end with
# LAMMPS (Debian's lmp, which scripts/setup.sh installs): a 150-grain silo's deck settles the
# pile, discharges with reinsertion, writes exits and a dump of the grains only, with ITEM: TIME,
# that `anomdiff fit` reads at the configuration's sample_dt; a configuration LAMMPS cannot
# reproduce is refused with exit 2 and leaves no directory. Seconds.
#   lammps_deck_test.sh PATH_TO_ANOMDIFF
set -euo pipefail
bin=$1
command -v lmp >/dev/null || { echo "lammps_deck_test: no lmp on PATH (scripts/setup.sh installs lammps)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

"$bin" silo --orifice 7 --grains 150 --width 14 --time 3 --max-prep-time 40 --seed 3 \
  --sample-dt 0.02 --lammps-deck deck --quiet
for f in config.json initial.data model.lmp prepare.lmp discharge.lmp grain.mol run.sh; do
  [[ -s deck/$f ]] || { echo "lammps_deck_test: deck/$f missing or empty" >&2; exit 1; }
done
grep -q "hertz 200000 100 tangential linear_nohistory 3 0.5 damping velocity$" deck/model.lmp
sh deck/run.sh
read -r steps settled < deck/prepare.txt
[[ $settled == yes ]] || { echo "lammps_deck_test: LAMMPS did not settle ($steps steps)" >&2; exit 1; }
exited=$(awk '{s += $2} END {print s + 0}' deck/exits.txt)
((exited > 0)) || { echo "lammps_deck_test: no grain left the silo" >&2; exit 1; }
/usr/bin/python3 - deck/trajectories.lammpstrj <<'PY'
import sys
lines = open(sys.argv[1]).read().split("\n")
assert lines[0] == "ITEM: TIME", lines[:2]
atoms = [i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS")]
assert lines[atoms[0]].split()[2:5] == ["id", "type", "x"], lines[atoms[0]]
n = int(lines[lines.index("ITEM: NUMBER OF ATOMS") + 1])
types = {lines[atoms[0] + 1 + k].split()[1] for k in range(n)}
assert types == {"1"}, f"walls in the dump: types {types}"
times = [float(lines[i + 1]) for i, l in enumerate(lines) if l == "ITEM: TIME"]
assert abs(times[1] - times[0] - 0.02) < 1e-9, times[:3]
PY
"$bin" fit deck/trajectories.lammpstrj --bootstrap 0 --json fit.json --quiet >/dev/null
/usr/bin/python3 - fit.json <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert abs(r["inputs"]["frame_dt"] - 0.02) < 1e-9, r["inputs"]["frame_dt"]
PY

set +e
"$bin" silo --orifice 7 --grains 150 --width 14 --polydispersity 0.1 --lammps-deck poly --quiet \
  2>err.txt
rc=$?
set -e
[[ $rc == 2 ]] || { echo "lammps_deck_test: polydisperse deck: exit $rc, expected 2" >&2; exit 1; }
grep -q "polydispersity" err.txt
[[ ! -e poly ]] || { echo "lammps_deck_test: a refused deck left poly/" >&2; exit 1; }
echo "lammps_deck_test: deck ran, $exited exits, fit read the dump"
