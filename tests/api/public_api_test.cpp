// The public API (include/hexref/, spec/library.md) against the CLI it shares its code with: the same reports byte
// for byte (the CLI adds a final newline; the mesh report's timings differ run to run), named errors.
#include <gtest/gtest.h>

#include <hexref/hexref.h>

#include <nlohmann/json.hpp>

#include "support/test_support.h"

namespace hexref {
namespace {

namespace fs = std::filesystem;

fs::path example(const fs::path& dir, const std::string& name) {
  const fs::path f = dir / (name + ".off");
  const testing::CommandResult r = testing::run_hexref({"example", name, "-o", f.string()});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return f;
}

// The timings differ run to run; the read notes are the CLI's (the API gets surfaces in memory).
nlohmann::json comparable(nlohmann::json report) {
  report.erase("timings_s");
  report["input"].erase("read");
  return report;
}

void expect_same_mesh(const api::HexMesh& a, const api::HexMesh& b) {
  EXPECT_TRUE(a.points == b.points);
  EXPECT_TRUE(a.hexes == b.hexes);
  EXPECT_TRUE(a.regions == b.regions);
  ASSERT_EQ(a.hanging.size(), b.hanging.size());
  for (size_t i = 0; i < a.hanging.size(); ++i) {
    EXPECT_EQ(a.hanging[i].vertex, b.hanging[i].vertex);
    EXPECT_EQ(a.hanging[i].kind, b.hanging[i].kind);
    for (int k = 0; k < a.hanging[i].kind; ++k) EXPECT_EQ(a.hanging[i].masters[k], b.hanging[i].masters[k]);
  }
}

TEST(PublicApi, MeshAndItsReportAreTheClis) {
  const fs::path dir = testing::scratch_dir("public_api_mesh");
  const fs::path in = example(dir, "two-ellipsoids");
  const fs::path out = dir / "cli.hex", report = dir / "cli.json";
  const testing::CommandResult cli = testing::run_hexref(
      {"mesh", in.string(), "-o", out.string(), "--report", report.string(), "--levels", "4", "--max-memory", "2G", "--quiet"});
  ASSERT_EQ(cli.exit_code, 0) << cli.output;
  api::MeshOptions o;
  o.levels = 4;
  o.max_memory = uint64_t{2} << 30;
  const api::MeshOutput lib = api::mesh({api::read_surface(in.string())}, o);
  EXPECT_TRUE(lib.ok);
  EXPECT_EQ(comparable(nlohmann::json::parse(lib.report_json)), comparable(nlohmann::json::parse(testing::read_text(report))));
  expect_same_mesh(lib.mesh, api::read_hex_mesh(out.string()));  // .hex reads back bit-identically
}

TEST(PublicApi, CheckAndCompareReportsAreTheClisByteForByte) {
  const fs::path dir = testing::scratch_dir("public_api_check");
  const fs::path in = example(dir, "torus"), mesh = dir / "torus.vtu", base = dir / "base.vtu";
  ASSERT_EQ(testing::run_hexref({"mesh", in.string(), "-o", mesh.string(), "--levels", "4", "--quiet"}).exit_code, 0);
  ASSERT_EQ(testing::run_hexref({"mesh", in.string(), "-o", base.string(), "--levels", "3", "--quiet"}).exit_code, 0);
  const api::HexMesh m = api::read_hex_mesh(mesh.string());
  const api::Surface torus = api::read_surface(in.string());
  api::CheckOptions o;
  o.name = mesh.string();
  const api::CheckReport lib = api::check(m, {torus}, o);
  const testing::CommandResult cli = testing::run_hexref({"check", mesh.string(), "--surface", in.string(), "--json"});
  EXPECT_EQ(cli.exit_code, lib.ok ? 0 : 1);
  EXPECT_EQ(lib.json + "\n", cli.output);
  EXPECT_TRUE(lib.ok);
  const api::CompareReport both = api::compare(m, api::read_hex_mesh(base.string()), {torus}, mesh.string(), base.string());
  const testing::CommandResult cmp =
      testing::run_hexref({"compare", mesh.string(), base.string(), "--surface", in.string(), "--json"});
  EXPECT_EQ(both.json + "\n", cmp.output);
  EXPECT_EQ(both.ok, cmp.exit_code == 0);
}

TEST(PublicApi, BadInputIsANamedErrorAndNothingElse) {
  api::Surface open;  // a single triangle: not closed
  open.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  open.triangles = {{0, 1, 2}};
  auto kind_of = [](auto&& f) -> std::string {
    try {
      f();
    } catch (const api::Error& e) {
      return e.kind();
    }
    return "no error";
  };
  EXPECT_EQ(kind_of([&] { api::mesh({open}); }), "open-surface");
  EXPECT_EQ(kind_of([&] { api::mesh({}); }), "bad-option");
  api::Surface far = open;
  far.triangles = {{0, 1, 7}};
  EXPECT_EQ(kind_of([&] { api::mesh({far}); }), "garbage");
  api::HexMesh nan;
  nan.points.assign(8, {0, 0, 0});
  nan.points[5][1] = std::nan("");
  nan.hexes = {{0, 1, 2, 3, 4, 5, 6, 7}};
  EXPECT_EQ(kind_of([&] { api::check(nan); }), "non-finite-coordinate");
  EXPECT_EQ(kind_of([&] { api::read_hex_mesh("/nonexistent/mesh.vtu"); }), "unreadable");
  api::MeshOptions o;
  o.cut_clamp = 0.9;
  EXPECT_EQ(kind_of([&] { api::mesh({open}, o); }), "bad-option");
}

}  // namespace
}  // namespace hexref
