#!/usr/bin/python3
"""Peers of bench/stats_bench.cpp on the same files (Debian's numpy, scipy, MDAnalysis).

  stats_peers.py msd FILE N T OURS_OUT [N_USE T_USE] [--mdanalysis]
      numpy FFT time-averaged MSD_x + MSD_y (the Kneller/Calandrini algorithm, per track,
      averaged over tracks: equal lengths) and optionally MDAnalysis EinsteinMSD (msd_type
      'xy', fft=False: tidynamics, needed for fft=True, is not packaged in Debian) on the first
      N_USE tracks x T_USE frames; compares with ours (max relative difference) and prints times.
  stats_peers.py qfit FILE
      scipy.stats.t.fit, converted to q = (df + 3)/(df + 1), scale_q = scale_t sqrt(3 - q).
Each prints its wall time and peak resident memory (resource.getrusage ru_maxrss)."""
import resource
import sys
import time

import numpy as np


def peak_mib():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def numpy_msd(pos):
    """pos: (T, 2) one track; returns sum over x, y of the time-averaged MSD at lags 0..T-1."""
    n = pos.shape[0]
    total = np.zeros(n)
    for c in range(pos.shape[1]):
        a = pos[:, c] - pos[:, c].mean()
        nfft = 1 << int(np.ceil(np.log2(2 * n)))
        f = np.fft.rfft(a, nfft)
        ac = np.fft.irfft(f * np.conj(f), nfft)[:n]
        d = a * a
        s1 = 2.0 * d.sum() - np.concatenate(([0.0], np.cumsum(d[:-1] + d[::-1][:-1])))
        total += (s1 - 2.0 * ac) / (n - np.arange(n))
    return total


def msd(args):
    path, n, t, ours = args[0], int(args[1]), int(args[2]), args[3]
    rest = [a for a in args[4:] if not a.startswith("--")]
    n_use, t_use = (int(rest[0]), int(rest[1])) if rest else (n, t)
    data = np.memmap(path, dtype=np.float64, mode="r", shape=(n, t, 2))
    start = time.perf_counter()
    acc = np.zeros(t_use)
    for i in range(n_use):
        acc += numpy_msd(np.asarray(data[i, :t_use, :]))
    numpy_result = acc[1:] / n_use
    seconds = time.perf_counter() - start
    ours_result = np.fromfile(ours, dtype=np.float64)
    rel = np.max(np.abs(numpy_result - ours_result) / np.abs(numpy_result))
    print(f"numpy msd {n_use} tracks x {t_use} frames: {seconds:.3f} s, peak memory {peak_mib():.0f} MiB, "
          f"max relative difference to ours {rel:.2e}")
    if "--mdanalysis" in args:
        import MDAnalysis as mda
        from MDAnalysis.analysis.msd import EinsteinMSD
        coords = np.zeros((t_use, n_use, 3), dtype=np.float64)
        coords[:, :, :2] = np.transpose(np.asarray(data[:n_use, :t_use, :]), (1, 0, 2))
        u = mda.Universe.empty(n_use, trajectory=True)
        u.load_new(coords, format=mda.coordinates.memory.MemoryReader, order="fac")
        start = time.perf_counter()
        m = EinsteinMSD(u, select="all", msd_type="xy", fft=False)
        m.run()
        seconds = time.perf_counter() - start
        mda_result = np.asarray(m.results.timeseries)[1:]
        # MemoryReader stores float32 coordinates: compare at float32 precision.
        rel = np.max(np.abs(mda_result - ours_result) / np.abs(ours_result))
        print(f"MDAnalysis EinsteinMSD (fft=False) {n_use} tracks x {t_use} frames: {seconds:.3f} s, "
              f"peak memory {peak_mib():.0f} MiB, max relative difference to ours {rel:.2e}")


def qfit(args):
    from scipy import stats
    x = np.fromfile(args[0], dtype=np.float64)
    start = time.perf_counter()
    if "--tight" in args:
        # scipy's default optimizer (optimize.fmin) stops at xtol = ftol = 1e-4; this run
        # tightens both to check agreement beyond that tolerance.
        from scipy import optimize

        def tight(func, x0, args=(), disp=0):
            return optimize.fmin(func, x0, args=args, xtol=1e-12, ftol=1e-12, maxiter=100000,
                                 maxfun=100000, disp=disp)

        df, loc, scale = stats.t.fit(x, optimizer=tight)
    else:
        df, loc, scale = stats.t.fit(x)
    seconds = time.perf_counter() - start
    q = (df + 3.0) / (df + 1.0)
    s = scale * np.sqrt(3.0 - q)
    loglik = np.sum(stats.t.logpdf(x, df, loc, scale))
    print(f"scipy t.fit{' (tight)' if '--tight' in args else ''} {x.size} samples: q = {q:.10f}, location = {loc:.10f}, scale = {s:.10f}, "
          f"log L = {loglik:.10f}, {seconds:.3f} s, peak memory {peak_mib():.0f} MiB")


if __name__ == "__main__":
    {"msd": msd, "qfit": qfit}[sys.argv[1]](sys.argv[2:])
