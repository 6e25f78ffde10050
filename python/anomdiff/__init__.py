"""anomdiff from Python: the trajectory fit and MSD, the NLDE solver and the q-Gaussian family.

    import anomdiff
    result = anomdiff.fit(df, dt=0.1)      # trackpy's DataFrame: frame, particle, x, y
    result["axes"]["x"]["gamma"], result["axes"]["x"]["q"], result["axes"]["x"]["consistent"]
    anomdiff.msd("run.lammpstrj")["msd"]["y"]  # aging MSD, one streaming pass over the file
    anomdiff.nlde.solve(0.5, 1.0, 1.0, 10.0)["error_l1"]
    anomdiff.qgaussian.pdf([0.0, 1.0], q=1.5)

The results are the documents the command line writes with --json (docs/cli.md): fit(...) on
a table gives `anomdiff fit FILE --json` for the same rows, number for number. Bad input raises
ValueError with the command's message (exit 2 there), a solver failure RuntimeError (exit 3),
a file that cannot be read OSError (exit 4). docs/python.md has the details.
"""

import json as _json

from . import _anomdiff
from . import nlde, qgaussian

__version__ = _anomdiff.__version__
__all__ = ["fit", "msd", "nlde", "qgaussian", "__version__"]

_TRACKPY = ("frame", "particle", "x", "y")
_OURS = ("id", "t", "x", "y")


def _columns(tracks):
    """The four columns and the reader's header: trackpy's (frame, particle, x, y; t = frame
    * dt) or ours (id, t, x, y), from a pandas DataFrame or a mapping of equal-length arrays."""
    import numpy as np

    names = set(tracks.keys()) if hasattr(tracks, "keys") else set()
    for header, order in (("frame,particle,x,y", _TRACKPY), ("id,t,x,y", _OURS)):
        if all(name in names for name in order):
            return header, [np.ascontiguousarray(np.asarray(tracks[c], dtype=float)) for c in order]
    raise ValueError(
        "fit: tracks need the columns frame, particle, x, y (trackpy) or id, t, x, y; got "
        + ", ".join(sorted(map(str, names)) or ["none"])
    )


def fit(tracks, *, dt=None, fps=None, mpp=None, msd="aging", t_ref=None, lag=None, lags=None, window=None,
        bootstrap=0, seed=1, drift=True, local_flow=None, level=0.95, max_jump=None,
        strict=False, threads=0, source=None):
    """`anomdiff fit --json` on a table of tracks: a dict with "inputs", "settings",
    "drift_removed" and "axes" -> "x"/"y" -> "gamma", "gamma_err", "gamma_ci", "q", "q_err",
    "consistent", ... (docs/cli.md lists every key).

    tracks: a pandas DataFrame or mapping with trackpy's columns frame, particle, x, y (time =
    frame * dt) or ours, id, t, x, y. Every argument is the command's option of the same name
    (--msd, --t-ref, --lag, --lags "A:B" or a list of frames, --window "x0:x1,y0:y1" or
    (x0, x1, y0, y1), --fps and --mpp (trackpy's emsd: dt = 1/fps, positions times mpp),
    --bootstrap, --seed, --local-flow, --level, --max-jump, --strict,
    --threads); drift=False is --no-drift. The defaults are the command's except bootstrap=0
    (a quick fit, as `anomdiff fit --bootstrap 0`): pass bootstrap=200 for the command's track
    bootstrap, the errors that hold for heavy tails and overlapping windows (without it a
    time-averaged fit gives no verdict). source names the table in messages and in
    result["inputs"]["file"].
    """
    if dt is not None and fps is not None:
        raise ValueError("--fps excludes --dt")
    header, (first, second, x, y) = _columns(tracks)
    if isinstance(lags, (list, tuple)):
        lags = ",".join(str(int(v)) for v in lags)
    if isinstance(window, (list, tuple)):
        x0, x1, y0, y1 = (repr(float(v)) for v in window)
        window = f"{x0}:{x1},{y0}:{y1}"
    if source is None:
        source = "<DataFrame>" if hasattr(tracks, "columns") else "<tracks>"
    text = _anomdiff.fit_table(
        header, first, second, x, y, source,
        format="auto",  # the header decides, as for the command's default
        dt=1.0 if dt is None else float(dt),
        fps=None if fps is None else float(fps),
        mpp=1.0 if mpp is None else float(mpp),
        msd=msd,
        t_ref=None if t_ref is None else float(t_ref),
        lag=0 if lag is None else int(lag),
        lags="" if lags is None else str(lags),
        window="" if window is None else str(window),
        bootstrap=int(bootstrap),
        seed=int(seed),
        drift=bool(drift),
        local_flow=0.0 if local_flow is None else float(local_flow),
        level=float(level),
        max_jump=float("inf") if max_jump is None else float(max_jump),
        strict=bool(strict),
        threads=int(threads),
    )
    result = _json.loads(text)
    result["provenance"] = _provenance("fit", "anomdiff.fit", source=source, msd=msd,
                                       bootstrap=bootstrap, seed=seed)
    return result


def msd(path, *, kind="aging", dt=None, fps=None, mpp=None, window=None, t_ref=None,
        max_lag=0, max_jump=None, strict=False, drift=True, threads=0, format="auto"):
    """`anomdiff msd PATH --json` on a trajectory file: a dict with "inputs", "settings",
    "drift" and "msd" -> "lag", "tau", "x", "y", "count", "mean_dx", "mean_dy" (docs/cli.md).

    kind="aging" (from t_ref, default the first frame) reads the file in one streaming pass that
    keeps no sample, for files of any length whose rows are in time order (dumps, XYZ, H5MD, a
    CSV sorted by t; others are read whole, with a warning in result["inputs"]["warnings"]);
    kind="time-averaged" reads the tracks whole. The other arguments are the command's options
    of the same name (--window "x0:x1,y0:y1" or (x0, x1, y0, y1)); drift=False is --no-drift.
    """
    if dt is not None and fps is not None:
        raise ValueError("--fps excludes --dt")
    if isinstance(window, (list, tuple)):
        x0, x1, y0, y1 = (repr(float(v)) for v in window)
        window = f"{x0}:{x1},{y0}:{y1}"
    text = _anomdiff.msd_file(
        str(path), kind=kind, format=format,
        dt=1.0 if dt is None else float(dt),
        fps=None if fps is None else float(fps),
        mpp=1.0 if mpp is None else float(mpp),
        window="" if window is None else str(window),
        t_ref=None if t_ref is None else float(t_ref),
        max_lag=int(max_lag),
        max_jump=float("inf") if max_jump is None else float(max_jump),
        strict=bool(strict), drift=bool(drift), threads=int(threads),
    )
    result = _json.loads(text)
    result["provenance"] = _provenance("fit", "anomdiff.msd", path=str(path), kind=kind)
    return result


def _provenance(units, call, **arguments):
    """The command's "provenance" block, with the call in place of a command line."""
    words = [call] + [f"{k}={v!r}" for k, v in arguments.items()]
    return _json.loads(_anomdiff.provenance(units, words))
