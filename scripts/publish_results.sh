#!/bin/bash
# Runs (or resumes) the paper's full campaign and the sensitivity campaigns, analyses them and
# writes what docs/results/ publishes: the full report (report.md, claims.json, figures, the
# merged flow rates and velocity fields, the campaign's wall time) and the sensitivity table.
#
#   bash scripts/publish_results.sh WORK [RUNS_PER_ALTERNATIVE]
#
# WORK holds the campaigns (tens of GB of trajectories; they are not published): WORK/full,
# WORK/flat_floor, WORK/clamped. Every campaign resumes where it stopped, so the script can be
# re-run after an interruption. RUNS_PER_ALTERNATIVE (default 2) is the number of runs per
# orifice of each alternative reading; the sensitivity table compares that many runs of each.
set -euo pipefail
work=${1:?usage: publish_results.sh WORK [RUNS_PER_ALTERNATIVE]}
alt_runs=${2:-2}
root=$(cd "$(dirname "$0")/.." && pwd)
bin="$root/build/release/cli/anomdiff"
# Reconfigure so that the build records the commit it is built from (claims.json "commit").
(cd "$root" && cmake --preset release >/dev/null && cmake --build build/release -j2 --target anomdiff >/dev/null)
out="$root/docs/results"
[ -x "$bin" ] || { echo "publish_results.sh: build first (bash scripts/run.sh builds $bin)" >&2; exit 2; }
mkdir -p "$work" "$out"

"$bin" campaign --full --jobs 2 --out "$work/full"
"$bin" campaign --full --runs "$alt_runs" --floor uniform --jobs 2 --out "$work/flat_floor"
"$bin" campaign --full --runs "$alt_runs" --clamp-normal-force --jobs 2 --out "$work/clamped"

"$bin" sensitivity --campaign "$work/full" --runs "$alt_runs" \
  --alternative "flat floor=$work/flat_floor" \
  --alternative "clamped normal force=$work/clamped" --out "$out"
"$bin" validate --full --campaign "$work/full" --sensitivity "$out/sensitivity.json" \
  --out "$out/full"
mkdir -p "$out/full/merged"
cp "$work/full/merged/campaign.json" "$work/full/merged/flow_rates.csv" "$out/full/merged/"
cp "$work/full/merged/"*_velocity_field.csv "$work/full/merged/"*_velocity_field.png \
  "$out/full/merged/"
cp "$work/full/campaign_timing.json" "$out/full/"
echo "published: $out/full/report.md, $out/sensitivity.md"
