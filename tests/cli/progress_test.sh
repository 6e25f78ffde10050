#!/usr/bin/env bash
# Progress on stderr for the commands that can run long (issue 15), and --quiet turning it off:
#  - fit, msd and nlde report progress only to a terminal (their output is often piped into
#    scripts): run under script(1) for a pseudo-terminal; piped, their stderr stays empty;
#  - campaign, silo and validate report progress whenever stderr is not silenced (their runs
#    last minutes to hours and their logs are kept): piped here;
#  - with --quiet none of them writes anything to stderr.
#   progress_test.sh PATH_TO_ANOMDIFF SOURCE_DIR
set -euo pipefail
bin=$1
data=$2/tests/stats/data
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

on_tty() {  # runs "$@" with stdin, stdout and stderr on a pseudo-terminal; prints what it wrote
  local cmd
  printf -v cmd '%q ' "$@"
  script -qefc "$cmd" /dev/null
}
has() { grep -q -- "$2" <<<"$1" || { echo "FAIL: $3 lacks '$2': $1" >&2; exit 1; }; }
hasnt() { ! grep -q -- "$2" <<<"$1" || { echo "FAIL: $3 holds '$2': $1" >&2; exit 1; }; }
empty_stderr() {  # $1: what; then the command
  local what=$1
  shift
  "$@" 2>err.txt >/dev/null
  [[ ! -s err.txt ]] || { echo "FAIL: $what wrote to stderr: $(head -c 400 err.txt)" >&2; exit 1; }
}

out=$(on_tty "$bin" fit "$data/brownian.csv" --bootstrap 20)
has "$out" "^fit: reading" "fit on a terminal"
out=$(on_tty "$bin" fit "$data/brownian.csv" --bootstrap 20 --quiet)
hasnt "$out" "^fit: " "fit --quiet on a terminal"
empty_stderr "fit piped" "$bin" fit "$data/brownian.csv" --bootstrap 20
echo "fit: progress on a terminal, none piped or with --quiet"

out=$(on_tty "$bin" msd "$data/brownian.csv" --csv t.csv)
has "$out" "^msd: streaming" "msd on a terminal"
out=$(on_tty "$bin" msd "$data/brownian.csv" --csv t.csv --quiet)
hasnt "$out" "^msd: " "msd --quiet on a terminal"
empty_stderr "msd piped" "$bin" msd "$data/brownian.csv" --csv t.csv
echo "msd: progress on a terminal, none piped or with --quiet"

out=$(on_tty "$bin" nlde --nu 0.5 --t 10)
has "$out" "^nlde: " "nlde on a terminal"
out=$(on_tty "$bin" nlde --nu 0.5 --t 10 --quiet)
hasnt "$out" "^nlde: " "nlde --quiet on a terminal"
empty_stderr "nlde piped" "$bin" nlde --nu 0.5 --t 10
echo "nlde: progress on a terminal, none piped or with --quiet"

silo=(silo --orifice 4 --grains 60 --width 8 --max-prep-time 0.5 --time 0.5 --no-png)
"$bin" "${silo[@]}" --out s1 2>err.txt >/dev/null
has "$(cat err.txt)" "silo: " "silo"
empty_stderr "silo --quiet" "$bin" "${silo[@]}" --out s2 --quiet
echo "silo: progress, none with --quiet"

campaign=(campaign --orifices 4 --runs 1 --grains 20 --width 8 --time 0.1 --max-prep-time 0.1
          --no-png)
"$bin" "${campaign[@]}" --out c1 2>err.txt >/dev/null
has "$(cat err.txt)" "merged into" "campaign"
empty_stderr "campaign --quiet" "$bin" "${campaign[@]}" --out c2 --quiet
echo "campaign: progress, none with --quiet"

# validate runs for minutes: its first progress line comes before any work, so three seconds
# of it are enough to see the line, or, with --quiet, its absence.
set +e
timeout 3 "$bin" validate --quick --out v1 2>err.txt >/dev/null
timeout 3 "$bin" validate --quick --out v2 --quiet 2>errq.txt >/dev/null
set -e
has "$(cat err.txt)" "validate: verification" "validate"
[[ ! -s errq.txt ]] || { echo "FAIL: validate --quiet wrote: $(head -c 400 errq.txt)" >&2; exit 1; }
echo "validate: progress, none with --quiet"
