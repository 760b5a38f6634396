// The topology raise (MeshOptions::topology_raise, spec/subdivision.md): a thin torus whose tube is narrower than
// the cells at a low level loses its handle there (I-IFACE fails); the run goes one level deeper, within
// extra_levels and the memory limit, and the interface then has the torus's Euler characteristic.
#include <gtest/gtest.h>

#include <algorithm>

#include "examples/generators.h"
#include "input/domain.h"
#include "input/load_input.h"
#include "pipeline/mesh_pipeline.h"
#include "pipeline/resource_estimate.h"

namespace hexref {
namespace {

PipelineInput thin_torus() {
  const LoadedInput loaded = prepare_objects({{"thin-torus", examples::torus({0, 0, 0}, 1.0, 0.09, 64, 16)}});
  const Box3 b = domain_from_margin(loaded.objects, 0.1);
  const Vec3 c = 0.5 * (b.lo + b.hi);
  const double h = 0.5 * b.longest_side();
  return make_pipeline_input(loaded, Box3{c - Vec3{h, h, h}, c + Vec3{h, h, h}});
}

bool interface_ok(const MeshResult& r) {
  for (const InvariantReport& i : r.invariants)
    if (i.id == "I-IFACE") return i.ok();
  ADD_FAILURE() << "no I-IFACE report";
  return false;
}

MeshOptions coarse(bool raise) {
  MeshOptions o;
  o.levels = 4;
  o.smooth.steps = 0;  // the topology is the final split's; smoothing does not change it
  o.optimise.sweeps = 0;
  o.features.enabled = false;
  o.topology_raise = raise;
  o.thin_part_repair = false;  // the raise alone (thin_parts_test.cpp tests the repair)
  return o;
}

TEST(TopologyRaise, WithoutItTheThinTorusLosesItsTopology) {
  const MeshResult r = run_mesh_pipeline(thin_torus(), coarse(false), {});
  EXPECT_EQ(r.levels_raised, 0);
  EXPECT_FALSE(interface_ok(r));
}

TEST(TopologyRaise, GoesDeeperUntilTheInterfaceMatches) {
  const MeshResult r = run_mesh_pipeline(thin_torus(), coarse(true), {});
  EXPECT_GE(r.levels_raised, 1);
  EXPECT_EQ(r.tolerance.levels, 4 + r.levels_raised);
  EXPECT_NE(r.raise_reason.find("I-IFACE"), std::string::npos) << r.raise_reason;
  EXPECT_TRUE(interface_ok(r));
  EXPECT_TRUE(r.ok());
  ASSERT_EQ(r.interfaces.size(), 1u);
  EXPECT_EQ(r.interfaces[0].euler, 0);
}

TEST(TopologyRaise, StaysWithinExtraLevels) {
  MeshOptions o = coarse(true);
  o.extra_levels = 0;
  const MeshResult r = run_mesh_pipeline(thin_torus(), o, {});
  EXPECT_EQ(r.levels_raised, 0);
  EXPECT_FALSE(interface_ok(r));
}

TEST(TopologyRaise, DoesNotGoWhereTheMemoryLimitForbids) {
  const PipelineInput in = thin_torus();
  std::vector<const SurfaceMesh*> meshes{&in.objects[0].mesh};
  const double here = estimate_resources(meshes, in.domain, 4, SplitMode::Adaptive).bytes;
  const double deeper = estimate_resources(meshes, in.domain, 5, SplitMode::Adaptive).bytes;
  ASSERT_LT(here, deeper);
  MeshOptions o = coarse(true);
  o.max_memory = static_cast<uint64_t>(0.5 * (here + deeper));
  const MeshResult r = run_mesh_pipeline(in, o, {});
  EXPECT_EQ(r.levels_raised, 0);
  EXPECT_FALSE(interface_ok(r));
  EXPECT_NE(r.raise_skipped.find("memory"), std::string::npos) << r.raise_skipped;
}

}  // namespace
}  // namespace hexref
