#include "pipeline/mesh_pipeline.h"

#include "features/crease_distance.h"
#include "features/feature_capture.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "core/error.h"
#include "core/parallel.h"

#include "invariants/face_coverage.h"
#include "invariants/face_table.h"
#include "core/cancel.h"
#include "octree/surface_index.h"
#include "pipeline/resource_estimate.h"
#include "octree/triangle_octree.h"
#include "quality/hex_volume.h"
#include "quality/jacobian.h"
#include "subdivide/local_refinement.h"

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

// The interface quads of all objects, as triangles, to measure the distance from the input to the mesh: each
// later hex of a face whose region differs from the face's first hex adds its quad, in hex-face order, with
// the later hex's vertex order. Only the vertices used are kept (in id order): the octree reads coordinates only.
SurfaceMesh interface_triangles(const HexMesh& mesh) {
  std::vector<uint32_t> slots;  // hex * 6 + face
  {
    const FaceTable faces(mesh, FaceTable::Faces::RegionBoundaries);
    faces.for_each_group([&](const FaceTable::Group& g) {
      const int first_region = mesh.region[faces.entries()[g.begin].hex()];
      for (uint32_t i = g.begin + 1; i < g.end; ++i)
        if (mesh.region[faces.entries()[i].hex()] != first_region) slots.push_back(faces.entries()[i].slot);
    });
    for (const FaceCover& c : covered_faces(mesh, faces))  // finer faces under a merged hex (S59)
      for (int i = 0; i < c.count; ++i)
        if (mesh.region[faces.entries()[c.fine[i]].hex()] != mesh.region[faces.entries()[c.coarse].hex()])
          slots.push_back(faces.entries()[c.fine[i]].slot);
  }
  std::sort(slots.begin(), slots.end());
  std::vector<uint32_t> id(mesh.vertices.size(), UINT32_MAX);
  for (uint32_t slot : slots)
    for (int i = 0; i < 4; ++i) id[mesh.hexes[slot / 6][kHexFaces[slot % 6][i]]] = 0;
  SurfaceMesh s;
  for (size_t v = 0; v < id.size(); ++v)
    if (id[v] == 0) {
      id[v] = static_cast<uint32_t>(s.vertices.size());
      s.vertices.push_back(mesh.vertices[v]);
    }
  s.triangles.reserve(slots.size() * 2);
  for (uint32_t slot : slots) {
    std::array<uint32_t, 4> c;
    for (int i = 0; i < 4; ++i) c[i] = id[mesh.hexes[slot / 6][kHexFaces[slot % 6][i]]];
    s.triangles.push_back({c[0], c[1], c[2]});
    s.triangles.push_back({c[0], c[2], c[3]});
  }
  return s;
}

// max over i in [0, n) of f(i), in parallel; max is order-independent, so the result is deterministic.
template <class F>
double parallel_max(size_t n, double init, F f) {
  return parallel_reduce(
      IndexRange(0, n, 256), init,
      [&](const IndexRange& r, double m) {
        for (size_t i = r.begin(); i != r.end(); ++i) m = std::max(m, f(i));
        return m;
      },
      [](double a, double b) { return std::max(a, b); });
}

void measure_accuracy(const PipelineInput& input, const SurfaceIndex& surfaces, MeshResult& result) {
  const SurfaceMesh iface = interface_triangles(result.mesh);
  // The interface mesh holds exactly the interface vertices.
  result.max_distance_mesh_to_surface = parallel_max(iface.vertices.size(), result.max_distance_mesh_to_surface,
                                                     [&](size_t v) { return surfaces.distance(iface.vertices[v]); });
  if (iface.triangles.empty()) return;
  const TriangleOctree tree(iface, result.domain, 12, 32);
  for (const SurfaceObject& o : input.objects)
    result.max_distance_surface_to_mesh =
        parallel_max(o.mesh.vertices.size(), result.max_distance_surface_to_mesh,
                     [&](size_t i) { return std::sqrt(tree.nearest(o.mesh.vertices[i]).squared_distance); });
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
  // Volumes in parallel, summed in hex order (the floating sum must not depend on the thread count).
  const HexMesh& m = result.mesh;
  std::vector<double> volume(m.hexes.size());
  parallel_for(IndexRange(0, m.hexes.size(), 2048), [&](const IndexRange& r) {
    for (size_t e = r.begin(); e != r.end(); ++e) volume[e] = hex_volume(m.vertices, m.hexes[e]);
  });
  for (size_t e = 0; e < m.hexes.size(); ++e) result.region_volumes[m.region[e]].mesh += volume[e];
}

