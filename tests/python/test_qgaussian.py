"""anomdiff.qgaussian against closed forms, the command's table, and its own sampler."""

import math

import numpy as np
import pytest

import anomdiff
from anomdiff import qgaussian


def test_gaussian_member_closed_form():
    # q = 1: a Gaussian of variance scale^2 / 2 (docs/qgaussian.md), pdf(0) = 1 / (sqrt(pi) s).
    assert qgaussian.pdf(0.0, q=1.0, scale=2.0) == pytest.approx(1 / (math.sqrt(math.pi) * 2),
                                                                   rel=1e-15)
    assert qgaussian.variance(1.0, scale=2.0) == pytest.approx(2.0, rel=1e-15)
    assert qgaussian.cdf(0.3, q=1.0) == pytest.approx(0.5 * (1 + math.erf(0.3)), rel=1e-14)


def test_variance_formula_and_infinite_range():
    assert qgaussian.variance(1.5, 3.0) == pytest.approx(9 / (5 - 4.5), rel=1e-14)
    assert qgaussian.variance(2.0) == math.inf


def test_quantile_inverts_cdf_on_arrays():
    p = np.linspace(0.01, 0.99, 25)
    x = qgaussian.quantile(p, q=1.7, scale=0.5, location=1.0)
    assert x.shape == p.shape
    assert np.allclose(qgaussian.cdf(x, q=1.7, scale=0.5, location=1.0), p, rtol=0, atol=1e-13)


def test_pdf_equals_the_commands_table(cli):
    code, table, _ = cli("qgaussian", "--q", 1.5, "--scale", 2, "--points", 7, json_name="t.json")
    assert code == 0
    rows = table["table"]
    x = np.array([r["x"] for r in rows])
    assert list(qgaussian.pdf(x, q=1.5, scale=2.0)) == [r["pdf"] for r in rows]


def test_sample_variance_and_seed():
    draws = qgaussian.sample(200_000, q=1.0, scale=1.0, seed=3)
    # Gaussian of variance 1/2: the sample variance's standard error is 0.5 sqrt(2 / n).
    assert abs(draws.var() - 0.5) < 5 * 0.5 * math.sqrt(2 / draws.size)
    assert np.array_equal(draws[:10], qgaussian.sample(10, q=1.0, seed=3))
    assert not np.array_equal(draws[:10], qgaussian.sample(10, q=1.0, seed=4))


def test_bad_parameters_raise_the_commands_message(cli):
    code, _, message = cli("qgaussian", "--q", 3)
    assert code == 2
    with pytest.raises(ValueError) as raised:
        qgaussian.pdf(0.0, q=3.0)
    assert str(raised.value) == message
    with pytest.raises(ValueError, match="scale"):
        qgaussian.variance(1.5, scale=-1.0)
