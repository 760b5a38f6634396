// `hexref mesh` and `hexref info` on level sets (S4): analytic sets mesh with every invariant and region volumes
// converging to the analytic volumes; volumes from files; known topology; usage errors write nothing.
#include <gtest/gtest.h>

#include <cmath>

#include "levelset/analytic.h"
#include "levelset/volume_files.h"
#include "pipeline/pipeline_support.h"

namespace hexref::testing {
namespace {

namespace fs = std::filesystem;

double region_volume(const nlohmann::json& report, int region) {
  for (const auto& r : report["accuracy"]["region_volumes"])
    if (r["region"].get<int>() == region) return r["mesh"].get<double>();
  ADD_FAILURE() << "no region " << region;
  return 0;
}

TEST(LevelSetMesh, AnalyticSetsMeshWithEveryInvariantAndConvergingVolumes) {
  const fs::path dir = scratch_dir("ls-mesh");
  struct Case { const char* spec; int regions; };
  for (const Case& c : {Case{"sphere", 2}, Case{"torus", 2}, Case{"two-blobs", 3}}) {
    const AnalyticLevelSet ls = make_level_set(c.spec);
    double previous = INFINITY;
    for (const auto& [res, levels] : {std::pair{24, "5"}, std::pair{48, "6"}}) {
      SCOPED_TRACE(std::string(c.spec) + " at " + std::to_string(res));
      const MeshRun run = mesh_run({}, dir / (std::string(c.spec) + std::to_string(res) + ".vtu"),
                                   {"--level-set", c.spec, "--resolution", std::to_string(res), "--levels", levels,
                                    "--check", "full", "--expect-components", std::to_string(ls.components),
                                    "--expect-genus", std::to_string(ls.genus)});
      ASSERT_EQ(run.result.exit_code, 0) << run.result.output;
      expect_all_invariants_ok(run.report);
      EXPECT_EQ(run.report["mesh"]["regions"].size(), static_cast<size_t>(c.regions));
      const auto& surface = run.report["level_set"]["surfaces"][0]["kept"];
      EXPECT_EQ(surface["components"].get<int>(), ls.components);
      EXPECT_EQ(surface["genus"].get<int>(), ls.genus);
      double inside = 0;
      for (int r = 1; r < c.regions; ++r) inside += region_volume(run.report, r);
      const double error = std::fabs(inside - ls.volume) / ls.volume;
      EXPECT_LT(error, previous);
      previous = error;
    }
    EXPECT_LT(previous, 0.03) << c.spec;
  }
}

TEST(LevelSetMesh, VolumeFileWithTwoIsovaluesGivesNestedRegions) {
  const fs::path dir = scratch_dir("ls-nested");
  // A CT-like integer volume: a ball of "bone" (2000) inside a ball of "skin" (1000) in "air" (0), smoothed radially.
  ScalarVolume v;
  v.dims = {20, 20, 20};
  v.spacing = {1.5, 1.5, 1.5};
  v.origin = {0, 0, 0};
  for (int64_t k = 0; k < 20; ++k)
    for (int64_t j = 0; j < 20; ++j)
      for (int64_t i = 0; i < 20; ++i) {
        const double r = norm(v.point(i, j, k) - Vec3{14.25, 14.25, 14.25});
        v.values.push_back(std::round(std::clamp(3000 - 200 * r, 0.0, 3000.0)));
      }
  const fs::path mhd = write_mhd(dir, "phantom", v, ScalarType::Int16, true);
  const MeshRun run = mesh_run({}, dir / "phantom.vtu", {"--volume", mhd.string(), "--iso", "999.5", "--iso", "1999.5",
                                                        "--levels", "5", "--check", "full"});
  ASSERT_EQ(run.result.exit_code, 0) << run.result.output;
  expect_all_invariants_ok(run.report);
  EXPECT_EQ(run.report["mesh"]["regions"].size(), 3u);
  ASSERT_EQ(run.report["input"]["objects"].size(), 2u);
  EXPECT_EQ(run.report["level_set"]["surfaces"].size(), 2u);
  EXPECT_EQ(run.report["level_set"]["format"], "mhd");

  const CommandResult check = run_hexref({"check", (dir / "phantom.vtu").string()});
  EXPECT_EQ(check.exit_code, 0) << check.output;

  const CommandResult info = run_hexref({"info", "--volume", mhd.string(), "--iso", "999.5", "--iso", "1999.5", "--json"});
  ASSERT_EQ(info.exit_code, 0) << info.output;
  const nlohmann::json j = nlohmann::json::parse(info.output);
  ASSERT_EQ(j["level_set"]["surfaces"].size(), 2u);
  for (const auto& s : j["level_set"]["surfaces"]) {
    EXPECT_EQ(s["kept"]["components"].get<int>(), 1);
    EXPECT_EQ(s["kept"]["genus"].get<int>(), 0);
    EXPECT_GT(s["kept"]["triangles"].get<int>(), 0);
  }
  const CommandResult text = run_hexref({"info", "--volume", mhd.string(), "--iso", "999.5"});
  EXPECT_NE(text.output.find("iso 999.5: extracted"), std::string::npos) << text.output;
}

TEST(LevelSetMesh, TopologyMismatchAndUsageErrorsWriteNothing) {
  const fs::path dir = scratch_dir("ls-errors");
  const fs::path out = dir / "x.vtu";
  const fs::path mhd = write_mhd(dir, "v", test_volume({6, 6, 6}));
  struct Case { std::vector<std::string> args; std::string kind; };
  const std::vector<Case> cases = {
      {{"--level-set", "torus", "--resolution", "16", "--expect-genus", "0"}, "topology-mismatch"},
      {{"--level-set", "two-blobs", "--resolution", "16", "--expect-components", "1"}, "topology-mismatch"},
      {{"--level-set", "cube"}, "bad-option"},
      {{"--level-set", "torus:R=0.1,r=0.5"}, "bad-option"},
      {{"--level-set", "sphere", "--resolution", "2"}, "bad-option"},
      {{"--volume", mhd.string()}, "bad-option"},  // no --iso
      {{"--volume", mhd.string(), "--level-set", "sphere", "--iso", "1"}, "bad-option"},
      {{"--volume", mhd.string(), "--iso", "50", "--pad-value", "60"}, "bad-option"},
      {{"--volume", mhd.string(), "--iso", "50", "--iso", "60", "--expect-genus", "0", "--expect-genus", "0",
        "--expect-genus", "0"}, "bad-option"},
      {{"--volume", (dir / "absent.mhd").string(), "--iso", "1"}, "unreadable"},
      {{"--volume", mhd.string(), "--iso", "1000"}, "empty-input"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"mesh", "-o", out.string(), "--quiet"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const CommandResult r = run_hexref(args);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(c.kind), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(LevelSetMesh, SharedHeadsqExtractsNestedValidSurfaces) {
  const fs::path vols = source_dir().parent_path() / "shared" / "data" / "volumes";
  if (!fs::is_directory(vols / "headsq")) GTEST_SKIP() << "no shared volumes";
  // The largest components (the README's figures are for the largest regions), marching cubes for speed.
  const CommandResult r = run_hexref({"info", "--volume", (vols / "headsq/headsq.mhd").string(), "--iso", "499.5",
                                      "--iso", "1149.5", "--keep-largest", "--contour", "mc33", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);
  const auto& skin = j["level_set"]["surfaces"][0]["kept"];
  const auto& bone = j["level_set"]["surfaces"][1]["kept"];
  // README of the data (VTK marching cubes, largest region): skin 2.25 L, bone 0.57 L (mm^3); real CT is not genus 0.
  EXPECT_NEAR(skin["volume"].get<double>(), 2.25e6, 0.05e6);
  EXPECT_NEAR(bone["volume"].get<double>(), 0.57e6, 0.03e6);
  EXPECT_GT(bone["genus"].get<int>(), 0);
  int deepest = 0;
  for (const auto& o : j["objects"]) deepest = std::max(deepest, o["nesting_depth"].get<int>());
  EXPECT_GE(deepest, 1);  // the bone inside the skin
}

}  // namespace
}  // namespace hexref::testing
