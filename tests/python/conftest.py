"""Shared by the Python module's tests (tests/python/CMakeLists.txt runs them with
PYTHONPATH=build/<preset>/python and ANOMDIFF = the command, to compare with)."""

import json
import os
import subprocess

import pytest


@pytest.fixture
def cli(tmp_path):
    """Runs `anomdiff ARGS...` in tmp_path: (exit code, the --json document or None, the
    one-line message without its 'anomdiff: <kind>: ' prefix)."""

    def run(*args, json_name=None):
        command = [os.environ["ANOMDIFF"], *map(str, args)]
        if json_name:
            command += ["--json", json_name]
        done = subprocess.run(command, cwd=tmp_path, capture_output=True, text=True, timeout=120)
        document = None
        if json_name and done.returncode == 0:
            document = json.loads((tmp_path / json_name).read_text())
        message = done.stderr.strip().split(": ", 2)[-1] if done.returncode else ""
        return done.returncode, document, message

    return run


def write_rows(path, header, rows):
    """A CSV whose numbers read back to the same doubles (repr: shortest round trip)."""
    with open(path, "w") as f:
        f.write(",".join(header) + "\n")
        for row in rows:
            f.write(",".join(repr(v) for v in row) + "\n")
