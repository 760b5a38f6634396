// S58 interior merging and S60 (hanging points only from merging or adaptivity): a merged leaf is one hex
// instead of 8, its neighbours' nodes on its faces and edges become hanging nodes, and every invariant holds;
// without merging, uniform splitting has no hanging node. The interface is untouched (same region volumes when
// positions are not post-processed), and `hexref check` accepts the merged mesh. S59 boundary merging
// (--merge-angle) after smoothing: pairs of boundary hexes become one, every invariant still holds, the minimum
// scaled Jacobian does not drop, and the 2:1 faces pass `hexref check`.
#include <gtest/gtest.h>

#include "pipeline_support.h"

namespace hexref::testing {
namespace {

const std::vector<std::string> kRaw = {"--smooth", "0", "--optimise", "0", "--no-features", "--check", "full"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

TEST(Merging, UniformInteriorLeavesBecomeOneHexAndTheMeshStaysValid) {
  const auto dir = scratch_dir("merge-uniform");
  const auto torus = example_file(dir, "torus").string();
  const MeshRun plain = mesh_run({torus}, dir / "plain.vtu", with(kRaw, {"--levels", "5", "--split", "uniform"}));
  const MeshRun merged =
      mesh_run({torus}, dir / "merged.vtu", with(kRaw, {"--levels", "5", "--split", "uniform", "--merge-interior"}));
  ASSERT_EQ(plain.result.exit_code, 0) << plain.result.output;
  ASSERT_EQ(merged.result.exit_code, 0) << merged.result.output;
  expect_all_invariants_ok(merged.report);
  EXPECT_EQ(plain.report["mesh"]["hanging_nodes"].get<int64_t>(), 0);  // S60
  const int64_t m = merged.report["subdivision"]["merged_cells"].get<int64_t>();
  EXPECT_GT(m, 0);
  EXPECT_GT(merged.report["mesh"]["hanging_nodes"].get<int64_t>(), 0);
  EXPECT_EQ(merged.report["mesh"]["hexes"].get<int64_t>(), plain.report["mesh"]["hexes"].get<int64_t>() - 7 * m);
  const auto& a = plain.report["accuracy"]["region_volumes"];
  const auto& b = merged.report["accuracy"]["region_volumes"];
  ASSERT_EQ(a.size(), b.size());
  for (size_t r = 0; r < a.size(); ++r)
    EXPECT_NEAR(a[r]["mesh"].get<double>(), b[r]["mesh"].get<double>(), 1e-9 * a[r]["exact"].get<double>());
  const CommandResult check = run_hexref({"check", (dir / "merged.vtu").string(), "--surface", torus});
  EXPECT_EQ(check.exit_code, 0) << check.output;
}

TEST(Merging, AdaptiveWithSmoothingKeepsEveryInvariant) {
  const auto dir = scratch_dir("merge-adaptive");
  const auto file = example_file(dir, "two-ellipsoids").string();
  const MeshRun merged = mesh_run({file}, dir / "m.vtu", {"--levels", "5", "--merge-interior", "--check", "full"});
  ASSERT_EQ(merged.result.exit_code, 0) << merged.result.output;
  expect_all_invariants_ok(merged.report);
  EXPECT_GT(merged.report["subdivision"]["merged_cells"].get<int64_t>(), 0);
  EXPECT_EQ(merged.report["quality"]["inverted"].get<int64_t>(), 0);
}

TEST(Merging, BoundaryPairsMergeAfterSmoothingAndEveryInvariantHolds) {
  const auto dir = scratch_dir("merge-boundary");
  const auto file = example_file(dir, "icosphere").string();
  const std::vector<std::string> common = {"--levels", "5", "--check", "full"};
  const MeshRun plain = mesh_run({file}, dir / "plain.vtu", common);
  const MeshRun merged = mesh_run({file}, dir / "merged.vtu", with(common, {"--merge-angle", "15"}));
  ASSERT_EQ(plain.result.exit_code, 0) << plain.result.output;
  ASSERT_EQ(merged.result.exit_code, 0) << merged.result.output;
  expect_all_invariants_ok(merged.report);
  EXPECT_FALSE(plain.report["boundary_merge"]["enabled"].get<bool>());
  const auto& bm = merged.report["boundary_merge"];
  const int64_t m = bm["merged"].get<int64_t>();
  EXPECT_GT(m, 0);
  EXPECT_LE(bm["max_angle_merged"].get<double>(), 15.0);
  EXPECT_EQ(merged.report["mesh"]["hexes"].get<int64_t>(), plain.report["mesh"]["hexes"].get<int64_t>() - m);
  EXPECT_EQ(merged.report["mesh"]["hanging_nodes"].get<int64_t>(),
            plain.report["mesh"]["hanging_nodes"].get<int64_t>() + 4 * m);
  EXPECT_EQ(merged.report["quality"]["inverted"].get<int64_t>(), 0);
  EXPECT_GE(merged.report["quality"]["min_scaled_jacobian"].get<double>(),
            plain.report["quality"]["min_scaled_jacobian"].get<double>());
  EXPECT_LE(merged.report["accuracy"]["max_distance_mesh_to_surface"].get<double>(),
            merged.report["parameters"]["tolerance_rounded"].get<double>());
  const CommandResult check = run_hexref({"check", (dir / "merged.vtu").string(), "--surface", file});
  EXPECT_EQ(check.exit_code, 0) << check.output;
}

TEST(Merging, MergeAngleOutsideItsRangeIsRefused) {
  const auto dir = scratch_dir("merge-angle-range");
  const auto file = example_file(dir, "icosphere").string();
  for (const char* bad : {"-1", "90", "abc"}) {
    const CommandResult r = run_hexref({"mesh", file, "-o", (dir / "x.vtu").string(), "--merge-angle", bad});
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "x.vtu"));
  }
}

}  // namespace
}  // namespace hexref::testing
