// The Voronoi scaffold on real models placed side by side with touching bounding boxes (issue 5 acceptance):
// 2, 3 and 5 objects. Runs only when ../shared/data/meshes is present AND HEXREF_SCAFFOLD_SHARED=1: on these
// models the lateral splits take 0.5-3.5 minutes (spec/scaffold.md, measured), too slow for the default suite.
// Outcome asserted: a scaffold with every invariant (measured: 42, 86 and 217 sites).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <string>

#include "core/error.h"
#include "io/surface_readers.h"
#include "scaffold/build_scaffold.h"
#include "scaffold_support.h"
#include "support/test_support.h"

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

TEST(SharedMeshesScaffold, TwoObjects) { expect_scaffold({"spot.obj", "torus.obj"}); }
TEST(SharedMeshesScaffold, ThreeObjects) { expect_scaffold({"spot.obj", "torus.obj", "fuze.ply"}); }
TEST(SharedMeshesScaffold, FiveObjects) {
  expect_scaffold({"spot.obj", "torus.obj", "fuze.ply", "openmeeg_brain.off", "fertility.off"});
}

}  // namespace
}  // namespace hexref::scaffold