// What an attempt of the subdivision loop leaves in the result, to come back to it.
struct SavedAttempt {
  RefinementRequests raise;
  HexMesh mesh;
  CellTreeStats tree;
  ClassificationStats classification;
  FinalSplitStats final_split;
  ThinPartsResult thin_parts;
};

SavedAttempt save_attempt(MeshResult& r, const RefinementRequests& raise) {
  return {raise, std::move(r.mesh), r.tree, r.classification, r.final_split, r.thin_parts};
}

void restore_attempt(SavedAttempt&& a, MeshResult& r) {
  r.mesh = std::move(a.mesh);
  r.tree = a.tree;
  r.classification = a.classification;
  r.final_split = a.final_split;
  std::vector<ThinRepairAttempt> attempts = std::move(r.thin_parts.attempts);  // every attempt made stays listed
  r.thin_parts = a.thin_parts;
  r.thin_parts.attempts = std::move(attempts);
}

// The interface's topology differs at the deepest level: the thin edges (thin_parts.h) say where parts narrower
// than a cell were missed; with `repair`, the final split is made again with a corner of each snapped into its
// part, and kept when every interface then has its surface's topology and no more pieces are inverted. Walls are
// tried first, then gaps, never both: a cell edge along a wall thinner than a cell may leave it and come back (a
// "gap" edge), and snapping that corner out of the wall would make the very hole the wall snaps close.
void repair_thin_parts(const PipelineInput& input, const CellTree& tree, const SurfaceIndex& surfaces,
                       const CornerField& corners, FinalSplitOptions split_options, bool repair, MeshResult& result) {
  const std::vector<ThinEdge> thin = find_thin_edges(tree, surfaces, corners);
  // The thin edges of this level; the attempts of a deeper level that failed stay listed.
  static_cast<ThinParts&>(result.thin_parts) = summarize_thin_parts(thin, tree.lattice(), tree.stats().finest_boundary_level());
  result.thin_parts.diagnosed = true;
  if (!repair) return;
  std::vector<ThinEdge> walls, gaps;
  for (const ThinEdge& e : thin) (e.wall ? walls : gaps).push_back(e);
  for (const std::vector<ThinEdge>* edges : {&walls, &gaps}) {
    if (edges->empty()) continue;
    split_options.thin_edges = edges;
    FinalSplitStats stats;
    HexMesh repaired = build_final_mesh(tree, surfaces, corners, split_options, stats);
    std::vector<InterfaceTopology> topology;
    const bool ok = check_interfaces(repaired, result.parent_region, input.euler, topology).ok();
    ThinRepairAttempt attempt{tree.lattice().levels(), edges == &walls, stats.thin_part_snaps, {}, stats.inverted_pieces, false};
    for (const InterfaceTopology& t : topology) attempt.euler.push_back(t.euler);
    attempt.kept = ok && stats.inverted_pieces <= result.final_split.inverted_pieces;
    result.thin_parts.attempts.push_back(attempt);
    if (!attempt.kept) continue;
    result.mesh = std::move(repaired);
    result.final_split = stats;
    result.thin_parts.repaired = true;
    return;
  }
}

