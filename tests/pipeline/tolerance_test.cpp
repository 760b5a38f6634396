// --tolerance T is rounded to a power of two of the domain's longest side and gives the levels
// (spec/subdivision.md S27, the inventory's table), and meshes exactly like the equivalent --levels.
#include <cmath>

#include "examples/generators.h"
#include "io/surface_writers.h"
#include "pipeline/pipeline_support.h"

namespace hexref::testing {
namespace {

namespace fs = std::filesystem;

struct ToleranceCase {
  double tolerance;
  std::string rounding;  // "" = the default (linear)
  int levels;
};

TEST(PipelineTolerance, RoundingOnAUnitCubeDomain) {
  const fs::path dir = scratch_dir("tolerance");
  // A small sphere keeps the fine runs cheap; the domain is the unit cube, so the longest side is 1.
  const fs::path in = dir / "sphere.off";
  write_surface(in.string(), examples::icosphere({0.503, 0.497, 0.511}, 0.1, 2));
  const std::vector<ToleranceCase> cases = {
      {0.01, "", 7}, {0.0115, "", 7}, {0.0115, "linear", 7}, {0.0115, "log", 6}, {0.012, "", 6}, {3 * std::ldexp(1.0, -8), "", 7},
  };
  std::string hex_from_tolerance;
  for (const ToleranceCase& c : cases) {
    char t[64];
    std::snprintf(t, sizeof t, "%.17g", c.tolerance);
    SCOPED_TRACE(std::string(t) + " " + c.rounding);
    std::vector<std::string> extra = {"--domain", "0,0,0,1,1,1", "--tolerance", t};
    if (!c.rounding.empty()) extra.insert(extra.end(), {"--tolerance-rounding", c.rounding});
    const fs::path out = dir / "tol.hex";
    const MeshRun run = mesh_run({in.string()}, out, extra);
    ASSERT_EQ(run.result.exit_code, 0) << run.result.output;
    const auto& p = run.report["parameters"];
    EXPECT_EQ(p["levels"].get<int>(), c.levels);
    EXPECT_EQ(p["tolerance"].get<double>(), c.tolerance);
    EXPECT_EQ(p["tolerance_rounded"].get<double>(), std::ldexp(1.0, -c.levels));
    EXPECT_EQ(p["tolerance_relative"].get<double>(), std::ldexp(1.0, -c.levels));
    EXPECT_EQ(p["tolerance_rounding"].get<std::string>(), c.rounding.empty() ? "linear" : c.rounding);
    if (c.tolerance == 0.01) hex_from_tolerance = read_text(out);
  }
  // --tolerance 0.01 and --levels 7 are the same run.
  const fs::path out = dir / "levels.hex";
  const MeshRun run = mesh_run({in.string()}, out, {"--domain", "0,0,0,1,1,1", "--levels", "7"});
  ASSERT_EQ(run.result.exit_code, 0) << run.result.output;
  EXPECT_EQ(run.report["parameters"]["tolerance_rounded"].get<double>(), std::ldexp(1.0, -7));
  EXPECT_FALSE(hex_from_tolerance.empty());
  EXPECT_TRUE(read_text(out) == hex_from_tolerance);
}

// With the default domain the longest side is the cube made around the grown bounding box, and the tolerance
// is relative to it: the report's rounded tolerance is that side times 2^-levels.
TEST(PipelineTolerance, DefaultDomainScalesTheTolerance) {
  const fs::path dir = scratch_dir("tolerance-default");
  const fs::path in = dir / "sphere.off";
  write_surface(in.string(), examples::icosphere({10.013, -3.021, 0.007}, 25, 2));
  const MeshRun run = mesh_run({in.string()}, dir / "m.hex", {"--tolerance", "4"});
  ASSERT_EQ(run.result.exit_code, 0) << run.result.output;
  const auto& p = run.report["parameters"];
  const auto& d = p["domain"];
  double side = 0;
  for (int i = 0; i < 3; ++i) side = std::max(side, d[1][i].get<double>() - d[0][i].get<double>());
  const int levels = p["levels"].get<int>();
  EXPECT_DOUBLE_EQ(p["tolerance_rounded"].get<double>(), side * std::ldexp(1.0, -levels));
  // 4 / 60 (sphere 50 wide, 10% margin per side) = 0.0667: nearest power 2^-4 = 0.0625.
  EXPECT_EQ(levels, 4);
}

}  // namespace
}  // namespace hexref::testing
