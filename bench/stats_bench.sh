#!/usr/bin/env bash
# stats benchmarks against the Python peers, on the same files, in one run:
#   1. time-averaged MSD (x + y) of N_TRACKS x N_FRAMES Brownian tracks: ours (FFTW) vs numpy FFT;
#   2. the same on a subset (MDA_TRACKS x MDA_FRAMES) vs MDAnalysis EinsteinMSD (fft=False:
#      its fft=True needs tidynamics, which Debian does not package);
#   3. the q fit of Q_SAMPLES q-Gaussian samples (q = 1.5): ours vs scipy.stats.t.fit;
#   4. fit: the whole `anomdiff fit` of a FIT_PARTICLES x FIT_FRAMES CSV (default 1000 x 500)
#      against the numpy/scipy peer doing the same steps (stats_peers.py fit), for both MSD
#      kinds, with --bootstrap 0 (the peer does no resampling); best of FIT_RUNS runs each
#      (the machine is shared: the best run is the least disturbed one), wall time of the whole
#      process for ours, of the work after the imports for the peer;
#   5. scale: a SCALE_PARTICLES x SCALE_FRAMES LAMMPS dump (default 10^5 x 10^3 = 10^8
#      samples, ~3.7 GB in /tmp, checked against the free space and deleted after), read and
#      fitted by `anomdiff fit` under /usr/bin/time -v: wall time, peak resident memory,
#      bytes per sample and the read passes (2: one coordinate at a time, files >= 1 GiB);
#      then `anomdiff msd` (the aging MSD in one streaming pass) on the same dump: wall time,
#      peak memory, and its largest difference from the fit's MSD.
# Prints each time, peak memory, the agreement and the ratios.
#   bench/stats_bench.sh [BUILD_DIR]      (default build/release; needs targets stats_bench and
#                                          anomdiff)
#   CASES="fit scale" bench/stats_bench.sh   runs only the named cases (msd mda qfit fit scale)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build/release}"
N_TRACKS="${N_TRACKS:-5000}" N_FRAMES="${N_FRAMES:-10000}"
MDA_TRACKS="${MDA_TRACKS:-200}" MDA_FRAMES="${MDA_FRAMES:-1000}"
Q_SAMPLES="${Q_SAMPLES:-10000000}"
FIT_PARTICLES="${FIT_PARTICLES:-1000}" FIT_FRAMES="${FIT_FRAMES:-500}" FIT_RUNS="${FIT_RUNS:-3}"
SCALE_PARTICLES="${SCALE_PARTICLES:-100000}" SCALE_FRAMES="${SCALE_FRAMES:-1000}"
CASES="${CASES:-msd mda qfit fit scale}"
cmake --build "$build" --target stats_bench anomdiff -j 2 >/dev/null
bench="$build/bench/stats_bench"
anomdiff="$build/cli/anomdiff"
py=/usr/bin/python3
peers="$root/bench/peers/stats_peers.py"
work="$(mktemp -d /tmp/anomdiff-stats-bench.XXXXXX)"
trap 'rm -rf "$work"' EXIT
seconds() { sed -n 's/.* \([0-9.]*\) s, peak.*/\1/p' | head -1; }
run_case() { [[ " $CASES " == *" $1 "* ]]; }

if run_case msd || run_case mda; then
"$bench" msd-generate "$work/pos.f64" "$N_TRACKS" "$N_FRAMES" 7
fi
if run_case msd; then
echo "== MSD: $N_TRACKS tracks x $N_FRAMES frames (time-averaged, x + y)"
ours=$("$bench" msd "$work/pos.f64" "$N_TRACKS" "$N_FRAMES" "$work/ours.f64"); echo "$ours"
peer=$("$py" "$peers" msd "$work/pos.f64" "$N_TRACKS" "$N_FRAMES" "$work/ours.f64"); echo "$peer"
echo "ratio numpy/ours: $("$py" -c "print(f'{$(seconds <<<"$peer") / $(seconds <<<"$ours"):.1f}x')")"

fi
if run_case mda; then
echo "== MSD subset for MDAnalysis: $MDA_TRACKS tracks x $MDA_FRAMES frames"
ours=$("$bench" msd "$work/pos.f64" "$N_TRACKS" "$N_FRAMES" "$work/ours_small.f64" "$MDA_TRACKS" "$MDA_FRAMES"); echo "$ours"
peer=$("$py" "$peers" msd "$work/pos.f64" "$N_TRACKS" "$N_FRAMES" "$work/ours_small.f64" "$MDA_TRACKS" "$MDA_FRAMES" --mdanalysis 2>/dev/null)
echo "$peer"
echo "ratio numpy/ours: $("$py" -c "print(f'{$(seconds <<<"$(head -1 <<<"$peer")") / $(seconds <<<"$ours"):.1f}x')")"
echo "ratio MDAnalysis/ours: $("$py" -c "print(f'{$(seconds <<<"$(tail -1 <<<"$peer")") / $(seconds <<<"$ours"):.1f}x')")"