// Two surfaces pass through one cell: the boundary cells there go one level deeper (the whole run when the
// refinement is not local), unless that exceeds the budget.
bool raise_where_too_close(RefinementRequests& raise, const SurfacesTooClose& e, bool local, int levels,
                           int extra_levels) {
  if (!local) {
    if (raise.everywhere >= extra_levels) return false;
    ++raise.everywhere;
    return true;
  }
  const int extra = e.level - (levels - 1) + 1;  // a leaf at tree level l makes elements of level l + 1
  if (extra > extra_levels) return false;
  raise.spots.push_back({e.cell, extra});
  return true;
}

// The objects (0-based) whose interface is not a closed 2-manifold of their surface's Euler characteristic;
// every object when the report names none.
std::vector<int> objects_with_wrong_topology(const std::vector<InterfaceTopology>& topology,
                                             const std::vector<int64_t>& euler) {
  std::vector<int> out;
  for (const InterfaceTopology& t : topology)
    if (!t.manifold || t.object >= static_cast<int>(euler.size()) || t.euler != euler[t.object]) out.push_back(t.object);
  if (out.empty())
    for (int k = 0; k < static_cast<int>(euler.size()); ++k) out.push_back(k);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// The requests with each of these objects one level deeper where the budget allows (the whole run when the
// refinement is not local).
RefinementRequests raise_objects(const RefinementRequests& raise, const std::vector<int>& objects, bool local,
                                 int extra_levels) {
  RefinementRequests next = raise;
  if (!local) {
    if (next.everywhere < extra_levels) ++next.everywhere;
    return next;
  }
  for (int k : objects)
    if (k < static_cast<int>(next.object.size()) && next.object_extra(k) < extra_levels)
      next.object[k] = next.object_extra(k) + 1;
  next.normalise();
  return next;
}

std::string object_list(const std::vector<int>& objects) {
  std::string s = objects.size() == 1 ? "object " : "objects ";
  for (size_t i = 0; i < objects.size(); ++i) s += (i ? ", " : "") + std::to_string(objects[i] + 1);
  return s;
}

// The levels per block of a hex scaffold. A lattice edge is at most the longest block edge over 2^l (a lattice line
// of a tri-linear block interpolates linearly between two opposite block edges), and the cuboid's lattice edge at
// `levels` is the rounded tolerance: l is the level nearest to it in log2 (ties finer), so the finest elements'
// edges stay within a factor sqrt(2) of tau_r. Parameter choice in doubles (squared lengths), no geometric decision.
int block_levels(const HexScaffold& scaffold, double longest, int levels) {
  double edge2 = 0;
  for (const Hex& h : scaffold.hexes)
    for (const auto& e : kHexEdges) {
      const Vec3 d = scaffold.points[h[e[1]]] - scaffold.points[h[e[0]]];
      edge2 = std::max(edge2, dot(d, d));
    }
  const double unit = std::ldexp(longest, -levels);
  int l = 1;
  while (l < Lattice::kMaxBlockLevels && std::ldexp(edge2, -2 * l) > 2 * unit * unit) ++l;
  return l;
}

}  // namespace

PipelineInput make_pipeline_input(const LoadedInput& input, const Box3& domain) {
  PipelineInput p;
  p.objects = input.objects;
  for (const auto& info : input.info) {
    p.nesting_depth.push_back(info.orientation.nesting_depth);
    p.euler.push_back(info.topology.euler);
    p.volume.push_back(info.topology.signed_volume);
  }
  p.domain = domain;
  return p;
}

