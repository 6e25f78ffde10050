#!/usr/bin/python3
"""Writes the small trajectory files the CLI tests read (tests/cli/CMakeLists.txt):
brownian.csv (our CSV) and brownian.dump (the same data as a LAMMPS dump, steps of dt = 0.01),
40 Brownian particles x 33 frames, seed 4. Run from this folder: /usr/bin/python3 make_cli_data.py"""
import random

random.seed(4)
n, frames, dt = 40, 33, 0.01
x = [[0.0] * frames for _ in range(n)]
y = [[0.0] * frames for _ in range(n)]
for i in range(n):
    x[i][0], y[i][0] = random.uniform(0, 10), random.uniform(0, 10)
    for k in range(1, frames):
        x[i][k] = round(x[i][k - 1] + random.gauss(0, 0.1), 6)
        y[i][k] = round(y[i][k - 1] + random.gauss(0, 0.1), 6)
with open("brownian.csv", "w") as f:
    f.write("id,t,x,y\n")
    for k in range(frames):
        for i in range(n):
            f.write(f"{i + 1},{k * dt!r},{x[i][k]!r},{y[i][k]!r}\n")
with open("brownian.dump", "w") as f:
    for k in range(frames):
        f.write(f"ITEM: TIMESTEP\n{k}\nITEM: NUMBER OF ATOMS\n{n}\n")
        f.write("ITEM: BOX BOUNDS pp pp pp\n-100 100\n-100 100\n-0.5 0.5\n")
        f.write("ITEM: ATOMS id type xu yu zu\n")
        for i in reversed(range(n)):  # unsorted rows
            f.write(f"{i + 1} 1 {x[i][k]!r} {y[i][k]!r} 0\n")
