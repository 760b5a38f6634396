"""hexref for Python: the oracle (check), the mesher (mesh) and a meshio bridge, on hexref's C++ library.

Arrays: points (n, 3) float64 in model units; hexes (m, 8) int64, 0-based, VTK_HEXAHEDRON node order; regions (m,)
int32 (0 the exterior, k >= 1 object k); hanging (k, 6) int64 rows (vertex, kind 2 or 4, masters; unused -1).
Surfaces: a file name, or a (points, triangles) pair with triangles (t, 3) int64. Errors raise hexref.Error (a
ValueError) with .kind ("non-manifold-edge", "bad-option", ...; spec/errors.md) and .exit_code (hexref's).
"""
import json
import os
from collections import namedtuple

from . import _hexref
from ._hexref import Error, read_hex_mesh, write_hex_mesh, read_surface

__version__ = _hexref.__version__

Mesh = namedtuple("Mesh", "points hexes regions hanging report")


def _surface(s):
    """(points, triangles, name) for the binding; a file's name is its path."""
    if isinstance(s, (str, os.PathLike)):
        return _hexref.read_surface(os.fspath(s)) + (os.fspath(s),)
    points, triangles = s
    return points, triangles, ""


def _options(cls, keywords):
    options = cls()
    for name, value in keywords.items():
        if not hasattr(options, name):
            raise TypeError("unknown option %r" % name)
        kind = type(getattr(options, name))
        if isinstance(value, str) and hasattr(kind, "__members__"):  # an enum, by its `hexref mesh` name
            if value not in kind.__members__:
                raise ValueError("%s must be one of %s, not %r" % (name, ", ".join(kind.__members__), value))
            value = kind.__members__[value]
        setattr(options, name, value)
    return options


def check(points, hexes, regions=None, surfaces=None, hanging=None, **options):
    """The invariants of a hex mesh (the report of `hexref check --json`, as a dict). Options: tolerance,
    surface_tolerance, domain ((lo, hi)), allow_cavities, strict, name."""
    report = _hexref.check(points, hexes, regions, hanging, [_surface(s) for s in surfaces or []],
                           _options(_hexref.CheckOptions, options))
    return json.loads(report)


def mesh(surfaces, **options):
    """The all-hex mesh of the box around the surfaces: Mesh(points, hexes, regions, hanging, report). Options are
    `hexref mesh`'s with underscores (levels=5, tolerance=0.01, split="uniform", scaffold="cuboid", smooth=0, ...)."""
    if isinstance(surfaces, (str, os.PathLike)) or (isinstance(surfaces, tuple) and len(surfaces) == 2
                                                     and not isinstance(surfaces[0], (str, os.PathLike, tuple))):
        surfaces = [surfaces]
    arrays, report = _hexref.mesh([_surface(s) for s in surfaces], _options(_hexref.MeshOptions, options))
    return Mesh(*arrays, json.loads(report))


def check_meshio(m, surfaces=None, **options):
    """check() on a meshio.Mesh: its "hexahedron" cells (other cell types are ignored), regions from the cell data
    "region" when present."""
    import numpy as np

    hexes = [block.data for block in m.cells if block.type == "hexahedron"]
    if not hexes:
        raise ValueError("the meshio mesh has no hexahedron cells")
    regions = None
    if "region" in m.cell_data:
        regions = np.concatenate([r for r, block in zip(m.cell_data["region"], m.cells) if block.type == "hexahedron"])
    return check(np.asarray(m.points, dtype=np.float64), np.concatenate(hexes), regions, surfaces, **options)