void check_mesh_options(const MeshOptions& o) {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw Error(ErrorKind::BadOption, what);
  };
  require(o.tolerance >= 0 && std::isfinite(o.tolerance), "--tolerance must be positive");
  require(o.levels >= 1 && o.levels <= Lattice::kMaxLevels,
          "--levels must be between 1 and " + std::to_string(Lattice::kMaxLevels));
  require(o.final_split.cut_clamp >= 0.01 && o.final_split.cut_clamp <= 0.45, "--cut-clamp must be in [0.01, 0.45]");
  require(o.extra_levels >= 0 && o.extra_levels <= 4, "--extra-levels must be in [0, 4]");
  require(o.snap_factor >= 0 && o.snap_factor <= 2, "--snap-factor must be in [0, 2]");
  require(o.smooth.steps >= 0 && o.smooth.steps <= 1000, "--smooth must be in [0, 1000]");
  require(o.smooth.min_quality >= 0 && o.smooth.min_quality < 1, "--smooth-quality must be in [0, 1)");
  require(o.optimise.sweeps >= 0 && o.optimise.sweeps <= 100, "--optimise must be in [0, 100]");
  require(o.optimise.target > 0 && o.optimise.target <= 1, "--optimise-target must be in (0, 1]");
  require(o.distance_fit.passes >= 0 && o.distance_fit.passes <= 100, "--distance-fit must be in [0, 100]");
  require(o.lift.rounds >= 0 && o.lift.rounds <= 1000, "--lift must be in [0, 1000]");
  require(o.crease_fit.rounds >= 0 && o.crease_fit.rounds <= 100, "--crease-fit must be in [0, 100]");
  require(o.features.cos_sharp > 0 && o.features.cos_sharp <= 1, "--feature-angle must be in (0, 90) degrees");
  require(o.features.cos_corner > 0 && o.features.cos_corner <= 1, "--corner-angle must be in (0, 90) degrees");
  require(o.boundary_merge.max_angle_degrees < 90, "--merge-angle must be in [0, 90) degrees");
}

RoundedTolerance requested_tolerance(const MeshOptions& options, double longest_side) {
  return options.tolerance > 0 ? round_tolerance(options.tolerance, longest_side, options.rounding, Lattice::kMaxLevels)
                               : tolerance_from_levels(options.levels, longest_side);
}

