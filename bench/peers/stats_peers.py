#!/usr/bin/python3
"""Peers of bench/stats_bench.cpp on the same files (Debian's numpy, scipy, MDAnalysis).

  stats_peers.py msd FILE N T OURS_OUT [N_USE T_USE] [--mdanalysis]
      numpy FFT time-averaged MSD_x + MSD_y (the Kneller/Calandrini algorithm, per track,
      averaged over tracks: equal lengths) and optionally MDAnalysis EinsteinMSD (msd_type
      'xy', fft=False: tidynamics, needed for fft=True, is not packaged in Debian) on the first
      N_USE tracks x T_USE frames; compares with ours (max relative difference) and prints times.
  stats_peers.py qfit FILE
      scipy.stats.t.fit, converted to q = (df + 3)/(df + 1), scale_q = scale_t sqrt(3 - q).
  stats_peers.py fit FILE KIND [OURS_JSON]
      the whole `anomdiff fit` of a complete CSV (id,t,x,y, every particle in every frame) in
      numpy/scipy, step for step: read (numpy.loadtxt), global drift removal, the MSD of KIND
      (aging from the first frame, or time-averaged by FFT) on both axes, automatic lags, gamma
      by the estimating equation of our GLM with the sandwich error, local slope and the two-regime fit,
      displacements at the middle lag, the q-Gaussian maximum-likelihood fit (analytic
      gradient, L-BFGS-B from the same starts, Hessian by central differences of the
      gradient), Kolmogorov-Smirnov and Anderson-Darling, the likelihood ratio against the
      Gaussian, both histograms and the histogram least-squares fit; prints gamma and q per
      axis and, given our --json output, the largest differences to ours.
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


# ---- the whole fit ---------------------------------------------------------------------------

def log_cq(q):
    """log C_q, C_q = integral of e_q(-u^2) du (nlde/qgaussian.hpp)."""
    from scipy.special import gammaln
    if abs(q - 1.0) < 1e-12:
        return 0.5 * np.log(np.pi)
    if q < 1.0:
        b = 1.0 / (1.0 - q)
        return (np.log(2.0) + 0.5 * np.log(np.pi) + 0.5 * np.log(b) + gammaln(b) - gammaln(b + 0.5)
                - np.log(3.0 - q))
    a = 1.0 / (q - 1.0)
    return 0.5 * np.log(np.pi) + 0.5 * np.log(a) + gammaln(a - 0.5) - gammaln(a)


def q_nll(theta, x, q_min=-5.0, q_max=2.99):
    """-log L of the q-Gaussian and its gradient in (q, mu, log s); inf outside the support."""
    q, mu, log_s = theta
    if not (q_min <= q <= q_max):
        return np.inf, np.zeros(3)
    eps = 1.0 - q
    u = (x - mu) * np.exp(-log_s)
    w = u * u
    a = eps * w
    if np.any(a >= 1.0):
        return np.inf, np.zeros(3)
    if abs(eps) < 1e-8:
        L = -w
        dL_deps = -0.5 * w * w
    else:
        l1p = np.log1p(-a)
        L = l1p / eps
        dL_deps = (-a / (1.0 - a) - l1p) / (eps * eps)
    dL_dw = -1.0 / (1.0 - a)
    n = x.size
    h = 1e-6
    dlogc = (log_cq(min(q + h, 3.0 - 1e-9)) - log_cq(q - h)) / (min(q + h, 3.0 - 1e-9) - q + h)
    f = n * (log_cq(q) + log_s) - L.sum()
    g = np.array([n * dlogc + dL_deps.sum(), 2.0 * np.exp(-log_s) * np.dot(u, dL_dw),
                  n + 2.0 * np.dot(w, dL_dw)])
    return f, g


def q_cdf(q, u):
    from scipy import special, stats
    if q == 1.0:
        return stats.norm.cdf(u * np.sqrt(2.0))
    if q > 1.0:
        return stats.t.cdf(u * np.sqrt(3.0 - q), (3.0 - q) / (q - 1.0))
    z = np.clip(u * np.sqrt(1.0 - q), -1.0, 1.0)
    a = (2.0 - q) / (1.0 - q)
    return special.betainc(a, a, 0.5 * (z + 1.0))


def fit_q(x):
    from scipy import optimize, stats
    k = max(1, -(-x.size // 100000))
    sub = x[::k]
    mu0 = np.median(sub)
    iqr = np.quantile(sub, 0.75) - np.quantile(sub, 0.25)
    starts = []
    for q0 in (0.5, 1.0, 1.5, 2.0, 2.5):
        u3 = stats.t.ppf(0.75, (3 - q0) / (q0 - 1)) / np.sqrt(3 - q0) if q0 > 1 else (
            stats.norm.ppf(0.75) / np.sqrt(2) if q0 == 1 else
            (2 * stats.beta.ppf(0.75, (2 - q0) / (1 - q0), (2 - q0) / (1 - q0)) - 1) / np.sqrt(1 - q0))
        log_s = np.log(iqr / (2 * u3))
        if q0 < 1:
            log_s = max(log_s, np.log(1.01 * np.sqrt(1 - q0) * np.max(np.abs(sub - mu0))))
        starts.append((q_nll((q0, mu0, log_s), sub)[0], np.array([q0, mu0, log_s])))
    starts.sort(key=lambda s: s[0])
    bounds = [(-5.0, 2.99), (None, None), (None, None)]
    best = None
    for _, t0 in starts[:2]:
        r = optimize.minimize(q_nll, t0, args=(sub,), jac=True, method="L-BFGS-B", bounds=bounds,
                              options={"ftol": 1e-15, "gtol": 1e-9, "maxiter": 1000})
        if best is None or r.fun < best.fun:
            best = r
    theta = best.x
    if k > 1:
        r = optimize.minimize(q_nll, theta, args=(x,), jac=True, method="L-BFGS-B", bounds=bounds,
                              options={"ftol": 1e-15, "gtol": 1e-9, "maxiter": 1000})
        theta = r.x
    H = np.zeros((3, 3))
    for j in range(3):
        h = 1e-5 * (np.exp(theta[2]) if j == 1 else 1.0)
        up, down = theta.copy(), theta.copy()
        up[j] += h
        down[j] -= h
        H[:, j] = (q_nll(up, x)[1] - q_nll(down, x)[1]) / (2 * h)
    H = 0.5 * (H + H.T)
    cov = np.linalg.inv(H)
    f = q_nll(theta, x)[0]
    # Goodness of fit on at most 1e5 values, the likelihood ratio against the Gaussian.
    t = np.sort(x[::max(1, -(-x.size // 100000))])
    u = (t - theta[1]) * np.exp(-theta[2])
    F = q_cdf(theta[0], u)
    S = q_cdf(theta[0], -u)
    n = t.size
    i = np.arange(n)
    ks = max(np.max(F - i / n), np.max((i + 1) / n - F))
    ks_p = stats.kstwobign.sf((np.sqrt(n) + 0.12 + 0.11 / np.sqrt(n)) * ks)
    lf = np.log(np.maximum(F, 1e-300))
    ls = np.log(np.maximum(S, 1e-300))
    ad = -n - np.sum((2 * i + 1) * (lf + ls[::-1])) / n
    var = np.var(x)
    ll_gauss = -0.5 * x.size * np.log(2 * np.pi * var) - 0.5 * x.size
    lr = max(0.0, 2 * (-f - ll_gauss))
    return {"q": theta[0], "q_err": np.sqrt(cov[0, 0]), "ks": ks, "ks_p": ks_p, "ad": ad,
            "lr_p": stats.chi2.sf(lr, 1)}


def histogram_fit(u):
    from scipy import optimize
    rng = max(1.0, np.ceil(np.max(np.abs(u))))
    counts, edges = np.histogram(u, bins=60, range=(-rng, rng))
    np.histogram(np.abs(u), bins=np.geomspace(1e-2, rng, 31))
    width = edges[1] - edges[0]
    centre = 0.5 * (edges[1:] + edges[:-1])
    keep = counts > 0
    h = counts[keep] / (u.size * width)
    sigma = np.sqrt(counts[keep]) / (u.size * width)
    xc = centre[keep]

    def chi2(p):
        q, mu, log_s = p
        if not (q < 2.999) or abs(log_s) > 50:
            return 1e300
        v = (xc - mu) * np.exp(-log_s)
        a = (1 - q) * v * v
        with np.errstate(invalid="ignore", divide="ignore"):
            dens = np.where(a < 1, np.exp((-v * v if abs(1 - q) < 1e-12 else np.log1p(-a) / (1 - q))
                                          - log_cq(q) - log_s), 0.0)
        return np.sum(((h - dens) / sigma) ** 2)

    r = optimize.minimize(chi2, [1.2, np.average(xc, weights=counts[keep]), 0.5 * np.log(1.4)],
                          method="Nelder-Mead", options={"xatol": 1e-9, "fatol": 1e-12,
                                                         "maxiter": 5000})
    return r.x[0]


def automatic_lags(max_lag, count=12):
    lags = []
    for i in range(count):
        lag = int(np.floor(max_lag ** (i / (count - 1)) + 0.5))
        if not lags or lag > lags[-1]:
            lags.append(lag)
    return lags


def two_regimes(tau, msd):
    from scipy.optimize import minimize_scalar
    ok = (tau > 0) & (msd > 0)
    l, z = np.log(tau[ok]), np.log(msd[ok])

    def rss(c):
        A = np.column_stack([np.ones_like(l), np.minimum(l - c, 0), np.maximum(l - c, 0)])
        p, *_ = np.linalg.lstsq(A, z, rcond=None)
        return np.sum((A @ p - z) ** 2)

    grid = np.linspace(l[1], l[-2], 201)
    best = grid[np.argmin([rss(c) for c in grid])]
    cell = (l[-2] - l[1]) / 200
    return minimize_scalar(rss, bounds=(max(l[1], best - cell), min(l[-2], best + cell)),
                           method="bounded").x


def fit(args):
    import json
    from scipy import stats
    path, kind = args[0], args[1]
    start = time.perf_counter()
    data = np.loadtxt(path, delimiter=",", skiprows=1)
    read_seconds = time.perf_counter() - start
    order = np.lexsort((data[:, 1], data[:, 0]))
    data = data[order]
    ids = np.unique(data[:, 0])
    n = ids.size
    t_all = np.unique(data[:, 1])
    T = t_all.size
    if n * T != data.shape[0]:
        raise SystemExit("fit peer: needs every particle in every frame")
    dt = np.min(np.diff(t_all))
    tt = t_all - t_all[0]
    pos = {"x": data[:, 2].reshape(n, T), "y": data[:, 3].reshape(n, T)}
    results = {}
    for name in ("x", "y"):
        X = pos[name]
        v = np.sum(X[:, -1] - X[:, 0]) / (n * (T - 1) * dt)
        if kind == "aging":
            flow = np.mean(X[:, 1:] - X[:, :1], axis=0)  # fig. 4 axis, before drift removal
        X = X - v * tt
        if kind == "aging":
            d = X[:, 1:] - X[:, :1]
            msd = np.mean(d * d, axis=0)
            lags = automatic_lags(T - 1)
            y = d[:, np.array(lags) - 1] ** 2
        else:
            a = X - X.mean(axis=1, keepdims=True)
            nfft = 1 << int(np.ceil(np.log2(2 * T)))
            f = np.fft.rfft(a, nfft, axis=1)
            ac = np.fft.irfft(np.sum(f * np.conj(f), axis=0), nfft)[:T]
            sq = a * a
            s1 = 2 * sq.sum() - np.concatenate(([0.0], np.cumsum(np.sum(sq[:, :-1] + sq[:, ::-1][:, :-1], axis=0))))
            msd = ((s1 - 2 * ac) / (n * (T - np.arange(T))))[1:]
            prefix = np.concatenate((np.zeros((n, 1)), np.cumsum(a, axis=1)), axis=1)
            m = np.arange(1, T)
            flow = np.mean((prefix[:, -1:] - prefix[:, m]) - prefix[:, T - m], axis=0) / (T - m)
            lags = automatic_lags((T - 1) // 4)
            y = np.column_stack([np.mean((X[:, m:] - X[:, :-m]) ** 2, axis=1) for m in lags])
        results.setdefault("flow", []).append(flow)
        # gamma: the estimating equation sum_j (m_j/mu_j - 1) x_j = 0 (a Gamma GLM with log
        # link, as stats/anomalous_exponent.cpp), Newton from the log-scale least squares, and
        # the sandwich covariance of the per-track scores.
        mean = y.mean(axis=0)
        Xd = np.column_stack([np.ones(len(lags)), np.log(np.array(lags) * dt)])
        beta = np.linalg.lstsq(Xd, np.log(mean), rcond=None)[0]
        for _ in range(100):
            ratio = mean * np.exp(-(Xd @ beta))
            step = np.linalg.solve(Xd.T @ (ratio[:, None] * Xd), Xd.T @ (ratio - 1.0))
            beta = beta + step
            if np.max(np.abs(step)) < 1e-12:
                break
        mu = np.exp(Xd @ beta)
        psi = (y / mu - 1.0) @ Xd
        psi_c = psi - psi.mean(axis=0)
        J_inv = np.linalg.inv(Xd.T @ ((mean / mu)[:, None] * Xd))
        sandwich = J_inv @ ((psi_c.T @ psi_c) / ((n - 1) * n)) @ J_inv.T
        gamma, gamma_err = beta[1], np.sqrt(sandwich[1, 1])
        stats.t.ppf(0.975, n - 1)
        tau = np.arange(1, T) * dt
        lt = np.log10(tau)
        idx = np.unique(np.searchsorted(tau, 10 ** np.linspace(lt[0], lt[-1], int(round((lt[-1] - lt[0]) * 8)) + 1) * (1 - 1e-12)))
        np.log(msd[idx[2:]] / msd[idx[:-2]]) / np.log(tau[idx[2:]] / tau[idx[:-2]])
        two_regimes(tau, msd)
        lag = max(1, int(np.floor(np.sqrt(lags[0] * lags[-1]) + 0.5)))
        if kind == "aging":
            disp = X[:, lag] - X[:, 0]
        else:
            disp = (X[:, lag:] - X[:, :-lag]).ravel()
        u = (disp - disp.mean()) / disp.std(ddof=1)
        q = fit_q(u)
        q["histogram_q"] = histogram_fit(u)
        results[name] = {"gamma": gamma, "gamma_err": gamma_err, **q}
    seconds = time.perf_counter() - start
    line = f"numpy/scipy fit {n} particles x {T} frames ({kind}): "
    line += ", ".join(f"{a}: gamma = {results[a]['gamma']:.6f}, q = {results[a]['q']:.6f}" for a in ("x", "y"))
    line += f"; {seconds:.3f} s (read {read_seconds:.3f} s), peak memory {peak_mib():.0f} MiB"
    if len(args) > 2:
        ours = json.load(open(args[2]))["axes"]
        dg = max(abs(ours[a]["gamma"] - results[a]["gamma"]) for a in ("x", "y"))
        dq = max(abs(ours[a]["q"] - results[a]["q"]) for a in ("x", "y"))
        line += f"; |gamma - ours| <= {dg:.1e}, |q - ours| <= {dq:.1e}"
    print(line)


if __name__ == "__main__":
    {"msd": msd, "qfit": qfit, "fit": fit}[sys.argv[1]](sys.argv[2:])
