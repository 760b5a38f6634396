// `hexref mesh --scaffold voronoi --stop-after scaffold`: the scaffold file (with its `cell` array) and the report's
// scaffold section; refusals with named errors that write nothing.
#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "support/test_support.h"

namespace hexref {
namespace {

using hexref::testing::read_text;
using hexref::testing::run_hexref;
using hexref::testing::scratch_dir;

std::filesystem::path two_ellipsoids(const std::filesystem::path& dir) {
  const auto off = dir / "two.off";
  EXPECT_EQ(run_hexref({"example", "two-ellipsoids", "-o", off.string()}).exit_code, 0);
  return off;
}

TEST(ScaffoldCli, VoronoiStopAfterScaffoldWritesTheScaffoldAndReport) {
  const auto dir = scratch_dir("scaffold_cli_voronoi");
  const auto off = two_ellipsoids(dir);
  const auto vtu = dir / "s.vtu", json = dir / "r.json";
  const auto r = run_hexref({"mesh", off.string(), "--scaffold", "voronoi", "--stop-after", "scaffold", "-o", vtu.string(),
                             "--report", json.string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string text = read_text(vtu);
  EXPECT_NE(text.find("Name=\"cell\""), std::string::npos);
  EXPECT_NE(text.find("Name=\"object\""), std::string::npos);
  const auto report = nlohmann::json::parse(read_text(json));
  const auto& s = report.at("scaffold");
  EXPECT_EQ(s.at("mode"), "voronoi");
  EXPECT_EQ(s.at("sites").get<int>(), 2);
  EXPECT_EQ(s.at("cells").get<int>(), 2);
  EXPECT_GT(s.at("scaffold_hexes").get<int>(), 0);
  EXPECT_TRUE(s.at("ok").get<bool>());
  EXPECT_EQ(s.at("invariants").size(), 7u);
  EXPECT_EQ(report.at("parameters").at("scaffold"), "voronoi");
  // The independent checker of `hexref check` accepts the written scaffold.
  const auto check = run_hexref({"check", vtu.string()});
  EXPECT_EQ(check.exit_code, 0) << check.output;
}

TEST(ScaffoldCli, CuboidStopAfterScaffoldIsOneHex) {
  const auto dir = scratch_dir("scaffold_cli_cuboid");
  const auto off = two_ellipsoids(dir);
  const auto vtu = dir / "s.vtu", json = dir / "r.json";
  const auto r = run_hexref({"mesh", off.string(), "--scaffold", "cuboid", "--stop-after", "scaffold", "-o", vtu.string(),
                             "--report", json.string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto report = nlohmann::json::parse(read_text(json));
  EXPECT_EQ(report.at("scaffold").at("scaffold_hexes").get<int>(), 1);
  EXPECT_EQ(run_hexref({"check", vtu.string()}).exit_code, 0);
}

TEST(ScaffoldCli, RefusalsAreNamedAndWriteNothing) {
  const auto dir = scratch_dir("scaffold_cli_refusals");
  const auto off = two_ellipsoids(dir);
  const auto out = dir / "m.vtu";
  auto r = run_hexref({"mesh", off.string(), "--scaffold", "power", "-o", out.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("bad-option"), std::string::npos) << r.output;
  r = run_hexref({"mesh", off.string(), "--stop-after", "octree", "-o", out.string()});
  EXPECT_EQ(r.exit_code, 2);
  r = run_hexref({"mesh", off.string(), "--scaffold", "voronoi", "--stop-after", "scaffold", "-o", (dir / "m.msh").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unsupported-format"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_FALSE(std::filesystem::exists(dir / "m.msh"));
}

TEST(ScaffoldCli, NestedObjectsAreRefusedWithScaffoldFailed) {
  const auto dir = scratch_dir("scaffold_cli_nested");
  const auto off = dir / "nested.off";
  ASSERT_EQ(run_hexref({"example", "nested-spheres", "-o", off.string()}).exit_code, 0);
  const auto out = dir / "s.vtu";
  auto r = run_hexref({"mesh", off.string(), "--scaffold", "voronoi", "--stop-after", "scaffold", "-o", out.string()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("scaffold-failed"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
  // Meshing on it, asked for by name: the same refusal, nothing written (auto would take the cuboid).
  const auto mesh = std::filesystem::path(out).replace_extension(".msh");
  r = run_hexref({"mesh", off.string(), "--scaffold", "voronoi", "--levels", "3", "-o", mesh.string()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("scaffold-failed"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(mesh));
}

}  // namespace
}  // namespace hexref