MeshResult run_mesh_pipeline(const PipelineInput& input, const MeshOptions& options, const ProgressCallback& progress) {
  check_mesh_options(options);
  MeshResult result;
  Stopwatch clock(result.timings);
  auto say = [&](const std::string& s) {
    check_cancelled();  // between stages too (core/cancel.h)
    if (progress) progress(s);
  };
  result.domain = input.domain;
  const double longest = input.domain.longest_side();
  result.tolerance = requested_tolerance(options, longest);
  const int levels = result.tolerance.levels;
  result.requested_levels = levels;
  if (levels + options.extra_levels > Lattice::kMaxLevels)
    throw Error(ErrorKind::BadOption, "levels plus extra levels exceed " + std::to_string(Lattice::kMaxLevels));

  std::vector<const SurfaceMesh*> meshes;
  double triangles = 0;
  for (const SurfaceObject& o : input.objects) meshes.push_back(&o.mesh), triangles += double(o.mesh.triangles.size());
  check_memory_estimate(estimate_resources(meshes, input.domain, levels, options.split), options.max_memory);

  say("octree");
  const SurfaceIndex surfaces(input.objects, input.nesting_depth, input.domain, levels + 1 + options.extra_levels);
  for (int k = 0; k < surfaces.objects(); ++k) result.parent_region.push_back(surfaces.parent_region(k + 1));
  clock.lap("octree");

  // S38: the cells are "recursively subdivided till they fall into the basic cases". When two surfaces pass
  // through one leaf, when a piece stays inverted, or when an object's interface has the wrong topology, the
  // boundary cells concerned go one level deeper (each at most extra_levels times; local_refinement.h: on the
  // cuboid with adaptive splitting only where asked, carried along the surface bands it starts in; else the
  // whole run). When the thin-part repair fails at the deepest level, the shallower attempts raised for I-IFACE
  // are made again with it, deepest first (a repair can succeed where a finer lattice samples a wall in a worse
  // pattern); the deepest attempt stays the result when none succeeds.
  const bool local = options.local_refinement && !input.scaffold && options.split == SplitMode::Adaptive;
  RefinementRequests raise;
  raise.object.assign(input.objects.size(), 0);
  std::vector<RefinementRequests> raised_for_topology;
  std::optional<SavedAttempt> deepest;
  for (;;) {
    const int attempt_levels = levels + raise.deepest();
    check_memory_estimate(estimate_resources(meshes, input.domain, levels + raise.everywhere, options.split),
                          options.max_memory);
    const Lattice lattice =
        input.scaffold ? Lattice(*input.scaffold, input.domain, block_levels(*input.scaffold, longest, attempt_levels))
                       : Lattice(input.domain, attempt_levels);
    result.scaffold_blocks = static_cast<int>(lattice.blocks());
    result.block_levels = lattice.levels();
    say("subdivision (" + std::to_string(attempt_levels) + " levels" +
        (raise.local() ? " where refined, " + std::to_string(levels + raise.everywhere) + " elsewhere" : std::string()) +
        (input.scaffold ? ", " + std::to_string(lattice.levels()) + " per scaffold block" : std::string()) + ")");
    CellTree tree(
        lattice, options.split,
        [&](uint32_t block, LatticeIndex lo, LatticeIndex hi) {
          return surfaces.any_meets_box(lattice.cell_bounds(block, lo, hi));
        },
        raise.local() ? boundary_depth_function(raise, surfaces, lattice, levels) : CellTree::DepthFunction());
    clock.lap("subdivision");
    // Conforming transitions (spec/transitions.md): templates placed on the final tree, which they may refine.
    transition::TransitionPlan transitions;
    result.transitions = {};
    const bool templates = options.transitions == TransitionMode::Templates ||
                           (options.transitions == TransitionMode::Auto && !lattice.multi_block());
    if (templates && options.split == SplitMode::Adaptive) {
      say("transitions");
      transitions = transition::place_transitions(tree);
      result.transitions = transitions.stats;
      result.transitions.used = true;
      clock.lap("transitions");
    }
    result.tree = tree.stats();
    // The tree's counts give the estimate again; on a scaffold, or refined locally, only they are right
    // (resource_estimate.h).
    auto from_tree = [&](int deeper) {
      return estimate_from_tree(attempt_levels, double(result.tree.leaves), double(result.tree.boundary_leaves),
                                triangles, deeper);
    };
    result.tree_estimate = from_tree(0);
    if (input.scaffold || raise.local()) check_memory_estimate(result.tree_estimate, options.max_memory);
    auto deeper_fits = [&](bool everywhere) {
      const double bytes = input.scaffold || !everywhere
                               ? from_tree(1).bytes
                               : estimate_resources(meshes, input.domain, levels + raise.everywhere + 1, options.split).bytes;
      return options.max_memory == 0 || bytes <= double(options.max_memory);
    };
    say("classification");
    const RoundedTolerance attempt_tolerance = tolerance_from_levels(attempt_levels, longest);
    result.classification = {};
    const CornerField corners = classify_leaf_corners(tree, surfaces, attempt_tolerance.rounded, result.classification);
    clock.lap("classification");
    say("final split");
    FinalSplitOptions split_options = options.final_split;
    split_options.snap_band = options.snap_factor * attempt_tolerance.rounded;
    if (!transitions.placed.empty()) split_options.transitions = &transitions;
    result.final_split = {};
    try {
      result.mesh = build_final_mesh(tree, surfaces, corners, split_options, result.final_split);
    } catch (const SurfacesTooClose& e) {
      clock.lap("final_split");
      if (!raise_where_too_close(raise, e, local, levels, options.extra_levels))
        throw SurfacesTooClose(std::string(e.what()) + " (the cell is at " + std::to_string(e.level + 1) +
                                   " levels, the deepest --extra-levels " + std::to_string(options.extra_levels) +
                                   " allows from " + std::to_string(levels) + ")",
                               e.cell, e.level);
      result.raise_reason = "two surfaces passed through one cell";
      continue;
    }
    clock.lap("final_split");
    // S38 literal: tunnel cells are split further (the whole run one level deeper, see spec/subdivision.md).
    if (options.split_tunnels && result.final_split.tunnel_suspects > 0 && raise.everywhere < options.extra_levels) {
      result.raise_reason = "tunnel cells remained (--split-tunnels)";
      ++raise.everywhere;
      continue;
    }
    // S38: a cut piece no centre makes positive (a tunnel piece bent by a skewed scaffold block, measured) is not
    // a basic case at this resolution: one level deeper, while the budget and the memory limit allow.
    if (options.topology_raise && result.final_split.inverted_pieces > 0 && raise.everywhere < options.extra_levels &&
        deeper_fits(true)) {
      result.raise_reason = std::to_string(result.final_split.inverted_pieces) + " cut piece(s) inverted at " +
                            std::to_string(attempt_levels) + " levels";
      ++raise.everywhere;
      continue;
    }
    // S38/S67: a handle or a part thinner than a cell closes or splits, which I-IFACE sees on the unsmoothed
    // mesh already (smoothing does not change the combinatorics): the objects whose interface differs go one
    // level deeper, when the budget and the memory limit allow.
    if ((options.topology_raise || options.thin_part_repair) && !input.euler.empty()) {
      std::vector<InterfaceTopology> topology;
      if (!check_interfaces(result.mesh, result.parent_region, input.euler, topology).ok()) {
        if (!deepest && options.topology_raise) {
          const std::vector<int> failing = objects_with_wrong_topology(topology, input.euler);
          RefinementRequests next = raise_objects(raise, failing, local, options.extra_levels);
          if (next.deepest() != raise.deepest() || next.object != raise.object || next.everywhere != raise.everywhere) {
            if (deeper_fits(!local)) {
              result.raise_reason = "an interface's topology differed from its surface's (I-IFACE) at " +
                                    std::to_string(attempt_levels) + " levels (" + object_list(failing) + ")";
              raised_for_topology.push_back(raise);
              raise = std::move(next);
              continue;
            }
            result.raise_skipped = "I-IFACE failed at " + std::to_string(attempt_levels) +
                                   " levels; one level deeper would exceed the memory limit";
          }
        }
        // No deeper level: say where parts thinner than a cell are, and try the thin-part repair.
        say("thin parts");
        repair_thin_parts(input, tree, surfaces, corners, split_options, options.thin_part_repair, result);
        clock.lap("thin_parts");
        if (options.thin_part_repair && !result.thin_parts.repaired) {
          if (!deepest) deepest = save_attempt(result, raise);
          if (!raised_for_topology.empty()) {  // try the next shallower attempt with the repair
            raise = std::move(raised_for_topology.back());
            raised_for_topology.pop_back();
            continue;
          }
          raise = deepest->raise;
          restore_attempt(std::move(*deepest), result);
        } else if (deepest) {
          result.raise_reason += "; the thin-part repair failed at " + std::to_string(levels + deepest->raise.deepest()) +
                                 " levels and restored the topology at " + std::to_string(attempt_levels);
        }
      }
    }
    break;
  }
  result.refinement = raise;
  result.levels_raised = raise.deepest();
  result.finest_levels = result.tree.finest_boundary_level() + 1;  // a leaf at tree level l: elements of level l+1
  if (result.levels_raised > 0) {  // the tolerance is the coarsest boundary cell's
    const double requested = result.tolerance.requested;
    const int coarsest = result.tree.coarsest_boundary_level();
    result.tolerance = tolerance_from_levels(coarsest >= 0 ? coarsest + 1 : levels + raise.everywhere, longest);
    result.tolerance.requested = requested;
  }

  // Issue 21, beyond the paper: the pillow layer along every interface, before the smoothing moves anything.
  if (options.pillow.enabled) {
    say("pillowing");
    pillow_interfaces(result.mesh, result.parent_region, options.pillow, result.pillow);
    clock.lap("pillowing");
  }

  // S42-S57: features, then smoothing with the exact gate, on the final mesh; the invariants check its result.
  std::vector<FeatureTag> tags;  // per vertex; empty when features and smoothing are off
  std::vector<FeatureCurves> curves;  // per object, the input's creases (also measured below)
  if (options.smooth.steps > 0 || options.features.enabled) {
    say("smoothing");
    const InterfaceSet iface = interface_quads(result.mesh, result.parent_region);
    tags =
        detect_features(result.mesh, iface, surfaces, result.tolerance.rounded, options.features, result.features);
    if (options.features.enabled)
      for (const SurfaceObject& o : input.objects)
        curves.emplace_back(o.mesh, options.features.cos_sharp, 2 * result.tolerance.rounded);
    if (options.features.enabled && options.features.capture)
      tags = capture_features(result.mesh, iface, curves, result.tolerance.rounded, options.smooth.min_quality,
                              result.capture);
    clock.lap("features");  // interface quads, feature tags and capture (tools/bench shows the stages apart)
    SmoothOptions smooth = options.smooth;
    smooth.held = &result.final_split.template_inner_vertices;
    smooth_mesh(result.mesh, input.domain, iface, tags, surfaces, smooth, result.smoothing, curves);
    clock.lap("smoothing");
    if (options.optimise.sweeps > 0) {
      say("optimisation");
      optimise_worst_hexes(result.mesh, input.domain, iface, tags, surfaces, options.optimise, result.optimisation);
      clock.lap("optimisation");
    }
    if (options.distance_fit.passes > 0 && options.smooth.project) {
      DistanceFitOptions fit = options.distance_fit;
      fit.min_quality = options.smooth.min_quality;
      fit_interface_distance(result.mesh, input.domain, iface, tags, curves, surfaces, result.tolerance.rounded, fit,
                             result.distance_fit);
      clock.lap("distance_fit");
    }
    if (options.crease_fit.rounds > 0 && options.features.enabled && options.smooth.project) {
      say("crease fit");
      CreaseFitOptions fit = options.crease_fit;
      fit.min_quality = options.smooth.min_quality;
      fit_creases(result.mesh, input.domain, iface, curves, surfaces, result.tolerance.rounded, fit, options.optimise,
                  tags, result.crease_fit);
      clock.lap("crease_fit");
    }
    if (options.lift.rounds > 0) {
      say("lifting the minimum");
      LiftOptions lift = options.lift;
      lift.target = options.optimise.target;
      lift_minimum(result.mesh, input.domain, iface, tags, surfaces, lift, result.lift, curves);
      clock.lap("lift");
    }
  }

  // S59: boundary cell merging, after smoothing as in the paper (off unless --merge-angle).
  if (options.boundary_merge.max_angle_degrees >= 0) {
    say("boundary merging");
    BoundaryMergeOptions merge = options.boundary_merge;
    merge.min_quality = options.smooth.min_quality;
    merge_boundary_cells(result.mesh, input.domain, surfaces, result.tolerance.rounded, tags, merge,
                         result.boundary_merge);
    clock.lap("boundary_merge");
  }

  say("invariants");
  const HexMesh& m = result.mesh;
  result.invariants.push_back(check_hex_vertices(m));
  const HexCertificates certificates = certify_hexes(m);  // exact, once; reused by the quality summary
  result.invariants.push_back(jacobian_report(m, certificates));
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
  const JacobianSummary q = summarize_jacobians(m, certificates);
  result.quality = q;
  result.inverted = q.inverted;
  result.min_scaled_jacobian = q.min_scaled_jacobian;
  result.mean_scaled_jacobian = q.mean_scaled_jacobian;
  result.max_condition = q.max_condition;
  measure_volumes(input, result);
  measure_accuracy(input, surfaces, result);
  if (curves.empty())
    for (const SurfaceObject& o : input.objects)
      curves.emplace_back(o.mesh, options.features.cos_sharp, 2 * result.tolerance.rounded);
  const InterfaceSet final_interfaces = interface_quads(m, result.parent_region);
  result.crease_distance = measure_crease_distance(curves, m, final_interfaces, result.tolerance.rounded);
  result.worst_hex = diagnose_worst_hex(m, input.domain, final_interfaces, tags);
  clock.lap("measurements");
  return result;
}

}  // namespace hexref
