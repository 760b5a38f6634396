// `hexref info --write-surface`: the contoured surfaces as files, so `hexref check MESH --surface FILE...` compares a
// level-set mesh's interfaces (topology and distance) with the surfaces it was meshed from.
#include <gtest/gtest.h>

#include "pipeline/pipeline_support.h"

namespace hexref::testing {
namespace {

namespace fs = std::filesystem;

nlohmann::json info_json(const std::vector<std::string>& args) {
  std::vector<std::string> all = {"info", "--json"};
  all.insert(all.end(), args.begin(), args.end());
  const CommandResult r = run_hexref(all);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return r.exit_code == 0 ? nlohmann::json::parse(r.output) : nlohmann::json();
}

TEST(LevelSetWriteSurface, WrittenSurfacesLetCheckCompareTopology) {
  const fs::path dir = scratch_dir("ls-write-surface");
  const std::vector<std::string> torus = {"--level-set", "torus", "--resolution", "24"};
  const MeshRun run = mesh_run({}, dir / "torus.vtu", [&] { auto a = torus; a.insert(a.end(), {"--levels", "5"}); return a; }());
  ASSERT_EQ(run.result.exit_code, 0) << run.result.output;

  const fs::path off = dir / "torus.off";
  const nlohmann::json written = info_json([&] { auto a = torus; a.insert(a.end(), {"--write-surface", off.string()}); return a; }());
  ASSERT_TRUE(fs::exists(off));
  const nlohmann::json read = info_json({off.string()});
  ASSERT_EQ(read["objects"].size(), 1u);
  EXPECT_EQ(read["objects"][0]["genus"], 1);
  EXPECT_EQ(read["objects"][0]["triangles"], written["level_set"]["surfaces"][0]["kept"]["triangles"]);

  const CommandResult same = run_hexref({"check", (dir / "torus.vtu").string(), "--surface", off.string()});
  EXPECT_EQ(same.exit_code, 0) << same.output;

  // Another topology: the check must notice (the interface is a torus, the surface a sphere).
  const fs::path sphere = dir / "sphere.off";
  info_json({"--level-set", "sphere", "--resolution", "24", "--write-surface", sphere.string()});
  const CommandResult other = run_hexref({"check", (dir / "torus.vtu").string(), "--surface", sphere.string()});
  EXPECT_EQ(other.exit_code, 1) << other.output;
  EXPECT_NE(other.output.find("I-IFACE  FAILED"), std::string::npos) << other.output;
}

TEST(LevelSetWriteSurface, SeveralIsovaluesGiveOneFileEach) {
  const fs::path dir = scratch_dir("ls-write-two");
  const fs::path a = dir / "outer.off", b = dir / "inner.obj";
  // Two isovalues of the sphere field (r - |x|): nested spheres of radius 1 and 0.6.
  const nlohmann::json j = info_json({"--level-set", "sphere", "--resolution", "20", "--iso", "0", "--iso", "0.4",
                                      "--write-surface", a.string(), "--write-surface", b.string()});
  ASSERT_EQ(j["level_set"]["surfaces"].size(), 2u);
  const nlohmann::json outer = info_json({a.string()}), inner = info_json({b.string()});
  EXPECT_EQ(outer["objects"][0]["triangles"], j["level_set"]["surfaces"][0]["kept"]["triangles"]);
  EXPECT_EQ(inner["objects"][0]["triangles"], j["level_set"]["surfaces"][1]["kept"]["triangles"]);
  EXPECT_GT(outer["objects"][0]["volume"].get<double>(), inner["objects"][0]["volume"].get<double>());
}

TEST(LevelSetWriteSurface, UsageErrorsWriteNothing) {
  const fs::path dir = scratch_dir("ls-write-errors");
  const std::string x = (dir / "x.off").string(), y = (dir / "y.off").string();
  const std::vector<std::vector<std::string>> cases = {
      {"--level-set", "sphere", "--resolution", "12", "--write-surface", x, "--write-surface", y},  // 2 files, 1 iso
      {"--level-set", "sphere", "--resolution", "12", "--iso", "0", "--iso", "0.4", "--write-surface", x},
      {"--level-set", "sphere", "--resolution", "12", "--write-surface", (dir / "x.vtu").string()},
      {(dir / "absent.off").string(), "--write-surface", x},  // surface files, no level set
  };
  for (const auto& c : cases) {
    std::vector<std::string> args = {"info"};
    args.insert(args.end(), c.begin(), c.end());
    const CommandResult r = run_hexref(args);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("bad-option"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::is_empty(dir)) << r.output;
  }
}

}  // namespace
}  // namespace hexref::testing
