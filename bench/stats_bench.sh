#!/usr/bin/env bash
# stats benchmarks against the Python peers, on the same files, in one run:
#   1. time-averaged MSD (x + y) of N_TRACKS x N_FRAMES Brownian tracks: ours (FFTW) vs numpy FFT;
#   2. the same on a subset (MDA_TRACKS x MDA_FRAMES) vs MDAnalysis EinsteinMSD (fft=False:
#      its fft=True needs tidynamics, which Debian does not package);
#   3. the q fit of Q_SAMPLES q-Gaussian samples (q = 1.5): ours vs scipy.stats.t.fit.
# Prints each time, peak memory, the agreement and the ratios.
#   bench/stats_bench.sh [BUILD_DIR]      (default build/release; needs target stats_bench)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build/release}"
N_TRACKS="${N_TRACKS:-5000}" N_FRAMES="${N_FRAMES:-10000}"
MDA_TRACKS="${MDA_TRACKS:-200}" MDA_FRAMES="${MDA_FRAMES:-1000}"
Q_SAMPLES="${Q_SAMPLES:-10000000}"
cmake --build "$build" --target stats_bench -j 2 >/dev/null
bench="$build/bench/stats_bench"
py=/usr/bin/python3
peers="$root/bench/peers/stats_peers.py"
work="$(mktemp -d /tmp/anomdiff-stats-bench.XXXXXX)"
trap 'rm -rf "$work"' EXIT
seconds() { sed -n 's/.* \([0-9.]*\) s, peak.*/\1/p' | head -1; }

echo "== MSD: $N_TRACKS tracks x $N_FRAMES frames (time-averaged, x + y)"
"$bench" msd-generate "$work/pos.f64" "$N_TRACKS" "$N_FRAMES" 7
ours=$("$bench" msd "$work/pos.f64" "$N_TRACKS" "$N_FRAMES" "$work/ours.f64"); echo "$ours"
peer=$("$py" "$peers" msd "$work/pos.f64" "$N_TRACKS" "$N_FRAMES" "$work/ours.f64"); echo "$peer"
echo "ratio numpy/ours: $("$py" -c "print(f'{$(seconds <<<"$peer") / $(seconds <<<"$ours"):.1f}x')")"

echo "== MSD subset for MDAnalysis: $MDA_TRACKS tracks x $MDA_FRAMES frames"
ours=$("$bench" msd "$work/pos.f64" "$N_TRACKS" "$N_FRAMES" "$work/ours_small.f64" "$MDA_TRACKS" "$MDA_FRAMES"); echo "$ours"
peer=$("$py" "$peers" msd "$work/pos.f64" "$N_TRACKS" "$N_FRAMES" "$work/ours_small.f64" "$MDA_TRACKS" "$MDA_FRAMES" --mdanalysis 2>/dev/null)
echo "$peer"
echo "ratio numpy/ours: $("$py" -c "print(f'{$(seconds <<<"$(head -1 <<<"$peer")") / $(seconds <<<"$ours"):.1f}x')")"
echo "ratio MDAnalysis/ours: $("$py" -c "print(f'{$(seconds <<<"$(tail -1 <<<"$peer")") / $(seconds <<<"$ours"):.1f}x')")"

echo "== q fit: $Q_SAMPLES samples of q = 1.5"
"$bench" q-generate "$work/q.f64" "$Q_SAMPLES" 1.5 9
ours=$("$bench" qfit "$work/q.f64"); echo "$ours"
peer=$("$py" "$peers" qfit "$work/q.f64"); echo "$peer"
echo "ratio scipy/ours: $("$py" -c "print(f'{$(seconds <<<"$peer") / $(seconds <<<"$ours"):.1f}x')")"
