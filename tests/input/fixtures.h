// Closed test surfaces built in code, all with outward orientation unless said otherwise.
#pragma once
#include <string>
#include <vector>

#include "core/surface.h"

namespace hexref::fixtures {

SurfaceMesh tetrahedron(Vec3 a, Vec3 b, Vec3 c, Vec3 d);  // any corners; oriented outward from the sign of det
SurfaceMesh box_surface(Vec3 lo, Vec3 hi, int n = 1);     // n x n quads per face, diagonals alternating
SurfaceMesh octahedron(double scale = 1, Vec3 centre = {});  // |x|+|y|+|z| = scale around centre
SurfaceMesh sphere(int levels, double radius = 1, Vec3 centre = {});  // octahedron subdivided, projected
SurfaceMesh torus(int n, int m, double R, double r);      // n around the axis z, m around the tube
SurfaceMesh two_pyramids_sharing_apex();                   // edge-manifold, not vertex-manifold at vertex 0
SurfaceMesh projective_plane();                            // 6-vertex RP^2, made-up coordinates
SurfaceMesh concat(const std::vector<SurfaceMesh>& parts); // disjoint union in one index space
SurfaceMesh reversed(SurfaceMesh m);                       // every triangle flipped

// The mesh as a file's single object (split into components; throws if it has more than one).
SurfaceObject object_of(const SurfaceMesh& m, const std::string& file = "test.off");

}  // namespace hexref::fixtures
