"""The Python module from the build tree (PYTHONPATH=<build>/python), run by ctest with /usr/bin/python3.
Exit 77 (ctest: skipped) when numpy is missing; the meshio test is skipped without meshio."""
import os
import sys
import tempfile
import unittest

try:
    import numpy as np
except ImportError:
    print("numpy is missing (Debian python3-numpy): skipped")
    sys.exit(77)
try:
    import meshio
except ImportError:
    meshio = None

import hexref


def block(n):
    """(n+1)^3 grid points, n^3 unit hexes in VTK order."""
    g = np.arange(n + 1)
    k, j, i = np.meshgrid(g, g, g, indexing="ij")
    points = np.stack([i.ravel(), j.ravel(), k.ravel()], axis=1).astype(float)
    ids = lambda a, b, c: a + (n + 1) * (b + (n + 1) * c)
    hexes = []
    for c in range(n):
        for b in range(n):
            for a in range(n):
                hexes.append([ids(a, b, c), ids(a + 1, b, c), ids(a + 1, b + 1, c), ids(a, b + 1, c),
                              ids(a, b, c + 1), ids(a + 1, b, c + 1), ids(a + 1, b + 1, c + 1), ids(a, b + 1, c + 1)])
    return points, np.array(hexes, dtype=np.int64)


def octahedron():
    points = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], dtype=float)
    triangles = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]])
    return points, triangles


def verdict(report, invariant):
    return next(r for r in report["invariants"] if r["id"] == invariant)


class Check(unittest.TestCase):
    def test_a_block_passes_and_an_inverted_hex_fails_I_JAC(self):
        points, hexes = block(2)
        self.assertTrue(hexref.check(points, hexes)["ok"])
        hexes[3] = hexes[3][[4, 5, 6, 7, 0, 1, 2, 3]]  # front and far faces exchanged: inside out
        report = hexref.check(points, hexes)
        self.assertFalse(report["ok"])
        self.assertTrue(verdict(report, "I-JAC")["fails"])
        self.assertEqual(verdict(report, "I-JAC")["violations"], 1)

    def test_bad_input_is_a_named_error(self):
        points, hexes = block(1)
        hexes[0, 0] = -1
        with self.assertRaises(hexref.Error) as caught:
            hexref.check(points, hexes)
        self.assertEqual(caught.exception.kind, "garbage")
        with self.assertRaises(ValueError):
            hexref.check(points[:, :2], hexes)  # not (n, 3)
        with self.assertRaises(hexref.Error) as caught:
            hexref.mesh([octahedron()], levels=3, cut_clamp=0.9)
        self.assertEqual(caught.exception.kind, "bad-option")

    def test_the_report_is_the_clis(self):
        points, hexes = block(2)
        report = hexref.check(points, hexes, name="block")
        self.assertEqual(report["mesh"], {"file": "block", "vertices": 27, "hexes": 8, "hanging_nodes": 0})
        self.assertEqual({r["id"] for r in report["invariants"]} >= {"I-HEX8", "I-JAC", "I-CONF"}, True)


class Mesh(unittest.TestCase):
    def test_an_octahedron_meshes_and_passes_the_oracle_with_its_surface(self):
        m = hexref.mesh([octahedron()], levels=3, smooth=2)
        self.assertEqual(m.points.shape[1], 3)
        self.assertEqual(m.hexes.shape[1], 8)
        self.assertEqual(len(m.regions), len(m.hexes))
        self.assertEqual(set(np.unique(m.regions)), {0, 1})
        self.assertEqual(m.report["mesh"]["hexes"], len(m.hexes))
        self.assertTrue(all(r["ok"] for r in m.report["invariants"]))
        report = hexref.check(m.points, m.hexes, m.regions, surfaces=[octahedron()], hanging=m.hanging)
        self.assertTrue(report["ok"], [r for r in report["invariants"] if r["fails"]])
        # Deterministic: the same input and options, the same mesh.
        again = hexref.mesh([octahedron()], levels=3, smooth=2, threads=1)
        self.assertTrue(np.array_equal(m.points, again.points) and np.array_equal(m.hexes, again.hexes))

    def test_surfaces_from_files_and_options_by_their_cli_names(self):
        scratch = os.environ.get("HEXREF_TEST_SCRATCH", tempfile.gettempdir())
        os.makedirs(scratch, exist_ok=True)
        path = os.path.join(scratch, "octahedron.off")
        p, t = octahedron()
        with open(path, "w") as f:
            f.write("OFF\n%d %d 0\n" % (len(p), len(t)))
            f.writelines("%g %g %g\n" % tuple(x) for x in p)
            f.writelines("3 %d %d %d\n" % tuple(x) for x in t)
        m = hexref.mesh(path, levels=3, split="uniform", smooth=0)
        self.assertEqual(m.report["parameters"]["split"], "uniform")
        self.assertEqual(len(m.hanging), 0)
        self.assertEqual(m.report["input"]["objects"][0]["file"], path)
        with self.assertRaises(ValueError):
            hexref.mesh(path, split="sideways")


@unittest.skipUnless(meshio, "meshio is missing (Debian python3-meshio)")
class Meshio(unittest.TestCase):
    def test_a_meshio_mesh_is_checked(self):
        points, hexes = block(2)
        mesh = meshio.Mesh(points, [("hexahedron", hexes)], cell_data={"region": [np.zeros(len(hexes), dtype=np.int32)]})
        self.assertTrue(hexref.check_meshio(mesh)["ok"])
        bad = hexes.copy()
        bad[0] = bad[0][[4, 5, 6, 7, 0, 1, 2, 3]]
        self.assertFalse(hexref.check_meshio(meshio.Mesh(points, [("hexahedron", bad)]))["ok"])

    def test_a_written_mesh_read_by_meshio_passes(self):
        scratch = os.environ.get("HEXREF_TEST_SCRATCH", tempfile.gettempdir())
        os.makedirs(scratch, exist_ok=True)
        m = hexref.mesh([octahedron()], levels=3, split="uniform")
        path = os.path.join(scratch, "octahedron.vtu")
        hexref.write_hex_mesh(path, m.points, m.hexes, m.regions)
        self.assertTrue(hexref.check_meshio(meshio.read(path), surfaces=[octahedron()])["ok"])


if __name__ == "__main__":
    unittest.main()
