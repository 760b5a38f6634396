// include/hexref/mesh.h on the library's entry point of `hexref mesh` (pipeline/mesh_run.h).
#include "hexref/mesh.h"

#include "api/boundary.h"
#include "pipeline/mesh_run.h"

namespace hexref::api {

namespace {

MeshRunOptions internal_options(const MeshOptions& o) {
  MeshRunOptions r;
  hexref::MeshOptions& m = r.mesh;
  m.levels = o.levels;
  m.tolerance = o.tolerance;
  m.rounding = o.tolerance_rounding == ToleranceRounding::Log     ? hexref::ToleranceRounding::Log
               : o.tolerance_rounding == ToleranceRounding::Floor ? hexref::ToleranceRounding::Floor
                                                                  : hexref::ToleranceRounding::Linear;
  m.split = o.split == Split::Uniform ? SplitMode::Uniform : SplitMode::Adaptive;
  m.transitions = o.transitions == Transitions::Templates ? TransitionMode::Templates
                  : o.transitions == Transitions::Hanging ? TransitionMode::Hanging
                                                          : TransitionMode::Auto;
  m.check = o.check == Checks::Full ? CheckLevel::Full : CheckLevel::Cheap;
  m.smooth.steps = o.smooth;
  m.smooth.min_quality = o.smooth_quality;
  m.optimise.sweeps = o.optimise;
  m.optimise.target = o.optimise_target;
  m.distance_fit.passes = o.distance_fit;
  m.crease_fit.rounds = o.crease_fit;
  m.lift.rounds = o.lift;
  m.features.enabled = o.features;
  m.features.capture = o.feature_capture;
  m.features.cos_sharp = o.feature_cos;
  m.features.cos_corner = o.corner_cos;
  m.boundary_merge.max_angle_degrees = o.merge_angle;
  m.final_split.merge_interior = o.merge_interior;
  m.final_split.cut_clamp = o.cut_clamp;
  m.extra_levels = o.extra_levels;
  m.split_tunnels = o.split_tunnels;
  m.topology_raise = o.topology_raise;
  m.local_refinement = o.local_refinement;
  m.pillow.enabled = o.pillow != Pillow::Off;
  m.pillow.inside = o.pillow == Pillow::Both || o.pillow == Pillow::Inside;
  m.pillow.outside = o.pillow == Pillow::Both || o.pillow == Pillow::Outside;
  m.thin_part_repair = o.thin_part_repair;
  m.snap_factor = o.snap_factor;
  m.max_memory = o.max_memory;
  if (o.domain) r.domain = api_detail::box_of(*o.domain);
  r.margin = o.margin;
  r.scaffold = o.scaffold == Scaffold::Cuboid    ? ScaffoldChoice::Cuboid
               : o.scaffold == Scaffold::Voronoi ? ScaffoldChoice::Voronoi
                                                 : ScaffoldChoice::Auto;
  r.threads = o.threads;
  return r;
}

}  // namespace

MeshOutput mesh(const std::vector<Surface>& surfaces, const MeshOptions& options) {
  return api_detail::guarded([&] {
    MeshSource source;
    source.surfaces = api_detail::named_surfaces(surfaces);
    if (source.surfaces.empty()) throw hexref::Error(ErrorKind::BadOption, "no input surface given");
    const MeshRunResult run = run_mesh(std::move(source), internal_options(options));
    return MeshOutput{api_detail::to_public(run.mesh.mesh), run.ok(), run.report.dump(2)};
  });
}

}  // namespace hexref::api
