"""The q-Gaussian family (docs/qgaussian.md): density, distribution function, quantile,
variance and exact sampling for given q < 3, scale > 0 and location. x and p may be numbers
or arrays (the result has their shape)."""

import numpy as _np

from . import _anomdiff

__all__ = ["pdf", "cdf", "quantile", "variance", "sample"]


def _shaped(result, argument):
    """A float for a number, an array of the argument's shape for an array."""
    return float(result) if _np.ndim(argument) == 0 else _np.asarray(result)


def pdf(x, q, scale=1.0, location=0.0):
    """The density at x."""
    return _shaped(_anomdiff.qgaussian_pdf(x, float(q), float(scale), float(location)), x)


def cdf(x, q, scale=1.0, location=0.0):
    """P(X <= x)."""
    return _shaped(_anomdiff.qgaussian_cdf(x, float(q), float(scale), float(location)), x)


def quantile(p, q, scale=1.0, location=0.0):
    """The x with cdf(x) = p, for p in [0, 1]."""
    return _shaped(_anomdiff.qgaussian_quantile(p, float(q), float(scale), float(location)), p)


def variance(q, scale=1.0):
    """The variance: scale^2 / (5 - 3q) for q < 5/3, inf for 5/3 <= q < 3."""
    return _anomdiff.qgaussian_variance(float(q), float(scale))


def sample(n, q, scale=1.0, location=0.0, seed=1):
    """n independent draws (a numpy array), reproducible from seed (the library's mt19937_64
    and its exact samplers, so the same on every platform)."""
    return _anomdiff.qgaussian_sample(int(n), float(q), float(scale), float(location), int(seed))
