// Invariant checkers for a hex mesh (spec/invariants.md). Each is a pure function returning a report; the
// pipeline, the tests, the golden suite and `hexref check` all call these. None reuses the code it checks.
//
// Arithmetic: I-JAC uses exact orient3d on the mesh's doubles; I-DUP compares doubles exactly; the rest is
// combinatorial, except I-VOL and I-HANG which measure in floating point with the tolerance stated.
#pragma once
#include <vector>

#include "core/hex_mesh.h"
#include "core/invariant_report.h"

namespace hexref {

InvariantReport check_jacobians(const HexMesh& mesh);             // I-JAC: every corner determinant > 0
// I-JAC in two steps, so that a measurement may reuse the exact per-hex result: the first corner (VTK order)
// whose exact orient3d is not positive, -1 when all are, 8 when the hex names a missing vertex. Parallel,
// written by index: identical for every thread count. check_jacobians = jacobian_report(nonpositive_corners).
std::vector<int8_t> nonpositive_corners(const HexMesh& mesh);
InvariantReport jacobian_report(const HexMesh& mesh, const std::vector<int8_t>& bad_corner);
InvariantReport check_hex_vertices(const HexMesh& mesh);          // I-HEX8: 8 distinct, valid vertex ids
InvariantReport check_duplicate_vertices(const HexMesh& mesh);    // I-DUP: no two vertices at one position
InvariantReport check_unreferenced_vertices(const HexMesh& mesh); // I-UNREF: every vertex used by a hex
// I-CONF: every face is shared by two hexes with opposite orientation, lies on the domain box, or is a coarse
// face covered exactly by the 4 (2:1 balance) or 2 (boundary merging) faces of finer neighbours through declared
// hanging nodes (invariants/face_coverage.h).
InvariantReport check_conformity(const HexMesh& mesh, const Box3& domain);
InvariantReport check_volume(const HexMesh& mesh, const Box3& domain, double relative_tolerance);  // I-VOL
InvariantReport check_regions(const HexMesh& mesh, int objects);  // I-LAB: one region per hex, in range
InvariantReport check_hanging_nodes(const HexMesh& mesh, double relative_tolerance);  // I-HANG

// For meshes whose domain is not a box (another mesher's sphere, say): I-CONF as "faces shared by at most two
// hexes, and the faces used once form a closed oriented surface", I-VOL against the volume that surface encloses
// (exact in real arithmetic for bilinear faces; floating point). Hanging nodes are not considered here.
bool boundary_on_box(const HexMesh& mesh, const Box3& box);  // every face used once lies in a face of the box
InvariantReport check_closed_boundary(const HexMesh& mesh);
InvariantReport check_volume_enclosed(const HexMesh& mesh, double relative_tolerance);

struct InterfaceTopology {
  int object = 0;  // 0-based
  int64_t vertices = 0, edges = 0, faces = 0;
  int64_t euler = 0;
  int64_t components = 0;
  bool manifold = true;
};
// I-IFACE: the quads between region object+1 and its parent region form a closed 2-manifold whose Euler
// characteristic equals expected_euler[object]. With `open_boundary_is_exterior` (a mesh whose domain is not a
// box: another mesher's mesh of the objects alone) a face on the mesh's boundary separates its hex's region
// from the exterior (region 0), so an object meshed without its surroundings still has its interface.
InvariantReport check_interfaces(const HexMesh& mesh, const std::vector<int>& parent_region,
                                 const std::vector<int64_t>& expected_euler, std::vector<InterfaceTopology>& topology,
                                 bool open_boundary_is_exterior = false);

}  // namespace hexref
