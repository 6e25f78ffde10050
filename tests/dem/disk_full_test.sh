#!/usr/bin/env bash
# A silo run that fails on a full disk leaves a directory that is either resumable or reusable
# (issue 14, item 11). The full disk is a file size limit (ulimit -f, SIGXFSZ ignored: writes
# past it fail with EFBIG as on a full file system).
#   1. The limit is below the first checkpoint: exit 4, and --out can use the directory again
#      (the old run left config.json: "--out ... use --resume", "--resume ... no valid
#      checkpoint").
#   2. The limit is hit in the discharge: exit 4, and --resume finishes the run with files
#      byte-identical to an uninterrupted run's.
#   3. A .part stream cut shorter than every checkpoint wrote: --resume refuses, exit 2, naming
#      the file, and writes nothing (the old resume padded it with NULs and exited 0).
#   disk_full_test.sh PATH_TO_ANOMDIFF
set -euo pipefail
bin=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
args=(silo --orifice 4 --grains 100 --width 10 --time 1 --seed 5 --quiet --no-png
      --sample-dt 0.02 --max-prep-time 3 --threads 1)
fail() { echo "FAIL: $*" >&2; exit 1; }
limited() {  # $1: limit [KiB]; the rest: the command
  local limit=$1
  shift
  bash -c 'trap "" XFSZ; ulimit -f "$0"; exec "$@"' "$limit" "$@"
}

"$bin" "${args[@]}" --out "$work/ref"

set +e
limited 4 "$bin" "${args[@]}" --out "$work/early" 2>"$work/early.err"
rc=$?
set -e
((rc == 4)) || fail "disk full before the first checkpoint: exit $rc, expected 4"
grep -q "File too large" "$work/early.err" || fail "no reason in: $(cat "$work/early.err")"
"$bin" "${args[@]}" --out "$work/early" || fail "the directory of a failed start is not reusable"
cmp "$work/ref/trajectories.csv" "$work/early/trajectories.csv"

set +e
limited 40 "$bin" "${args[@]}" --out "$work/late" 2>"$work/late.err"
rc=$?
set -e
((rc == 4)) || fail "disk full in the discharge: exit $rc, expected 4"
[[ -f "$work/late/checkpoint.bin" ]] || fail "no checkpoint to resume from"
"$bin" silo --resume "$work/late" --quiet --no-png
for f in trajectories.csv trajectories.lammpstrj kinetic_energy.csv exits.csv surface.csv \
         summary.json; do
  cmp "$work/ref/$f" "$work/late/$f"
done

set +e
limited 40 "$bin" "${args[@]}" --out "$work/cut" 2>/dev/null
set -e
truncate -s 5 "$work/cut/trajectories.csv.part"
set +e
"$bin" silo --resume "$work/cut" --quiet --no-png 2>"$work/cut.err"
rc=$?
set -e
((rc == 2)) || fail "resume of a cut stream: exit $rc, expected 2"
grep -q "trajectories.csv.part holds 5 bytes" "$work/cut.err" || fail "$(cat "$work/cut.err")"
[[ ! -e "$work/cut/trajectories.csv" ]] || fail "a refused resume wrote trajectories.csv"
(($(stat -c %s "$work/cut/trajectories.csv.part") == 5)) || fail "the cut stream was changed"
echo "disk full: reusable before the first checkpoint, resumable after; cut streams refused"
