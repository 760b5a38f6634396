// The Voronoi partition of the surface samples (paper S10-S12): the Voronoi diagram of the samples of all
// objects, each sample's cell owned by its object, and the exact separation criterion C-SEP: every triangle of
// object k lies in the union of the cells of object k's samples. Samples start as the surface vertices; while
// C-SEP fails, each failing triangle's sampling level rises and it gets the points of a finer barycentric grid
// as extra samples ("topology sampling"), a bounded number of rounds.
//
// Arithmetic: the triangulation and the co-spherical count are exact (CGAL, sample_delaunay.h). C-SEP is exact:
// a triangle t of object k fails iff the closed Voronoi cell of some foreign sample q meets t, decided by clipping
// t with q's bisector half-spaces in rationals. Candidates q come from a double bound that is conservative
// (|c - q| <= R + L: c, R the vertex average and radius of t, L its longest edge; widened for rounding).
// Sample positions added by refinement are rounded doubles: samples need not lie on the surface.
#pragma once
#include <cstdint>
#include <vector>

#include "core/invariant_report.h"
#include "core/surface.h"
#include "scaffold/sample_delaunay.h"

namespace hexref::scaffold {

struct Samples {
  std::vector<Vec3> points;
  std::vector<int> object;  // per sample: 0-based object index
};

struct SamplePartition {
  Samples samples;
  SampleDelaunay delaunay;
  int refinement_rounds = 0;    // rounds that added samples
  int64_t samples_added = 0;
  int64_t exact_cell_tests = 0;  // candidate (triangle, foreign cell) pairs decided by rational clipping
  InvariantReport separation;    // I-SEP-SAMPLES on the final samples
};

// The initial samples: every vertex of every object, duplicates (bit-identical positions) once.
Samples surface_vertex_samples(const std::vector<SurfaceObject>& objects);

// I-SEP-SAMPLES: triangles (numbered through all objects in order) that meet a foreign sample's cell.
// `exact_tests` (optional) counts the rational clippings. Pure: reads only its arguments.
InvariantReport check_sample_separation(const std::vector<SurfaceObject>& objects, const Samples& samples,
                                        const SampleDelaunay& delaunay, const Box3& box, int64_t* exact_tests = nullptr);

// Builds the diagram and refines the sampling until C-SEP holds; throws Error(ScaffoldFailed) naming the failing
// triangles when `max_rounds` rounds of refinement do not suffice.
SamplePartition partition_samples(const std::vector<SurfaceObject>& objects, const Box3& box, int max_rounds = 10);

}  // namespace hexref::scaffold
