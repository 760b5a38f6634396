// The Voronoi scaffold on real models placed side by side with touching bounding boxes (issue 5 acceptance):
// 2, 3 and 5 objects. Runs only when ../shared/data/meshes is present AND HEXREF_SCAFFOLD_SHARED=1: on these
// models the lateral splits take 0.5-3.5 minutes (spec/scaffold.md, measured), too slow for the default suite.
// Outcome asserted: a scaffold with every invariant (measured: 42, 86 and 217 sites). SharedMeshesOnScaffold.*
// (same switch) meshes them through the CLI on their Voronoi scaffold at `--levels 4` with the full check: every
// invariant, one region per object plus the exterior (measured: 99 s and 133 s for 2 and 3 objects; 5 objects,
// placed by a script 1 ulp differently, 14 min through the CLI).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <string>

#include "core/error.h"
#include "io/surface_readers.h"
#include "io/surface_writers.h"
#include "scaffold/build_scaffold.h"
#include "scaffold_support.h"
#include "support/test_support.h"
#include "../pipeline/pipeline_support.h"

namespace hexref::scaffold {
namespace {

// Reads each file, scales it to a longest side of 1 and places it so that its bounding box starts where the
// previous one ends along x (touching boxes; the surfaces stay disjoint, validation checks it).
std::vector<SurfaceMesh> side_by_side(const std::vector<std::string>& names) {
  std::vector<SurfaceMesh> out;
  double next_x = 0;
  for (const std::string& name : names) {
    ReadNotes notes;
    SurfaceMesh m = read_surface((hexref::testing::shared_meshes_dir() / name).string(), notes);
    Vec3 lo = m.vertices[0], hi = m.vertices[0];
    for (const Vec3& v : m.vertices)
      for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], v[a]), hi[a] = std::max(hi[a], v[a]);
    const double s = 1 / Box3{lo, hi}.longest_side();
    for (Vec3& v : m.vertices) v = s * (v - lo);
    double width = 0;
    for (const Vec3& v : m.vertices) width = std::max(width, v.x);
    for (Vec3& v : m.vertices) v.x += next_x;
    next_x += width;
    out.push_back(std::move(m));
  }
  return out;
}


void expect_scaffold(const std::vector<std::string>& names) {
  if (hexref::testing::shared_meshes_dir().empty()) GTEST_SKIP() << "../shared/data/meshes is absent";
  if (!std::getenv("HEXREF_SCAFFOLD_SHARED")) GTEST_SKIP() << "slow: set HEXREF_SCAFFOLD_SHARED=1";
  const auto objects = testing::objects_of(side_by_side(names));
  ASSERT_EQ(objects.size(), names.size());
  VoronoiScaffold s;
  try {
    s = build_voronoi_scaffold(objects, testing::domain_of(objects), testing::traced());
  } catch (const Error& e) {
    ADD_FAILURE() << "refused: " << e.what();
    return;
  }
  for (const auto& r : s.invariants) EXPECT_TRUE(r.ok()) << r.id << ": " << (r.examples.empty() ? "" : r.examples[0].detail);
  for (int n : s.stats.sites_per_object) EXPECT_GE(n, 1);
  ::testing::Test::RecordProperty("sites", static_cast<int>(s.sites.size()));
  ::testing::Test::RecordProperty("hexes", static_cast<int>(s.scaffold.hexes.size()));
}

void expect_mesh_on_scaffold(const std::vector<std::string>& names) {
  if (hexref::testing::shared_meshes_dir().empty()) GTEST_SKIP() << "../shared/data/meshes is absent";
  if (!std::getenv("HEXREF_SCAFFOLD_SHARED")) GTEST_SKIP() << "slow: set HEXREF_SCAFFOLD_SHARED=1";
  const std::filesystem::path dir = hexref::testing::scratch_dir("shared_on_scaffold_" + std::to_string(names.size()));
  const std::vector<SurfaceMesh> meshes = side_by_side(names);
  std::vector<std::string> files;
  for (size_t i = 0; i < meshes.size(); ++i) {
    files.push_back((dir / (std::to_string(i) + ".off")).string());
    write_surface(files.back(), meshes[i]);
  }
  // HEXREF_SCAFFOLD_SHARED_LEVELS=L meshes at L levels instead (for convergence runs).
  const char* levels = std::getenv("HEXREF_SCAFFOLD_SHARED_LEVELS");
  const hexref::testing::MeshRun r = hexref::testing::mesh_run(
      files, dir / "m.vtu", {"--scaffold", "voronoi", "--levels", levels ? levels : "4", "--check", "full"});
  ASSERT_EQ(r.result.exit_code, 0) << r.result.output;
  EXPECT_EQ(r.report["parameters"]["scaffold"], "voronoi");
  hexref::testing::expect_all_invariants_ok(r.report);
  EXPECT_EQ(r.report["accuracy"]["region_volumes"].size(), names.size() + 1);
  for (const auto& v : r.report["accuracy"]["region_volumes"]) {
    EXPECT_GT(v["mesh"].get<double>(), 0) << v;
    ::testing::Test::RecordProperty("region" + std::to_string(v["region"].get<int>()) + "_relative_error",
                                    std::to_string(v["relative_error"].get<double>()));
  }
}

TEST(SharedMeshesOnScaffold, TwoObjects) { expect_mesh_on_scaffold({"spot.obj", "torus.obj"}); }
TEST(SharedMeshesOnScaffold, ThreeObjects) { expect_mesh_on_scaffold({"spot.obj", "torus.obj", "fuze.ply"}); }
TEST(SharedMeshesOnScaffold, FiveObjects) {
  expect_mesh_on_scaffold({"spot.obj", "torus.obj", "fuze.ply", "openmeeg_brain.off", "fertility.off"});
}

TEST(SharedMeshesScaffold, TwoObjects) { expect_scaffold({"spot.obj", "torus.obj"}); }
TEST(SharedMeshesScaffold, ThreeObjects) { expect_scaffold({"spot.obj", "torus.obj", "fuze.ply"}); }
TEST(SharedMeshesScaffold, FiveObjects) {
  expect_scaffold({"spot.obj", "torus.obj", "fuze.ply", "openmeeg_brain.off", "fertility.off"});
}

}  // namespace
}  // namespace hexref::scaffold