fi
if run_case qfit; then
echo "== q fit: $Q_SAMPLES samples of q = 1.5"
"$bench" q-generate "$work/q.f64" "$Q_SAMPLES" 1.5 9
ours=$("$bench" qfit "$work/q.f64"); echo "$ours"
peer=$("$py" "$peers" qfit "$work/q.f64"); echo "$peer"
echo "ratio scipy/ours: $("$py" -c "print(f'{$(seconds <<<"$peer") / $(seconds <<<"$ours"):.1f}x')")"
fi

if run_case fit; then
  echo "== whole fit: $FIT_PARTICLES particles x $FIT_FRAMES frames (our CSV), anomdiff fit vs numpy/scipy"
  "$bench" fit-generate "$work/fit.csv" "$FIT_PARTICLES" "$FIT_FRAMES" 11 csv
  for kind in aging time-averaged; do
    best_ours=1e9 best_peer=1e9
    for ((run = 0; run < FIT_RUNS; ++run)); do
      start=$(date +%s.%N)
      "$anomdiff" fit "$work/fit.csv" --msd "$kind" --bootstrap 0 --json "$work/fit.json" >/dev/null
      t=$("$py" -c "print(f'{$(date +%s.%N) - $start:.3f}')")
      peer=$("$py" "$peers" fit "$work/fit.csv" "$kind" "$work/fit.json")
      p=$(sed -n 's/.*; \([0-9.]*\) s (read.*/\1/p' <<<"$peer")
      echo "  run $((run + 1)): ours $t s (anomdiff fit --msd $kind --bootstrap 0); $peer"
      best_ours=$("$py" -c "print(min($best_ours, $t))") best_peer=$("$py" -c "print(min($best_peer, $p))")
    done
    echo "  $kind: best ours $best_ours s, best numpy/scipy $best_peer s, ratio numpy/ours: $("$py" -c "print(f'{$best_peer / $best_ours:.1f}x')")"
  done
fi

if run_case scale; then
  samples=$((SCALE_PARTICLES * SCALE_FRAMES))
  echo "== scale: $SCALE_PARTICLES particles x $SCALE_FRAMES frames = $samples samples, LAMMPS dump (id type xu yu zu, 9 digits)"
  need=$((samples * 40))  # bytes: ~37 a row at 9 significant digits, with a margin
  free=$(df --output=avail -B1 "$work" | tail -1)
  df -h "$work" | tail -1
  if ((free < need)); then
    echo "  skipped: $free bytes free in $work, the dump needs about $need"
  else
    start=$(date +%s.%N)
    "$bench" fit-generate "$work/scale.lammpstrj" "$SCALE_PARTICLES" "$SCALE_FRAMES" 13 lammps 9
    echo "  generated $(du -h "$work/scale.lammpstrj" | cut -f1) in $("$py" -c "print(f'{$(date +%s.%N) - $start:.1f}')") s"
    /usr/bin/time -v "$anomdiff" fit "$work/scale.lammpstrj" --bootstrap 0 --json "$work/scale.json" \
      >"$work/scale.out" 2>"$work/scale.time"
    sed -n '1,6p' "$work/scale.out" | sed 's/^/  /'
    wall=$(sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$work/scale.time")
    rss=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$work/scale.time")
    cpu=$(sed -n 's/.*Percent of CPU this job got: //p' "$work/scale.time")
    echo "  anomdiff fit --bootstrap 0: wall $wall (CPU $cpu), peak memory $((rss / 1024)) MiB = $("$py" -c "print(f'{$rss * 1024 / $samples:.2f}')") bytes per sample (goal: < 60 s, <= 16), read passes: $("$py" -c "import json; print(json.load(open('$work/scale.json'))['inputs']['read_passes'])")"
    # The aging MSD alone, in one streaming pass that keeps no sample (anomdiff msd), and its
    # agreement with the MSD of the fit above (the same definition; the sums' order differs).
    /usr/bin/time -v "$anomdiff" msd "$work/scale.lammpstrj" --csv "$work/msd.csv" --json "$work/msd.json" \
      2>"$work/msd.time"
    wall=$(sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$work/msd.time")
    rss=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$work/msd.time")
    cpu=$(sed -n 's/.*Percent of CPU this job got: //p' "$work/msd.time")
    agreement=$("$py" - "$work/scale.json" "$work/msd.json" <<'PY'
import json, sys
fit, msd = (json.load(open(p)) for p in sys.argv[1:])
worst = max(abs(a - b) / b for axis in ("x", "y")
            for a, b in zip(msd["msd"][axis], fit["axes"][axis]["msd"]["msd"]))
print(f"{len(msd['msd']['lag'])} lags, largest relative difference from fit's {worst:.1e}")
PY
)
    echo "  anomdiff msd (aging, one streaming pass): wall $wall (CPU $cpu), peak memory $((rss / 1024)) MiB = $("$py" -c "print(f'{$rss * 1024 / $samples:.3f}')") bytes per sample; $agreement"
    rm -f "$work/scale.lammpstrj"
  fi
fi
