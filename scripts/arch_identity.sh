#!/usr/bin/env bash
# Byte-identity check for refactors that must not change behaviour (issue 16): writes the
# outputs of a fixed set of small runs to OUT, and with a BASELINE directory diffs them against
# it (exit 1 on any difference). Wall-clock figures are removed first; everything else must
# match byte for byte.
#   bash scripts/arch_identity.sh BUILD_DIR OUT [BASELINE] [SILO_DATA]
# SILO_DATA: a prepared silo written by bench/dem_silo_bench (WORK/silo.data); with it the
# state hashes of bench/dem_step_bench (1 and 2 threads) are compared too.
set -euo pipefail
build=$(realpath "$1")
out=$2
baseline=${3:-}
silo_data=${4:-}
bin=$build/cli/anomdiff
data=$(dirname "$0")/../tests/stats/data
rm -rf "$out"
mkdir -p "$out"
out=$(realpath "$out")
data=$(realpath "$data")

# Drops the wall-clock keys of a JSON file (they differ from run to run), keeps the rest.
strip_timing() {
  /usr/bin/python3 - "$1" <<'EOF'
import json, re, sys
path = sys.argv[1]
clock = re.compile(r"wall|seconds|particle_steps_per_second|cpu_time|elapsed|^commit$")
def strip(v):
    if isinstance(v, dict):
        return {k: strip(x) for k, x in v.items() if not clock.search(k)}
    if isinstance(v, list):
        return [strip(x) for x in v]
    return v
with open(path) as f:
    doc = json.load(f)
with open(path, "w") as f:
    json.dump(strip(doc), f, indent=1, sort_keys=False)
    f.write("\n")
EOF
}

# Runs a command, keeps its exit code, stdout and stderr (timing figures filtered out).
record() {
  local name=$1
  shift
  set +e
  "$@" >"$out/$name.stdout" 2>"$out/$name.stderr"
  echo $? >"$out/$name.rc"
  set -e
  # the silo's progress lines come every 2 s of wall clock
  sed -i -E '/^silo: (preparing, t =|discharge t =)/d; s/[0-9.e+-]+ particle-steps\/s/N particle-steps\/s/g; s/; [0-9.]+ s$/; N s/' \
    "$out/$name.stdout" "$out/$name.stderr"
}

cd "$out"
cp -r "$data" data  # relative paths: the messages name the file
data=data
# stats: fit on the test data, every format
record fit_csv "$bin" fit "$data/brownian.csv" --json fit_csv.json --threads 1
record fit_csv_aging "$bin" fit "$data/brownian.csv" --msd aging --bootstrap 50 --seed 3 \
  --json fit_csv_aging.json --threads 2
record fit_dump "$bin" fit "$data/brownian.dump" --json fit_dump.json --threads 1
record fit_single "$bin" fit "$data/single_particle.csv" --json fit_single.json --threads 1
record fit_nan "$bin" fit "$data/nan.csv"
record fit_empty "$bin" fit "$data/empty.csv"
record fit_wrong "$bin" fit "$data/wrong_columns.csv"
# nlde: a few parameter sets
record nlde_a "$bin" nlde --nu 0.5 --D 1 --t0 1 --t 10 --cells 101 --json nlde_a.json --csv nlde_a.csv
record nlde_b "$bin" nlde --nu 1.5 --D 0.5 --t0 0.5 --t 4 --cells 81 --half-line --json nlde_b.json
record nlde_c "$bin" nlde --nu 0.8 --D 1 --t0 1 --t 3 --cells 61 --initial gaussian \
  --times 1.5,2,3 --json nlde_c.json
record nlde_d "$bin" nlde --nu 0.5 --D 1 --t0 1 --t 5 --self-similar --cells 61 --json nlde_d.json
# qgaussian
record qg_a "$bin" qgaussian --q 1.5 --unit-variance --json qg_a.json
record qg_b "$bin" qgaussian --q 0.5 --scale 2 --points 11
# dem: a short silo run with a fixed seed, a pile and a run from it, a resume of a finished run
record silo "$bin" silo --orifice 5 --grains 150 --width 12 --time 3 --seed 7 --max-prep-time 8 \
  --threads 2 --out silo --json silo.json --no-png
record pile "$bin" silo --orifice 5 --grains 150 --width 12 --seed 7 --max-prep-time 8 --threads 1 \
  --prepare-pile pile.bin --json pile.json --quiet
record from_pile "$bin" silo --orifice 5 --grains 150 --width 12 --time 3 --seed 7 \
  --max-prep-time 8 --threads 1 --from-pile pile.bin --out from_pile --no-png
record resume_done "$bin" silo --resume silo --threads 1 --no-png
record resume_differ "$bin" silo --resume silo --seed 8 --threads 1 --no-png
record silo_exists "$bin" silo --orifice 5 --out silo --no-png
rm -f silo/timing.json from_pile/timing.json
shopt -s nullglob
for f in *.json silo/*.json from_pile/*.json; do strip_timing "$f"; done
# The checkpoints hold wall-clock seconds; their simulation state is in the outputs.
rm -f silo/checkpoint*.bin from_pile/checkpoint*.bin
if [[ -n "$silo_data" ]]; then
  "$build/bench/dem_step_bench" "$silo_data" 600 1 2 | sed -E 's/, [0-9.e+]+ particle-steps\/s wall, [0-9.e+]+ per CPU-s//' >step_bench.txt
fi
if [[ -n "$baseline" ]]; then
  if diff -r "$baseline" "$out"; then
    echo "arch_identity: identical to $baseline"
  else
    echo "arch_identity: DIFFERENT from $baseline" >&2
    exit 1
  fi
fi
