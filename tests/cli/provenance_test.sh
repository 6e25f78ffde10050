#!/usr/bin/env bash
# The provenance block (cli/provenance.cpp) in the JSON of campaign, validate and sensitivity,
# end to end on a tiny campaign (3 orifices x 1 run x 60 grains, 1 tau: seconds), and validate's
# one warning when gnuplot is missing (the figures' data and scripts stay) (issue 15).
#   provenance_test.sh PATH_TO_ANOMDIFF
set -euo pipefail
bin=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

"$bin" campaign --orifices 3.8,11,16 --runs 1 --grains 60 --width 20 --time 1 \
  --max-prep-time 0.5 --no-png --quiet --out c
ANOMDIFF_GNUPLOT=/nonexistent/gnuplot "$bin" validate --campaign c --no-verification --out r \
  --quiet >/dev/null 2>err.txt
"$bin" sensitivity --campaign c --alternative "again=c" --out s --quiet >/dev/null

check() {  # $1: JSON file; $2: the subcommand its command line must hold; $3: a word of units
  python3 - "$@" <<'PY'
import json, sys
path, sub, unit = sys.argv[1:]
p = json.load(open(path))["provenance"]
for key in ("program", "version", "commit", "build_type", "interface", "command_line", "units"):
    assert key in p, f"{path}: provenance lacks {key}: {p}"
assert p["program"] == "anomdiff" and p["interface"] == "command line", p
assert p["command_line"][1] == sub, f"{path}: {p['command_line']}"
assert unit in p["units"], f"{path}: units {p['units']!r} lack {unit!r}"
PY
}
check c/merged/campaign.json campaign "tau = sqrt(d/g)"
check r/claims.json validate "each claim's result"
check s/sensitivity.json sensitivity "each claim's result"
echo "campaign.json, claims.json, sensitivity.json: provenance present"

[[ $(grep -c 'figures not drawn' err.txt) == 1 ]] ||
  { echo "FAIL: expected one warning, got: $(cat err.txt)" >&2; exit 1; }
grep -q '^anomdiff: warning: [0-9]* of [0-9]* figures not drawn: .*gnuplot not found' err.txt
ls r/figures/*.gp >/dev/null && ls r/figures/*.dat >/dev/null
if compgen -G "r/figures/*.png" >/dev/null; then echo "FAIL: a PNG without gnuplot" >&2; exit 1; fi
echo "validate without gnuplot: one warning, data and scripts kept, no PNG"
