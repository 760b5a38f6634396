// Closed, outward-oriented (positive signed volume), manifold triangle surfaces for examples and tests.
//
// Arithmetic: plain double constructions (sin, cos, sqrt, midpoints); no decision depends on rounding,
// so output is deterministic for a given libm. Face orientation is fixed by construction.
// Bad parameters throw Error(ErrorKind::BadOption).
#pragma once
#include <string>
#include <vector>

#include "core/surface.h"
#include "core/vec3.h"

namespace hexref::examples {

// Subdivided icosahedron projected on the sphere: 10*4^s + 2 vertices, 20*4^s triangles (0 <= s <= 9).
SurfaceMesh icosphere(Vec3 centre, double radius, int subdivisions);
// Torus around the z axis: nu segments around z, nv around the tube; nu*nv vertices, 2*nu*nv triangles.
// Needs 0 < r < R, nu >= 3, nv >= 3.
SurfaceMesh torus(Vec3 centre, double R, double r, int nu, int nv);
// The icosphere of radius 1 scaled by `radii` (all > 0) along x, y, z.
SurfaceMesh ellipsoid(Vec3 centre, Vec3 radii, int subdivisions);
// Axis-aligned box, each face an n x n grid of quads split in 2 triangles: 6n^2+2 vertices, 12n^2
// triangles (1 <= n <= 1024). Face vertices lie exactly on the planes lo/hi.
SurfaceMesh box(Vec3 lo, Vec3 hi, int n);
// Disjoint union (vertices renumbered by offset, in order).
SurfaceMesh merge(const std::vector<SurfaceMesh>& parts);
// Same surface with every triangle reversed.
SurfaceMesh flipped(const SurfaceMesh& mesh);

// Named catalogue: "icosphere", "torus", "two-ellipsoids", "nested-spheres", "sharp-box".
std::vector<std::string> example_names();
SurfaceMesh example(const std::string& name);

}  // namespace hexref::examples
