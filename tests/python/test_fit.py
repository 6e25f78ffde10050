"""anomdiff.fit against `anomdiff fit --json` on the same rows: the same document, number for
number (both read the same CSV text with the same reader and write the same report), and the
same messages for bad input."""

import math

import numpy as np
import pandas as pd
import pytest

import anomdiff
from conftest import write_rows

FRAMES, PARTICLES, DT = 120, 40, 0.5


def brownian_table(seed=7):
    """trackpy's layout: frame, particle, x, y (a few tracks start late: unequal lengths)."""
    rng = np.random.default_rng(seed)
    rows = []
    for particle in range(PARTICLES):
        start = 0 if particle % 5 else 10
        x, y = rng.uniform(0, 10, 2)
        for frame in range(start, FRAMES):
            rows.append((frame, particle, float(x), float(y)))
            x += rng.normal(0, 0.1)
            y += rng.normal(0, 0.1)
    return pd.DataFrame(rows, columns=["frame", "particle", "x", "y"])


def without_file(document):
    """The document less what names the caller: the input's name and the provenance."""
    document = {k: v for k, v in document.items() if k != "provenance"}
    document["inputs"] = {k: v for k, v in document["inputs"].items() if k != "file"}
    return document


def test_dataframe_equals_the_command_on_its_csv(tmp_path, cli):
    df = brownian_table()
    write_rows(tmp_path / "tracks.csv", df.columns, df.itertuples(index=False))
    code, expected, _ = cli("fit", "tracks.csv", "--dt", DT, "--bootstrap", 40,
                            json_name="o.json")
    assert code == 0
    result = anomdiff.fit(df, dt=DT, bootstrap=40)
    assert result["inputs"]["file"] == "<DataFrame>"
    assert without_file(result) == without_file(expected)  # every number, to the last digit
    x = result["axes"]["x"]
    assert set(["gamma", "gamma_err", "gamma_ci", "q", "q_err", "consistent"]) <= set(x)
    # Brownian steps: gamma near 1 and q near 1 (errors from the fit itself, 5 sigma).
    assert abs(x["gamma"] - 1.0) < 5 * x["gamma_err"]
    assert result["inputs"]["tracks"] == PARTICLES


def test_mapping_of_arrays_equals_the_command_with_settings(tmp_path, cli):
    df = brownian_table(seed=11)
    tracks = {"id": df["particle"].to_numpy(), "t": df["frame"].to_numpy() * DT,
              "x": df["x"].to_numpy(), "y": df["y"].to_numpy()}
    rows = zip(tracks["id"].tolist(), tracks["t"].tolist(), tracks["x"].tolist(),
               tracks["y"].tolist())
    write_rows(tmp_path / "ours.csv", ["id", "t", "x", "y"], rows)
    code, expected, _ = cli("fit", "ours.csv", "--msd", "time-averaged", "--lags", "1:16",
                            "--bootstrap", 0, "--no-drift", "--level", 0.9, json_name="o.json")
    assert code == 0
    result = anomdiff.fit(tracks, msd="time-averaged", lags="1:16", bootstrap=0, drift=False,
                          level=0.9, source="ours.csv")
    assert without_file(result) == without_file(expected)
    assert result["inputs"]["file"] == expected["inputs"]["file"] == "ours.csv"
    assert result["provenance"]["interface"] == "python"
    assert expected["provenance"]["command_line"][1:3] == ["fit", "ours.csv"]
    assert result["provenance"]["version"] == expected["provenance"]["version"]
    assert result["settings"]["drift_removal"] == "none"
    assert result["axes"]["y"]["track_bootstrap"] is None


def test_lags_and_window_as_python_values():
    df = brownian_table()
    by_text = anomdiff.fit(df, lags="1,2,4,8", window="0:10,0:10", bootstrap=0)
    by_value = anomdiff.fit(df, lags=[1, 2, 4, 8], window=(0, 10, 0, 10), bootstrap=0)
    assert by_text["axes"] == by_value["axes"]
    assert by_value["axes"]["x"]["gamma_lags"] == [1, 2, 4, 8]


def test_bad_value_raises_the_commands_message(tmp_path, cli):
    df = brownian_table()
    df.loc[5, "x"] = math.inf
    write_rows(tmp_path / "bad.csv", df.columns, df.itertuples(index=False))
    code, _, message = cli("fit", "bad.csv")
    assert code == 2
    with pytest.raises(ValueError) as raised:
        anomdiff.fit(df, source="bad.csv")
    assert str(raised.value) == message
    assert "bad.csv:7" in message  # the header is line 1, row 5 is line 7


@pytest.mark.parametrize("kwargs, option", [
    ({"msd": "sliding"}, "--msd"),
    ({"level": 1.5}, "level"),
    ({"lags": "8:2"}, ""),
])
def test_bad_settings_raise_value_error(kwargs, option):
    with pytest.raises(ValueError, match=option):
        anomdiff.fit(brownian_table(), bootstrap=0, **kwargs)


def test_missing_columns_are_named():
    with pytest.raises(ValueError, match="frame, particle, x, y"):
        anomdiff.fit({"x": [0.0], "y": [0.0]})
    with pytest.raises(ValueError, match="different lengths"):
        anomdiff.fit({"id": [1, 1], "t": [0.0, 1.0], "x": [0.0], "y": [0.0, 1.0]})
