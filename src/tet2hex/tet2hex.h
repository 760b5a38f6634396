// Paper step S89: the TetGen -> hex baseline. TetGen (library, TetGen 1.5) meshes the domain box with the input
// surfaces as internal facets and one region point per region; every tet is then split into 4 hexes (the
// Eppstein split = the midpoint subdivision of S20 applied to a tet with c = its centroid):
//   corner v0 of the positively oriented tet (v0,v1,v2,v3) gets
//   H = (v0, m01, f012, m02, m03, f013, c, f023)   (VTK order; det[m01-v0, m02-v0, m03-v0] = det/8 > 0),
// and corners v1, v2, v3 the same with the even permutations (1,0,3,2), (2,3,0,1), (3,2,1,0).
// Midpoints, face centroids and centroids are keyed by their sorted TetGen vertex ids, so a point shared by
// several tets is created once (conforming, no duplicate vertices, no hanging nodes).
//
// TetGen runs in a forked child process that sends its result through a pipe: an abort, a segfault or a TetGen
// error exit in TetGen becomes Error(TetgenFailed) naming what happened, never the end of hexref.
// Arithmetic: region points are chosen with exact region queries (SurfaceIndex::region_of); tet orientation is
// exact orient3d; derived points are floating point (a + b) / 2, (a + b + c) / 3, (a + b + c + d) / 4 computed
// from the sorted ids (so they do not depend on which tet creates them).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/hex_mesh.h"
#include "core/surface.h"
#include "core/vec3.h"

namespace hexref {

struct TetMesh {
  std::vector<Vec3> points;
  std::vector<std::array<uint32_t, 4>> tets;  // positively oriented (exact orient3d > 0) after tetrahedralize_domain
  std::vector<int32_t> region;                // per tet: 0 exterior, k object k
};

struct TetgenOptions {
  double quality = 1.414;  // radius-edge bound (TetGen -q)
  double max_volume = 0;   // TetGen -a; 0: no bound
  std::string switches;    // when not empty, used instead of "pq<quality>a<max_volume>"; "pzAQ" are always added
};

// The volume of a regular tetrahedron of edge t: t^3 / (6 sqrt 2) (the volume bound matching a tolerance t).
double regular_tet_volume(double t);

// One point strictly inside each region: result[0] in the exterior (inside `domain`), result[k] inside object k
// and outside its children (exact check with SurfaceIndex::region_of). Throws TetgenFailed if none is found for
// some object (a flat or degenerate surface, or one thinner than the probe offsets everywhere): the PLC cannot
// be handed to TetGen.
std::vector<Vec3> region_points(const std::vector<SurfaceObject>& objects, const std::vector<int>& nesting_depth,
                                const Box3& domain);

// The switch string actually passed to TetGen.
std::string tetgen_switches(const TetgenOptions& options);

// Tetrahedralizes the box `domain` with every object's triangles as facets. Objects must be validated (disjoint,
// closed, no self-intersections) and strictly inside the domain. Throws Error(TetgenFailed) when TetGen fails
// or dies (the message says how), Error(InvariantViolated) when its output is not a region-tagged tet mesh.
TetMesh tetrahedralize_domain(const std::vector<SurfaceObject>& objects, const std::vector<int>& nesting_depth,
                              const Box3& domain, const TetgenOptions& options);

// The 4-hexes-per-tet split (see above); region copied to each hex, level left empty.
HexMesh tets_to_hexes(const TetMesh& tets);

}  // namespace hexref
