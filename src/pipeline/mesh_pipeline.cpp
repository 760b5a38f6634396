#include "pipeline/mesh_pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include "octree/surface_index.h"
#include "octree/triangle_octree.h"
#include "quality/hex_volume.h"
#include "quality/jacobian.h"

namespace hexref {

namespace {

class Stopwatch {
 public:
  explicit Stopwatch(std::vector<StageTiming>& out) : out_(out), start_(std::chrono::steady_clock::now()) {}
  void lap(const std::string& stage) {
    const auto now = std::chrono::steady_clock::now();
    out_.push_back({stage, std::chrono::duration<double>(now - start_).count()});
    start_ = now;
  }

 private:
  std::vector<StageTiming>& out_;
  std::chrono::steady_clock::time_point start_;
};

// The interface quads of all objects, as triangles, to measure the distance from the input to the mesh.
SurfaceMesh interface_triangles(const HexMesh& mesh) {
  SurfaceMesh s;
  s.vertices = mesh.vertices;
  std::map<std::array<uint32_t, 4>, std::pair<int64_t, std::array<uint32_t, 4>>> faces;
  for (size_t e = 0; e < mesh.hexes.size(); ++e)
    for (int f = 0; f < 6; ++f) {
      std::array<uint32_t, 4> c, k;
      for (int i = 0; i < 4; ++i) c[i] = mesh.hexes[e][kHexFaces[f][i]];
      k = c;
      std::sort(k.begin(), k.end());
      auto [it, fresh] = faces.emplace(k, std::make_pair(static_cast<int64_t>(e), c));
      if (!fresh && mesh.region[it->second.first] != mesh.region[e]) {
        s.triangles.push_back({c[0], c[1], c[2]});
        s.triangles.push_back({c[0], c[2], c[3]});
      }
    }
  return s;
}

void measure_accuracy(const PipelineInput& input, const SurfaceIndex& surfaces, MeshResult& result) {
  const SurfaceMesh iface = interface_triangles(result.mesh);
  std::vector<bool> on_interface(result.mesh.vertices.size(), false);
  for (const Tri& t : iface.triangles)
    for (uint32_t v : t) on_interface[v] = true;
  for (size_t v = 0; v < on_interface.size(); ++v)
    if (on_interface[v])
      result.max_distance_mesh_to_surface = std::max(result.max_distance_mesh_to_surface,
                                                     surfaces.distance(result.mesh.vertices[v]));
  if (iface.triangles.empty()) return;
  const TriangleOctree tree(iface, result.domain, 12);
  for (const SurfaceObject& o : input.objects)
    for (const Vec3& p : o.mesh.vertices)
      result.max_distance_surface_to_mesh =
          std::max(result.max_distance_surface_to_mesh, std::sqrt(tree.nearest(p).squared_distance));
}

void measure_volumes(const PipelineInput& input, MeshResult& result) {
  const int objects = static_cast<int>(input.objects.size());
  result.region_volumes.assign(objects + 1, {});
  const Vec3 s = result.domain.size();
  for (int r = 0; r <= objects; ++r) {
    result.region_volumes[r].region = r;
    result.region_volumes[r].exact = r == 0 ? s.x * s.y * s.z : input.volume[r - 1];
  }
  for (int k = 0; k < objects; ++k) result.region_volumes[result.parent_region[k]].exact -= input.volume[k];
  for (size_t e = 0; e < result.mesh.hexes.size(); ++e)
    result.region_volumes[result.mesh.region[e]].mesh += hex_volume(result.mesh.vertices, result.mesh.hexes[e]);
}

}  // namespace

MeshResult run_mesh_pipeline(const PipelineInput& input, const MeshOptions& options, const ProgressCallback& progress) {
  MeshResult result;
  Stopwatch clock(result.timings);
  auto say = [&](const std::string& s) { if (progress) progress(s); };
  result.domain = input.domain;
  const double longest = input.domain.longest_side();
  result.tolerance = options.tolerance > 0
                         ? round_tolerance(options.tolerance, longest, options.rounding, Lattice::kMaxLevels)
                         : tolerance_from_levels(options.levels, longest);
  const int levels = result.tolerance.levels;
  if (levels + options.extra_levels > Lattice::kMaxLevels)
    throw Error(ErrorKind::BadOption, "levels plus extra levels exceed " + std::to_string(Lattice::kMaxLevels));

  say("octree");
  const SurfaceIndex surfaces(input.objects, input.nesting_depth, input.domain, levels + 1 + options.extra_levels);
  for (int k = 0; k < surfaces.objects(); ++k) result.parent_region.push_back(surfaces.parent_region(k + 1));
  clock.lap("octree");

  // S38: when two surfaces pass through one leaf, split further; the cut-cell construction needs every cut
  // face between cells of one level, so the whole mesh goes one level deeper (at most extra_levels times).
  for (int extra = 0;; ++extra) {
    const int attempt_levels = levels + extra;
    const Lattice lattice(input.domain, attempt_levels);
    say("subdivision (" + std::to_string(attempt_levels) + " levels)");
    const CellTree tree(lattice, options.split, [&](LatticeIndex lo, LatticeIndex hi) {
      return surfaces.any_meets_box(Box3{lattice.point(lo), lattice.point(hi)});
    });
    result.tree = tree.stats();
    clock.lap("subdivision");
    say("classification");
    const RoundedTolerance attempt_tolerance = tolerance_from_levels(attempt_levels, longest);
    result.classification = {};
    const CornerField corners = classify_leaf_corners(tree, surfaces, attempt_tolerance.rounded, result.classification);
    clock.lap("classification");
    say("final split");
    FinalSplitOptions split_options = options.final_split;
    split_options.snap_band = options.snap_factor * attempt_tolerance.rounded;
    result.final_split = {};
    try {
      result.mesh = build_final_mesh(tree, surfaces, corners, split_options, result.final_split);
    } catch (const SurfacesTooClose&) {
      clock.lap("final_split");
      if (extra >= options.extra_levels) throw;
      result.raise_reason = "two surfaces passed through one cell";
      continue;
    }
    clock.lap("final_split");
    // S38 literal: tunnel cells are split further (the whole run one level deeper, see spec/subdivision.md).
    if (options.split_tunnels && result.final_split.tunnel_suspects > 0 && extra < options.extra_levels) {
      result.raise_reason = "tunnel cells remained (--split-tunnels)";
      continue;
    }
    result.levels_raised = extra;
    if (extra > 0) {
      const double requested = result.tolerance.requested;
      result.tolerance = tolerance_from_levels(attempt_levels, longest);
      result.tolerance.requested = requested;
    }
    break;
  }

  // S42-S57: features, then smoothing with the exact gate, on the final mesh; the invariants check its result.
  if (options.smooth.steps > 0 || options.features.enabled) {
    say("smoothing");
    const InterfaceSet iface = interface_quads(result.mesh, result.parent_region);
    const std::vector<FeatureTag> tags =
        detect_features(result.mesh, iface, surfaces, result.tolerance.rounded, options.features, result.features);
    smooth_mesh(result.mesh, input.domain, iface, tags, surfaces, options.smooth, result.smoothing);
    clock.lap("smoothing");
  }

  say("invariants");
  const HexMesh& m = result.mesh;
  result.invariants.push_back(check_hex_vertices(m));
  result.invariants.push_back(check_jacobians(m));
  result.invariants.push_back(check_regions(m, surfaces.objects()));
  result.invariants.push_back(check_volume(m, input.domain, 1e-9));
  result.invariants.push_back(check_hanging_nodes(m, 1e-12));
  result.invariants.push_back(check_interfaces(m, result.parent_region, input.euler, result.interfaces));
  if (options.check == CheckLevel::Full) {
    result.invariants.push_back(check_duplicate_vertices(m));
    result.invariants.push_back(check_unreferenced_vertices(m));
    result.invariants.push_back(check_conformity(m, input.domain));
  }
  clock.lap("invariants");

  say("measurements");
  const JacobianSummary q = summarize_jacobians(m);
  result.quality = q;
  result.inverted = q.inverted;
  result.min_scaled_jacobian = q.min_scaled_jacobian;
  result.mean_scaled_jacobian = q.mean_scaled_jacobian;
  result.max_condition = q.max_condition;
  measure_volumes(input, result);
  measure_accuracy(input, surfaces, result);
  clock.lap("measurements");
  return result;
}

}  // namespace hexref
