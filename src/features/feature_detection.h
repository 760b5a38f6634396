// Feature detection (paper S42-S45, after Kobbelt et al. 2001): tags interface vertices smooth / edge / corner.
//
// Decisions (spec/smoothing.md): it runs on the final mesh (S42 `feature_stage = final`) and per interface
// vertex rather than per cell (S45: the tagged set is then a subset of the boundary-face vertices by
// construction). The samples (S43) are the unit normals of the vertex's object's triangles that meet the closed
// box of half-width `radius` (the pipeline: tau_r) around the vertex, found exactly (triangle-box overlap); at
// most kMaxSamples, taken evenly by triangle order when more meet the box. The two angle checks (S44):
//   sharpness: theta = min_ij n_i.n_j; a feature iff theta < cos_sharp (default 0.9, about 25.8 degrees);
//   corner: n* = unit(n_a x n_b) for the pair attaining theta, phi = max_i |n_i.n*|; a corner iff
//     phi > cos_corner (default 0.7, about 45.6 degrees), otherwise an edge.
//
// Pre: the interface set of the mesh (interface_quads). Post: tags[v] is Smooth for every vertex off the
// interface. Arithmetic: the sample set is exact; normals and the angle checks are floating point.
// Complexity: O(interface vertices * (octree query + kMaxSamples^2)), parallel, deterministic.
#pragma once
#include <cstdint>
#include <vector>

#include "features/interface_quads.h"
#include "octree/surface_index.h"

namespace hexref {

enum class FeatureTag : uint8_t { Smooth = 0, Edge = 1, Corner = 2 };

struct FeatureOptions {
  bool enabled = true;
  bool capture = true;  // S49: put interface edge chains on the input's creases (features/feature_capture.h)
  double cos_sharp = 0.9;
  double cos_corner = 0.7;
};

struct FeatureStats {
  int64_t vertices_sampled = 0;
  int64_t edge_vertices = 0;
  int64_t corner_vertices = 0;
};

inline constexpr size_t kMaxFeatureSamples = 48;

// The classification of one sample set of unit normals (exposed for the table-driven tests).
FeatureTag classify_normals(const std::vector<Vec3>& normals, const FeatureOptions& options);

std::vector<FeatureTag> detect_features(const HexMesh& mesh, const InterfaceSet& iface, const SurfaceIndex& surfaces,
                                        double radius, const FeatureOptions& options, FeatureStats& stats);

}  // namespace hexref
