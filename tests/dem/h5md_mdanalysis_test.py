#!/usr/bin/python3
"""MDAnalysis opens `anomdiff silo --h5md`'s file directly and reads the CSV's positions.

    h5md_mdanalysis_test.py ANOMDIFF WORKDIR

Runs a small silo with --h5md, opens trajectories.h5md with MDAnalysis (no topology file) and
compares every frame's positions with trajectories.csv (the same doubles: the H5MD file is
written from the CSV's values), the frame times with the CSV's, and z with 0. Needs
python3-mdanalysis and python3-h5py (scripts/setup.sh installs both); a missing one is a
failure, not a skip."""
import csv
import math
import shutil
import subprocess
import sys
import warnings
from pathlib import Path

warnings.simplefilter("ignore", DeprecationWarning)  # MDAnalysis 2.4 imports xdrlib
import MDAnalysis  # noqa: E402
from MDAnalysis.coordinates.H5MD import H5MDReader  # noqa: E402

anomdiff, work = sys.argv[1], Path(sys.argv[2])
shutil.rmtree(work, ignore_errors=True)
work.mkdir(parents=True)
run = work / "run"
subprocess.run([anomdiff, "silo", "--orifice", "5", "--grains", "150", "--width", "12",
                "--time", "2", "--seed", "7", "--max-prep-time", "8", "--out", str(run),
                "--no-png", "--h5md", "--quiet"], check=True)

frames = {}  # t -> {id: (x, y)}
with open(run / "trajectories.csv") as f:
    for row in csv.DictReader(f):
        frames.setdefault(float(row["t"]), {})[int(row["id"])] = (float(row["x"]), float(row["y"]))
ids = sorted({i for frame in frames.values() for i in frame})
times = sorted(frames)

# docs/dem_output_format.md's two lines: reduced units, so no conversion.
h5md = str(run / "trajectories.h5md")
u = MDAnalysis.Universe.empty(H5MDReader(h5md, convert_units=False).n_atoms)
u.load_new(h5md, format="H5MD", convert_units=False)
failures = []
if u.atoms.n_atoms != len(ids):
    failures.append(f"{u.atoms.n_atoms} atoms, the CSV has {len(ids)} grain ids")
if len(u.trajectory) != len(times):
    failures.append(f"{len(u.trajectory)} frames, the CSV has {len(times)} times")
compared = 0
for ts, t in zip(u.trajectory, times):
    if not math.isclose(ts.time, t, rel_tol=1e-12, abs_tol=1e-12):
        failures.append(f"frame {ts.frame}: time {ts.time}, the CSV's {t}")
    for slot, grain in enumerate(ids):
        x, y, z = (float(v) for v in ts.positions[slot])
        if grain in frames[t]:
            # MDAnalysis hands positions over as float32: exact to its 24-bit mantissa.
            cx, cy = frames[t][grain]
            if not (math.isclose(x, cx, rel_tol=2**-23, abs_tol=1e-6) and
                    math.isclose(y, cy, rel_tol=2**-23, abs_tol=1e-6) and z == 0.0):
                failures.append(f"t = {t}, grain {grain}: ({x}, {y}, {z}) vs ({cx}, {cy}, 0)")
            compared += 1
        elif not (math.isnan(x) and math.isnan(y)):
            failures.append(f"t = {t}, grain {grain} absent but at ({x}, {y})")
print(f"MDAnalysis {MDAnalysis.__version__}: {u.atoms.n_atoms} atoms, {len(u.trajectory)} frames,"
      f" {compared} positions compared")
if compared == 0:
    failures.append("no position compared")
for line in failures[:20]:
    print("FAIL:", line)
sys.exit(1 if failures else 0)
