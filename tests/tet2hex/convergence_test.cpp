// S89 convergence against the baseline: hexref's region-volume error must shrink as the tolerance halves
// (the interface is within tau_r of the surface, so the error is O(area * tau_r)); the TetGen baseline at the
// same tolerance keeps the input facets, so its volumes are exact at every tau. Both meshes pass the oracle.
// The table printed is the convergence study (error / tau / elements per level).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "examples/generators.h"
#include "io/surface_writers.h"
#include "support/test_support.h"

namespace hexref {
namespace {

TEST(Convergence, HexrefVolumeErrorShrinksWithTauAndTheBaselineIsExact) {
  const auto dir = testing::scratch_dir("convergence");
  const auto surface = (dir / "torus.off").string();
  write_surface(surface, examples::example("torus"));
  std::vector<double> error;
  std::printf("level  tau        hexref hexes  |dV|/V (object)  tet2hex hexes  |dV|/V (object)\n");
  for (int level = 4; level <= 6; ++level) {  // level 3 does not resolve the tube (tau_r > its radius)
    const auto hex = (dir / ("l" + std::to_string(level) + ".hex")).string();
    const auto report = (dir / ("l" + std::to_string(level) + ".json")).string();
    auto r = testing::run_hexref({"mesh", surface, "-o", hex, "--levels", std::to_string(level), "--report", report, "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const double tau = nlohmann::json::parse(testing::read_text(report))["parameters"]["band"].get<double>();
    const auto tet = (dir / ("t" + std::to_string(level) + ".vtu")).string();
    r = testing::run_hexref({"tet2hex", surface, "-o", tet, "--tolerance", std::to_string(4 * tau)});  // element edge 4 tau: volumes are exact anyway
    ASSERT_EQ(r.exit_code, 0) << r.output;
    r = testing::run_hexref({"compare", hex, tet, "--surface", surface, "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.output;  // both pass every oracle invariant
    const auto j = nlohmann::json::parse(r.output);
    const auto& a = j["a"]["regions"][1];
    const auto& b = j["b"]["regions"][1];
    const double exact = a["exact"].get<double>();
    error.push_back(std::fabs(a["error"].get<double>()) / exact);
    const double baseline = std::fabs(b["error"].get<double>()) / exact;
    std::printf("%5d  %.6f  %12lld  %15.3e  %13lld  %15.3e\n", level, tau, j["a"]["hexes"].get<long long>(), error.back(),
                j["b"]["hexes"].get<long long>(), baseline);
    EXPECT_LT(baseline, 1e-9);
  }
  EXPECT_LT(error[1], error[0]);
  EXPECT_LT(error[2], error[1]);
  EXPECT_LT(error[2], 0.5 * error[0]);  // two halvings of tau: at least a factor 2 (first order gives 4)
}

}  // namespace
}  // namespace hexref
