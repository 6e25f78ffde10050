#!/usr/bin/env bash
# `anomdiff msd` end to end on a small silo's outputs: the aging MSD streamed from the LAMMPS
# dump, the H5MD file and the CSV gives one table; it is fit's aging MSD of the same file (within
# the rounding bound that tests/stats/streaming_msd_test.cpp derives: 1e-12 relative is far
# above it for 127 tracks); a particle-major file is read whole instead, with a warning; rows out
# of time order on standard input and a time-averaged --t-ref are usage errors (exit 2, one line
# naming the line or the option).
#   msd_streamed_test.sh ANOMDIFF
set -euo pipefail
anomdiff=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
"$anomdiff" silo --orifice 5 --grains 150 --width 12 --time 2 --seed 7 --max-prep-time 8 \
  --out run --no-png --h5md --quiet
for f in lammpstrj h5md csv; do
  "$anomdiff" msd "run/trajectories.$f" --csv "$f.csv" --json "$f.json"
done
# Written again over the table of the first run (a file, replaced whole).
"$anomdiff" msd run/trajectories.csv --csv csv.csv
# The first line names the file and its format; the rest must agree to the digit.
for f in lammpstrj h5md; do
  if ! diff <(tail -n +2 "$f.csv") <(tail -n +2 csv.csv); then
    echo "FAIL: the streamed MSD of the $f file differs from the CSV's (above)"
    exit 1
  fi
done
"$anomdiff" fit run/trajectories.lammpstrj --bootstrap 0 --quiet --json fit.json >/dev/null
/usr/bin/python3 - <<'PY'
import json
fit, msd = json.load(open("fit.json")), json.load(open("lammpstrj.json"))
assert msd["inputs"]["streamed"] is True, msd["inputs"]
for axis in ("x", "y"):
    want = fit["axes"][axis]["msd"]
    assert want["kind"] == "aging", want["kind"]
    assert [round(t / msd["inputs"]["frame_dt"]) for t in want["tau"]] == msd["msd"]["lag"]
    assert want["pairs"] == msd["msd"]["count"], "track counts differ"
    worst = max(abs(a - b) / b for a, b in zip(msd["msd"][axis], want["msd"]))
    assert worst < 1e-12, f"{axis}: relative difference {worst}"
print("streamed aging MSD = fit's over", len(want["msd"]), "lags")
PY
# The same tracks particle-major (sorted by id): not streamed but read whole, with a warning
# naming the first row that goes back in time, and the same table (the same tracks; the sums in
# the read's order, so to rounding: 1e-12 relative as above).
{ head -1 run/trajectories.csv; tail -n +2 run/trajectories.csv | sort -t, -k1,1n -s; } >by_id.csv
"$anomdiff" msd by_id.csv --csv by_id.out --json by_id.json 2>err.txt
if [[ $(wc -l <err.txt) -ne 1 ]] || ! grep -q "warning: by_id.csv:[0-9]*: .*time order.*read whole" err.txt; then
  echo "FAIL: rows out of time order gave:"; cat err.txt; exit 1
fi
/usr/bin/python3 - <<'PY'
import json
a, b = json.load(open("csv.json")), json.load(open("by_id.json"))
assert a["inputs"]["streamed"] is True and b["inputs"]["streamed"] is False
assert a["msd"]["lag"] == b["msd"]["lag"] and a["msd"]["count"] == b["msd"]["count"]
for axis in ("x", "y"):
    worst = max(abs(u - v) / v for u, v in zip(a["msd"][axis], b["msd"][axis]))
    assert worst < 1e-12, f"{axis}: relative difference {worst}"
PY
# From standard input it cannot be read twice: refused, exit 2, one line naming the row.
set +e
"$anomdiff" msd - <by_id.csv >/dev/null 2>err.txt
rc=$?
set -e
if [[ $rc -ne 2 || $(wc -l <err.txt) -ne 1 ]] || ! grep -q "<stdin>:[0-9]*: .*time order" err.txt; then
  echo "FAIL: rows out of time order on stdin gave rc $rc and:"; cat err.txt; exit 1
fi
# The time-averaged kind reads the tracks (any order) and takes no reference time.
"$anomdiff" msd by_id.csv --kind time-averaged --max-lag 50 --csv ta.csv
[[ $(grep -vc '^#' ta.csv) -eq 51 ]] || { echo "FAIL: time-averaged table:"; cat ta.csv; exit 1; }
set +e
"$anomdiff" msd by_id.csv --kind time-averaged --t-ref 0 >/dev/null 2>err.txt
rc=$?
set -e
if [[ $rc -ne 2 ]] || ! grep -q -- "--t-ref" err.txt; then
  echo "FAIL: --t-ref with the time-averaged kind gave rc $rc and:"; cat err.txt; exit 1
fi
echo "msd: one table from three formats, fit's MSD, refusals as expected"
