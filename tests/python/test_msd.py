"""anomdiff.msd against `anomdiff msd FILE --json` on the same file: the same document, number
for number (both run cli/msd_report.hpp), for the streamed aging kind and the time-averaged
kind, and the same messages for bad input."""

import numpy as np
import pytest

import anomdiff
from conftest import write_rows

FRAMES, PARTICLES, DT = 80, 30, 0.25


def write_frame_major(path, seed=3):
    """Our CSV, rows in time order (frame-major), Brownian steps with a drift in y."""
    rng = np.random.default_rng(seed)
    x, y = rng.uniform(0, 10, PARTICLES), rng.uniform(0, 10, PARTICLES)
    rows = []
    for frame in range(FRAMES):
        for particle in range(PARTICLES):
            rows.append((particle, frame * DT, float(x[particle]), float(y[particle])))
        x += rng.normal(0, 0.1, PARTICLES)
        y += rng.normal(-0.05, 0.1, PARTICLES)
    write_rows(path, ["id", "t", "x", "y"], rows)


def without_file(document):
    document = {k: v for k, v in document.items() if k != "provenance"}
    document["inputs"] = {k: v for k, v in document["inputs"].items() if k != "file"}
    return document


@pytest.mark.parametrize("args, kwargs", [
    ([], {}),
    (["--t-ref", 2.5, "--max-lag", 20], {"t_ref": 2.5, "max_lag": 20}),
    (["--kind", "time-averaged", "--no-drift"], {"kind": "time-averaged", "drift": False}),
])
def test_equals_the_command(tmp_path, cli, args, kwargs):
    write_frame_major(tmp_path / "tracks.csv")
    code, expected, _ = cli("msd", "tracks.csv", "--csv", "table.csv", *args, json_name="o.json")
    assert code == 0
    result = anomdiff.msd(tmp_path / "tracks.csv", **kwargs)
    assert without_file(result) == without_file(expected)  # every number, to the last digit
    assert result["inputs"]["streamed"] == (kwargs.get("kind", "aging") == "aging")
    assert result["provenance"]["interface"] == "python"
    # Brownian steps of variance 0.01 a frame: MSD(1 frame) near 0.01 on both axes, plus the
    # drift's 0.05^2 in y when it is not removed (within 5 standard errors of a mean of n
    # squares: sd 0.01 sqrt(2/n), the steps independent).
    n = result["msd"]["count"][0]
    drift2 = 0.0 if kwargs.get("drift", True) else 0.05 ** 2
    assert abs(result["msd"]["x"][0] - 0.01) < 5 * 0.01 * np.sqrt(2 / n)
    assert abs(result["msd"]["y"][0] - 0.01 - drift2) < 5 * 0.01 * np.sqrt(2 / n)


def test_bad_input_raises_the_commands_message(tmp_path, cli):
    (tmp_path / "one.csv").write_text("id,t,x,y\n1,0,0,0\n2,0,1,1\n")
    code, _, message = cli("msd", "one.csv", "--csv", "t.csv")
    assert code == 2
    with pytest.raises(ValueError) as raised:
        anomdiff.msd(tmp_path / "one.csv")
    assert str(raised.value).endswith(message)  # the command's names the file as given
    with pytest.raises(ValueError, match="--kind"):
        anomdiff.msd(tmp_path / "one.csv", kind="sliding")
    with pytest.raises(OSError):
        anomdiff.msd(tmp_path / "missing.csv")
