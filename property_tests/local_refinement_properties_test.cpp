// Local refinement against the whole run going deeper (issue 20, spec/subdivision.md "Local refinement"), on
// random scenes with a defect the requested level misses (a thin torus, two spheres closer than a cell) beside
// ordinary shapes. A failure prints the scene and the seed; tools/fuzz-props N "LocalRefinementProperties.*" runs
// long campaigns and prints the shares (RC_CLASSIFY).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "support/scene_gen.h"

namespace hexref::props {
namespace {

struct Outcome {
  bool meshed = false;  // no error and every invariant
  MeshResult result;
};

Outcome mesh_defective(const Scene& scene, bool local) {
  const LoadedInput input = prepare_objects(files_of(scene));
  MeshOptions o;
  o.levels = scene.levels;
  o.smooth.steps = 0;  // the levels and the topology are the final split's
  o.optimise.sweeps = 0;
  o.lift.rounds = 0;
  o.features.enabled = false;
  o.local_refinement = local;
  Outcome out;
  try {
    out.result = run_mesh_pipeline(make_pipeline_input(input, default_domain(input)), o, {});
    out.meshed = out.result.ok();
  } catch (const Error& e) {  // two surfaces closer than the deepest cell: the named error, in either mode
    if (e.kind() != ErrorKind::InvariantViolated) RC_FAIL(std::string("unexpected error: ") + e.what());
  }
  return out;
}

// Where the whole run deeper meshes, local refinement meshes too, with every invariant, no hanging node and no
// more hexes; where it does not, local refinement may (it can afford no more levels: the budget is the same).
RC_GTEST_PROP(LocalRefinementProperties, MeshesWhereverTheGlobalRaiseDoesWithNoMoreHexes, ()) {
  const Scene scene = *gen_defective();
  const Outcome global = mesh_defective(scene, false), local = mesh_defective(scene, true);
  const MeshResult& r = local.result;
  RC_CLASSIFY(global.meshed, "global meshes");
  RC_CLASSIFY(local.meshed, "local meshes");
  RC_CLASSIFY(r.refinement.local(), "refined locally");
  RC_CLASSIFY(r.levels_raised > 0 && !r.refinement.local(), "every surface deeper");
  if (global.meshed) RC_ASSERT(local.meshed);
  if (!local.meshed) return;
  RC_ASSERT(r.mesh.hanging.empty());
  RC_ASSERT(r.inverted == 0);
  RC_ASSERT(r.levels_raised <= 2);
  if (global.meshed) RC_ASSERT(r.mesh.hexes.size() <= global.result.mesh.hexes.size());
}

}  // namespace
}  // namespace hexref::props
