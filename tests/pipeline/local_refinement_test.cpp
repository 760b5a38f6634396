// Local refinement (local_refinement.h, spec/subdivision.md "Local refinement"): the boundary cells of the
// surfaces that need more levels go deeper, the others keep the requested level; the mesh stays conforming,
// certified and without hanging nodes.
#include <gtest/gtest.h>

#include <algorithm>

#include "examples/generators.h"
#include "input/load_input.h"
#include "pipeline/mesh_pipeline.h"
#include "pipeline/mesh_report.h"

namespace hexref {
namespace {

// A cube domain [-2.5, 2.5]^3 around the given objects.
PipelineInput in_box(std::vector<std::pair<std::string, SurfaceMesh>> objects) {
  const LoadedInput loaded = prepare_objects(objects);
  return make_pipeline_input(loaded, Box3{{-2.5, -2.5, -2.5}, {2.5, 2.5, 2.5}});
}

// A thin torus (its tube narrower than the cells at level 5) beside a sphere the requested level resolves.
LoadedInput torus_and_sphere() {
  return prepare_objects({{"thin-torus", examples::torus({-1.2, 0, 0}, 0.8, 0.07, 64, 16)},
                          {"sphere", examples::icosphere({1.3, 0, 0}, 0.9, 3)}});
}
PipelineInput torus_beside_sphere() {
  return make_pipeline_input(torus_and_sphere(), Box3{{-2.5, -2.5, -2.5}, {2.5, 2.5, 2.5}});
}

MeshOptions plain(int levels) {
  MeshOptions o;
  o.levels = levels;
  o.smooth.steps = 0;  // the topology and the levels are the final split's
  o.optimise.sweeps = 0;
  o.lift.rounds = 0;
  o.features.enabled = false;
  o.thin_part_repair = false;  // the refinement alone
  return o;
}

bool invariant_ok(const MeshResult& r, const std::string& id) {
  for (const InvariantReport& i : r.invariants)
    if (i.id == id) return i.ok();
  ADD_FAILURE() << "no " << id << " report";
  return false;
}

// The deepest element level among the hexes of `region` (HexMesh::level).
int deepest_level(const HexMesh& m, int region) {
  int deepest = -1;
  for (size_t e = 0; e < m.hexes.size(); ++e)
    if (m.region[e] == region) deepest = std::max(deepest, int(m.level[e]));
  return deepest;
}

TEST(LocalRefinement, OnlyTheThinTorusGoesDeeper) {
  const MeshResult r = run_mesh_pipeline(torus_beside_sphere(), plain(5), {});
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(invariant_ok(r, "I-IFACE"));
  EXPECT_GE(r.levels_raised, 1);
  EXPECT_GE(r.refinement.object_extra(0), 1);  // the torus
  EXPECT_EQ(r.refinement.object_extra(1), 0);  // the sphere
  EXPECT_EQ(r.tolerance.levels, 5);            // the coarsest boundary cells keep the requested level
  EXPECT_EQ(r.finest_levels, 5 + r.levels_raised);
  EXPECT_TRUE(r.mesh.hanging.empty());
  ASSERT_EQ(r.interfaces.size(), 2u);
  EXPECT_EQ(r.interfaces[0].euler, 0);
  EXPECT_EQ(r.interfaces[1].euler, 2);
  EXPECT_EQ(deepest_level(r.mesh, 1), 5 + r.levels_raised);  // inside the torus
  EXPECT_EQ(deepest_level(r.mesh, 2), 5);                     // inside the sphere
}

TEST(LocalRefinement, TheReportSaysWhatWentDeeper) {
  const MeshResult r = run_mesh_pipeline(torus_beside_sphere(), plain(5), {});
  const nlohmann::json p = mesh_report_json(torus_and_sphere(), {}, r, nlohmann::json::object())["parameters"];
  EXPECT_EQ(p["levels"], 5);
  EXPECT_EQ(p["levels_raised"], r.levels_raised);
  ASSERT_TRUE(p.contains("refined_locally")) << p.dump();
  const nlohmann::json& local = p["refined_locally"];
  EXPECT_EQ(local["finest_levels"], 5 + r.levels_raised);
  ASSERT_EQ(local["objects"].size(), 1u);
  EXPECT_EQ(local["objects"][0]["object"], 1);
  EXPECT_EQ(local["objects"][0]["extra_levels"], r.levels_raised);
  const std::vector<int64_t> per_level = local["boundary_leaves_per_level"];
  EXPECT_GT(per_level.at(4), 0);                    // the sphere's leaves (tree level = levels - 1)
  EXPECT_GT(per_level.at(4 + r.levels_raised), 0);  // the torus's
}

TEST(LocalRefinement, MakesFewerHexesThanTheWholeRunDeeper) {
  const MeshResult local = run_mesh_pipeline(torus_beside_sphere(), plain(5), {});
  MeshOptions o = plain(5);
  o.local_refinement = false;
  const MeshResult global = run_mesh_pipeline(torus_beside_sphere(), o, {});
  ASSERT_TRUE(local.ok());
  ASSERT_TRUE(global.ok());
  EXPECT_EQ(local.levels_raised, global.levels_raised);
  EXPECT_FALSE(global.refinement.local());
  EXPECT_EQ(global.tolerance.levels, 5 + global.levels_raised);
  EXPECT_LT(double(local.mesh.hexes.size()), 0.8 * double(global.mesh.hexes.size()));
}

TEST(LocalRefinement, CloseSpheresAreSeparatedWhereTheyAreClose) {
  // Two spheres 0.08 apart with the gap inside a level-5 leaf (x in [0, 0.3125]), a third far from both.
  const PipelineInput in = in_box({{"left", examples::icosphere({-0.569, 0.8, 0}, 0.7, 3)},
                                   {"right", examples::icosphere({0.881, 0.8, 0}, 0.7, 3)},
                                   {"far", examples::icosphere({0, -1.4, 0}, 0.8, 3)}});
  const MeshResult r = run_mesh_pipeline(in, plain(5), {});
  ASSERT_TRUE(r.ok());
  EXPECT_GE(r.levels_raised, 1);
  EXPECT_FALSE(r.refinement.spots.empty());
  EXPECT_NE(r.raise_reason.find("two surfaces"), std::string::npos) << r.raise_reason;
  EXPECT_EQ(r.tolerance.levels, 5);  // the far sphere keeps the requested level
  EXPECT_TRUE(r.mesh.hanging.empty());
  for (const InterfaceTopology& t : r.interfaces) EXPECT_EQ(t.euler, 2) << "object " << t.object;
}

// One object: the request for every object is the whole run's (RefinementRequests::normalise), so the mesh is
// the global raise's, vertex for vertex.
TEST(LocalRefinement, ASingleObjectGoesDeeperExactlyAsTheWholeRun) {
  const PipelineInput in = in_box({{"thin-torus", examples::torus({0, 0, 0}, 1.0, 0.09, 64, 16)}});
  MeshOptions o = plain(5);
  const MeshResult local = run_mesh_pipeline(in, o, {});
  o.local_refinement = false;
  const MeshResult global = run_mesh_pipeline(in, o, {});
  ASSERT_TRUE(local.ok());
  ASSERT_GE(local.levels_raised, 1);
  EXPECT_FALSE(local.refinement.local());
  EXPECT_EQ(local.tolerance.levels, global.tolerance.levels);
  ASSERT_EQ(local.mesh.hexes, global.mesh.hexes);
  ASSERT_EQ(local.mesh.vertices.size(), global.mesh.vertices.size());
  for (size_t v = 0; v < local.mesh.vertices.size(); ++v) EXPECT_EQ(local.mesh.vertices[v], global.mesh.vertices[v]);
}

TEST(LocalRefinement, StaysWithinExtraLevels) {
  MeshOptions o = plain(5);
  o.extra_levels = 0;
  const MeshResult r = run_mesh_pipeline(torus_beside_sphere(), o, {});
  EXPECT_EQ(r.levels_raised, 0);
  EXPECT_FALSE(invariant_ok(r, "I-IFACE"));
}

}  // namespace
}  // namespace hexref
