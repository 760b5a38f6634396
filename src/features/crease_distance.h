// How well the mesh keeps the input's sharp edges (issue 4's acceptance, spec/smoothing.md S49+): points every
// tau_r / 4 along every sharp input edge (the segments of features/feature_curves.h) are measured against the
// mesh's interface edges; a kept crease has interface edges along it, a rounded (chamfered) one does not.
// Reported as mean and max over the samples and the number of samples farther than tau_r.
//
// Arithmetic: floating point (closest points on segments). The nearest edge is found with a uniform hash grid of
// the interface edges (cell = tau_r), searched ring by ring until no unseen edge can be nearer, so the result is
// the brute-force minimum. Sequential, deterministic.
#pragma once
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/hex_mesh.h"
#include "features/feature_curves.h"
#include "features/interface_quads.h"

namespace hexref {

struct CreaseDistance {
  int64_t samples = 0;
  double mean = 0, max = 0;  // model units
  int64_t over_tau = 0;      // samples farther than tau_r from every interface edge
};

// The distance from a point to the nearest interface edge of the mesh (INFINITY when it has none), at the
// mesh's current positions: after a vertex moves, moved(v) files its edges in the cells they now meet (an edge
// may stay filed where it was too; the search only needs every edge filed in each cell it meets).
class InterfaceEdgeDistance {
 public:
  InterfaceEdgeDistance(const HexMesh& mesh, const InterfaceSet& iface, double cell);
  double operator()(const Vec3& p) const;
  void moved(uint32_t v);

 private:
  int64_t key(int64_t i, int64_t j, int64_t k) const;
  int64_t cell(double x) const;
  void file(uint32_t edge);

  const HexMesh& mesh_;
  double cell_;
  std::vector<std::pair<uint32_t, uint32_t>> edges_;  // each interface edge once
  std::unordered_map<int64_t, std::vector<uint32_t>> cells_;
  std::vector<uint32_t> edge_start_, vertex_edges_;  // CSR: the edges at each vertex (filled on the first moved())
  int64_t lo_[3], hi_[3];  // the range of filed cells

};

// The sample points: every sharp segment of every object split into pieces of at most `step`, ends included.
std::vector<Vec3> crease_samples(const std::vector<FeatureCurves>& curves, double step);
std::vector<Vec3> crease_samples(const FeatureCurves& curves, double step);  // one object

CreaseDistance measure_crease_distance(const std::vector<FeatureCurves>& curves, const HexMesh& mesh,
                                       const InterfaceSet& iface, double tau);

}  // namespace hexref
