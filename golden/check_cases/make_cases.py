#!/usr/bin/env python3
"""Writes the golden `hexref check` cases (legacy ASCII .vtk, VTK node order) next to this script.

Usage: make_cases.py [OUTPUT_DIR]

Deterministic: no randomness, coordinates written with repr(). Run it to regenerate; golden/check_golden_test.cpp
states what `hexref check` must say about each file (spec/invariants.md).
"""
import os
import sys

# The folder to write to: this script's own, or the first argument (the golden test regenerates into a scratch
# folder and compares bytes).
HERE = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
CUBE = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]


def write_vtk(name, title, points, hexes, region=None):
    lines = ["# vtk DataFile Version 3.0", title, "ASCII", "DATASET UNSTRUCTURED_GRID",
             "POINTS %d double" % len(points)]
    lines += [" ".join(repr(float(c)) for c in p) for p in points]
    lines.append("CELLS %d %d" % (len(hexes), 9 * len(hexes)))
    lines += ["8 " + " ".join(str(v) for v in h) for h in hexes]
    lines.append("CELL_TYPES %d" % len(hexes))
    lines += ["12"] * len(hexes)
    if region is not None:
        lines += ["CELL_DATA %d" % len(hexes), "SCALARS region int 1", "LOOKUP_TABLE default"]
        lines += [str(r) for r in region]
    with open(os.path.join(HERE, name), "w") as f:
        f.write("\n".join(lines) + "\n")


def grid(n, side, keep=lambda i, j, k: True, region=lambda i, j, k: 0):
    """An n x n x n grid of cubes filling [0, side]^3; the cells keep() accepts, with their region."""
    h = side / n
    index = lambda i, j, k: i + (n + 1) * (j + (n + 1) * k)
    points = [(i * h, j * h, k * h) for k in range(n + 1) for j in range(n + 1) for i in range(n + 1)]
    hexes, regions = [], []
    for k in range(n):
        for j in range(n):
            for i in range(n):
                if not keep(i, j, k):
                    continue
                hexes.append([index(i + a, j + b, k + c) for (a, b, c) in CUBE])
                regions.append(region(i, j, k))
    return points, hexes, regions


# (1) A fold: hex 1 shares hex 0's face x = 1 but lies on the same side of it (inside hex 0), every corner positive.
points = list(CUBE) + [(0.5, 0, 0), (0.5, 1, 0), (0.5, 0, 1), (0.5, 1, 1)]
write_vtk("fold.vtk", "fold: hexes 0 and 1 use face (1 2 6 5) in the same cyclic order", points,
          [[0, 1, 2, 3, 4, 5, 6, 7], [8, 1, 2, 9, 10, 5, 6, 11]])

# (2) A cavity: a 4 x 4 x 4 box mesh, region 1 in the central 2 x 2 x 2 block, its cell (1, 1, 1) deleted.
inner = lambda i, j, k: 1 if all(1 <= c <= 2 for c in (i, j, k)) else 0
points, hexes, regions = grid(4, 1.0, keep=lambda i, j, k: (i, j, k) != (1, 1, 1), region=inner)
write_vtk("cavity.vtk", "cavity: a 4x4x4 region-tagged box mesh with interior cell (1,1,1) deleted", points, hexes,
          regions)

# (3) An unreferenced vertex: a 2 x 2 x 2 box mesh and one vertex no hex uses.
points, hexes, regions = grid(2, 1.0)
write_vtk("unreferenced.vtk", "unreferenced: vertex 27 is used by no hex", points + [(0.5, 0.5, 1.5)], hexes)

# (4) Issue 18's counterexample: every corner determinant positive, det J = -0.0487 at u = 0.602 on edge P7-P6.
write_vtk("interior_inverted.vtk", "one hex, corners positive, det J < 0 inside (issue 18)",
          [(-0.03, 0.35, -0.49), (1.46, -0.45, 0.30), (1.10, 0.67, 0.36), (0.16, 1.82, 0.10),
           (0.08, 0.00, 0.97), (1.44, 0.01, 0.98), (0.68, 1.24, 0.75), (0.81, 0.83, 1.21)], [list(range(8))])

# (5) 2 x 1 x 1: hex 1's far face (nodes 1 2 6 5, x = 2 before) twisted by 75 degrees about the x axis, shrunk
# to half and warped along x (+-0.8); its corners stay >= 0.2, det J = -0.221 at (u, v, w) = (0.5, 0, 0).
points = list(CUBE) + [(1.2, 0.68, 0.19), (2.8, 0.81, 0.68), (2.8, 0.19, 0.32), (1.2, 0.32, 0.81)]
write_vtk("twisted_face.vtk", "2x1x1, hex 1's far face twisted: corners positive, det J < 0 inside", points,
          [[0, 1, 2, 3, 4, 5, 6, 7], [1, 8, 9, 2, 5, 10, 11, 6]])
