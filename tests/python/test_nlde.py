"""anomdiff.nlde.solve against `anomdiff nlde --json` (the same fields and numbers, but for
the wall time) and its profiles against the command's CSV."""

import csv

import numpy as np
import pytest

import anomdiff


def test_solve_equals_the_command(tmp_path, cli):
    code, expected, _ = cli("nlde", "--nu", 2, "--t0", 1, "--t", 2, "--cells", 50,
                            "--times", "1.5", "--csv", "p.csv", json_name="o.json")
    assert code == 0
    result = anomdiff.nlde.solve(2.0, 1.0, 1.0, 2.0, cells=50, times=[1.5])
    fields = {k: v for k, v in result.items() if k not in ("x", "p", "p_exact", "outputs")}
    for k in ("wall_seconds", "provenance"):
        fields.pop(k), expected.pop(k)
    outputs = expected.pop("outputs")
    expected.pop("x", None)
    assert fields == expected
    assert [o["t"] for o in result["outputs"]] == [o["t"] for o in outputs] == [1.5, 2.0]
    for mine, theirs in zip(result["outputs"], outputs):
        assert {k: v for k, v in mine.items() if k not in ("x", "p", "p_exact")} == theirs
    # The arrays: the final profile on the 50 cells; the CSV holds 6 significant digits.
    assert result["x"].shape == result["p"].shape == result["p_exact"].shape == (50,)
    assert np.max(np.abs(result["p"] - result["p_exact"])) == result["error_linf"]
    with open(tmp_path / "p.csv") as f:
        rows = [r for r in csv.DictReader(f) if float(r["t"]) == 2.0]
    assert np.allclose([float(r["p"]) for r in rows], result["p"], rtol=1e-5, atol=1e-12)


def test_default_accuracy_controls_the_error():
    result = anomdiff.nlde.solve(0.5, 1.0, 1.0, 10.0)
    assert result["accuracy"] == 1e-6
    assert result["error_achieved"] <= 1e-6
    assert result["outputs"][-1]["x"] is result["x"]


def test_mode_follows_self_similar():
    assert anomdiff.nlde.solve(2.0, cells=40, self_similar=False)["mode"] == "physical"
    assert anomdiff.nlde.solve(2.0, cells=40, self_similar=True)["mode"] == "self_similar"


@pytest.mark.parametrize("args, kwargs, option", [
    (["--nu", 0], dict(nu=0.0), "nu"),
    (["--t0", 1, "--t", 1], dict(nu=2.0, t0=1.0, t=1.0), "t"),
    (["--mesh", "hex"], dict(nu=2.0, mesh="hex"), "mesh"),
    (["--cells", 2], dict(nu=2.0, cells=2), "cells"),
])
def test_bad_input_raises_the_commands_message(cli, args, kwargs, option):
    code, _, message = cli("nlde", *args)
    assert code == 2
    with pytest.raises(ValueError) as raised:
        anomdiff.nlde.solve(**kwargs)
    assert str(raised.value) == message
    assert option in message
