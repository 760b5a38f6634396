// Golden `hexref check` cases (issue 18): small meshes in golden/check_cases/ (written by make_cases.py) that
// the oracle must judge as stated here, by exit code, by which invariants fail and by the elements named.
//   fold                a fold: two hexes on one side of a shared face, corners positive       exit 1, I-CONF
//   cavity              a box mesh with an interior hex deleted                                exit 1, I-CAVITY
//                       --allow-cavities                                                      exit 0, warning
//   unreferenced        a vertex no hex uses                                     exit 0 (warning); --strict: 1
//   interior_inverted   issue 18's one-hex counterexample, corners positive      exit 1, I-JAC (certificate)
//   twisted_face        2x1x1, one far face twisted: corners positive, det J < 0 inside     exit 1, I-JAC
// The last two depend on I-JAC being the det J certificate (exact/hex_validity.h), not the corner test; this
// test checks their geometry independently (det J on a fine grid, floating, with wide margins).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <set>
#include <tuple>

#include <nlohmann/json.hpp>

#include "core/hex_mesh.h"
#include "io/hex_mesh_io.h"
#include "support/test_support.h"

namespace hexref {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

fs::path case_file(const std::string& name) { return testing::source_dir() / "golden" / "check_cases" / (name + ".vtk"); }

struct Verdict {
  int exit_code = -1;
  json report;
  std::set<std::string> failing, warning;
  const json& invariant(const std::string& id) const {
    for (const auto& r : report["invariants"])
      if (r["id"] == id) return r;
    static const json none;
    return none;
  }
  std::string details(const std::string& id) const {
    std::string out;
    for (const auto& e : invariant(id).value("examples", json::array())) out += e["detail"].get<std::string>() + "\n";
    return out;
  }
};

Verdict check(const std::string& name, std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {"check", case_file(name).string(), "--json"};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = testing::run_hexref(args);
  Verdict v;
  v.exit_code = r.exit_code;
  const size_t brace = r.output.find('{');
  EXPECT_NE(brace, std::string::npos) << r.output;
  if (brace == std::string::npos) return v;
  v.report = json::parse(r.output.substr(brace));
  for (const auto& inv : v.report["invariants"]) {
    if (inv["fails"].get<bool>()) v.failing.insert(inv["id"]);
    else if (!inv["ok"].get<bool>()) v.warning.insert(inv["id"]);
  }
  return v;
}

using Ids = std::set<std::string>;

TEST(CheckGolden, FoldFailsConformityNamingBothHexesAndTheFace) {
  const Verdict v = check("fold");
  EXPECT_EQ(v.exit_code, 1);
  EXPECT_TRUE(v.failing.count("I-CONF")) << v.report.dump(1);
  EXPECT_FALSE(v.failing.count("I-JAC")) << "every corner of both hexes is positive";
  EXPECT_NE(v.details("I-CONF").find("face (1 2 6 5) is used by hexes 0 and 1 in the same cyclic order: a fold"),
            std::string::npos) << v.details("I-CONF");
}

// The same fold in a declared domain box goes through the box-domain conformity check.
TEST(CheckGolden, FoldInADeclaredBoxFailsConformity) {
  const Verdict v = check("fold", {"--domain", "0,0,0,1,1,1"});
  EXPECT_EQ(v.exit_code, 1);
  EXPECT_TRUE(v.report["domain"]["checked_as_box"].get<bool>());
  EXPECT_NE(v.details("I-CONF").find("hexes 0 and 1 in the same cyclic order: a fold"), std::string::npos)
      << v.details("I-CONF");
}

TEST(CheckGolden, CavityFailsNamingItsFacesAndHexes) {
  const Verdict v = check("cavity");
  EXPECT_EQ(v.exit_code, 1);
  EXPECT_EQ(v.failing, Ids{"I-CAVITY"}) << v.report.dump(1);
  EXPECT_EQ(v.invariant("I-CAVITY")["violations"], 1);
  const std::string d = v.details("I-CAVITY");
  // The deleted cell (1, 1, 1) of the 4x4x4 grid: its 6 neighbours (ids after the deletion) and 6 faces.
  EXPECT_NE(d.find("cavity of 6 faces around (0.375, 0.375, 0.375), bounded by hexes 5 17 20 21 24 36"), std::string::npos) << d;
  EXPECT_NE(d.find("(31 32 37 36)"), std::string::npos) << d;
}

TEST(CheckGolden, CavityAllowedIsAWarning) {
  const Verdict v = check("cavity", {"--allow-cavities"});
  EXPECT_EQ(v.exit_code, 0) << v.report.dump(1);
  EXPECT_EQ(v.warning, Ids{"I-CAVITY"});
  EXPECT_EQ(v.invariant("I-CAVITY")["severity"], "warning");
  EXPECT_EQ(v.report["warnings"], 1);
  EXPECT_EQ(check("cavity", {"--allow-cavities", "--strict"}).exit_code, 1);
}

TEST(CheckGolden, UnreferencedVertexIsAWarningUnlessStrict) {
  const Verdict lenient = check("unreferenced");
  EXPECT_EQ(lenient.exit_code, 0) << lenient.report.dump(1);
  EXPECT_TRUE(lenient.failing.empty()) << lenient.report.dump(1);
  EXPECT_EQ(lenient.warning, Ids{"I-UNREF"});
  EXPECT_EQ(lenient.invariant("I-UNREF")["severity"], "warning");
  EXPECT_EQ(lenient.invariant("I-UNREF")["examples"][0]["element"], 27);
  EXPECT_EQ(lenient.report["warnings"], 1);
  EXPECT_TRUE(lenient.report["domain"]["checked_as_box"].get<bool>()) << "the unused vertex does not move the box";
  const Verdict strict = check("unreferenced", {"--strict"});
  EXPECT_EQ(strict.exit_code, 1);
  EXPECT_EQ(strict.failing, Ids{"I-UNREF"});
}

// det J of the trilinear map at (u, v, w), floating point: an independent evaluation for the geometry's claims.
double det_j(const HexMesh& m, const Hex& h, double u, double v, double w) {
  static const int ref[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  Vec3 du, dv, dw;
  for (int k = 0; k < 8; ++k) {
    const double fu = ref[k][0] ? u : 1 - u, fv = ref[k][1] ? v : 1 - v, fw = ref[k][2] ? w : 1 - w;
    const double su = ref[k][0] ? 1 : -1, sv = ref[k][1] ? 1 : -1, sw = ref[k][2] ? 1 : -1;
    const Vec3& p = m.vertices[h[k]];
    du += (su * fv * fw) * p;
    dv += (fu * sv * fw) * p;
    dw += (fu * fv * sw) * p;
  }
  return dot(du, cross(dv, dw));
}

struct Extremes {
  double min_corner, min_inside;
};
Extremes extremes(const HexMesh& m, const Hex& h, int n) {
  Extremes e{1e300, 1e300};
  static const double corner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (const auto& c : corner) e.min_corner = std::min(e.min_corner, det_j(m, h, c[0], c[1], c[2]));
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      for (int k = 0; k <= n; ++k) e.min_inside = std::min(e.min_inside, det_j(m, h, double(i) / n, double(j) / n, double(k) / n));
  return e;
}

TEST(CheckGolden, InteriorInversionsHavePositiveCornersAndNegativeInteriors) {
  for (const auto& [name, hex, below] : {std::tuple{"interior_inverted", 0, -0.04}, std::tuple{"twisted_face", 1, -0.2}}) {
    const HexMesh m = read_hex_mesh(case_file(name).string());
    for (size_t e = 0; e < m.hexes.size(); ++e) {
      const Extremes x = extremes(m, m.hexes[e], 40);
      EXPECT_GT(x.min_corner, 0.04) << name << " hex " << e;
      if (static_cast<int>(e) == hex) EXPECT_LT(x.min_inside, below) << name << " hex " << e;
      else EXPECT_GT(x.min_inside, 0.5) << name << " hex " << e;
    }
  }
}

// Needs I-JAC to be the det J certificate (exact/hex_validity.h), not the 8 corner determinants alone.
TEST(CheckGolden, InteriorInversionsFailJacobian) {
  for (const std::string name : {"interior_inverted", "twisted_face"}) {
    const Verdict v = check(name);
    EXPECT_EQ(v.exit_code, 1) << name;
    EXPECT_TRUE(v.failing.count("I-JAC")) << name << ": " << v.report.dump(1);
  }
}

// The checked-in files are what make_cases.py writes (skipped without python3).
TEST(CheckGolden, CasesAreTheScriptsOutput) {
  if (std::system("command -v python3 > /dev/null 2>&1") != 0) GTEST_SKIP() << "python3 is not installed";
  const fs::path dir = testing::scratch_dir("check-cases");
  const fs::path script = testing::source_dir() / "golden" / "check_cases" / "make_cases.py";
  ASSERT_EQ(std::system(("python3 '" + script.string() + "' '" + dir.string() + "'").c_str()), 0);
  for (const std::string name : {"fold", "cavity", "unreferenced", "interior_inverted", "twisted_face"})
    EXPECT_EQ(testing::read_text(dir / (name + ".vtk")), testing::read_text(case_file(name))) << name;
}

}  // namespace
}  // namespace hexref
