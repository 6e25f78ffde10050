#!/usr/bin/env bash
# HDF5 is opened on first use (core/detail/hdf5_library.hpp): the executable does not link it,
# and still writes H5MD (silo --h5md) and reads it (fit), with the results the CSV of the same
# run gives.
#   hdf5_on_demand_test.sh ANOMDIFF
set -euo pipefail
anomdiff=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if ldd "$anomdiff" | grep -i hdf5; then
  echo "FAIL: $anomdiff links HDF5 (above), which costs every process its start-up"
  exit 1
fi
"$anomdiff" silo --orifice 5 --grains 150 --width 12 --time 2 --seed 7 --max-prep-time 8 \
  --out "$work/run" --no-png --h5md --quiet
for kind in h5md csv; do
  "$anomdiff" fit "$work/run/trajectories.$kind" --bootstrap 0 --quiet >"$work/$kind.txt"
done
# The first line names the file and its format; everything after it must agree.
if ! diff <(tail -n +2 "$work/h5md.txt") <(tail -n +2 "$work/csv.txt"); then
  echo "FAIL: fit of the H5MD file differs from the fit of the CSV (above)"
  exit 1
fi
echo "anomdiff links no HDF5; H5MD written and read, fit identical to the CSV's ($(wc -l <"$work/csv.txt") lines)"
