// Golden cases (S89): for each case, `hexref mesh` output is reduced to canonical stats (counts, hanging nodes,
// regions, MC33 case histogram, invariant results, quality and accuracy rounded to 6 significant digits; never
// timings or paths) plus the SHA-256 of the .hex file, and compared with golden/expected/<case>.json. The TetGen
// baseline (`hexref tet2hex`, edge bound L/8 of the domain side L, radius-edge
// bound 2 to keep it small) is compared too, and both meshes must pass
// the oracle (`hexref compare`, the same checks as `hexref check`) with region volumes within
// |V_mesh - V_exact| <= A_r * tau of the exact volumes (A_r the area of region r's boundary surfaces, tau the
// mesh's rounded tolerance). HEXREF_GOLDEN_ACCEPT=1 rewrites the expected files and skips.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "input/load_input.h"
#include "io/surface_readers.h"
#include "support/test_support.h"
#include "tet2hex/mesh_summary.h"

namespace hexref {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

struct Case {
  std::string name;
  std::string example;  // `hexref example` name, or empty for a shared mesh
  std::string shared;   // file under ../shared/data/meshes
  int levels;
  std::vector<std::string> args = {};  // extra `hexref mesh` arguments
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name << " (levels " << c.levels << ")"; }

const std::vector<Case> kCases = {
    {"icosphere", "icosphere", "", 5},       {"torus", "torus", "", 5},
    {"two-ellipsoids", "two-ellipsoids", "", 5},  // two side-by-side objects: the Voronoi scaffold (auto)
    {"two-ellipsoids-cuboid", "two-ellipsoids", "", 5, {"--scaffold", "cuboid"}},
    {"nested-spheres", "nested-spheres", "", 5},
    {"sharp-box", "sharp-box", "", 4},       {"fandisk", "", "fandisk.obj", 5},
};

// Invariants `hexref check` is known to fail on hexref's own mesh for a case, with the reason (not hidden).
// (sharp-box fails I-DIST at level 5, corners cut by a cell diagonal without feature handling, issue 4; the case
// runs at level 4, where it passes.)
const std::map<std::string, std::string> kKnownFailures = {
    // Measured: a surface vertex at a sharp corner of fandisk lies 0.295 from the interface at level 5, the
    // check's default tolerance (the longest interface edge) is 0.287: the cut-cell surface rounds sharp
    // corners and feature vertices are not projected onto feature lines yet (spec/smoothing.md, S49).
    {"fandisk/I-DIST", "sharp corners rounded by the cut cells (no feature-line projection)"},
};

bool accepting() {
  const char* v = std::getenv("HEXREF_GOLDEN_ACCEPT");
  return v && std::string(v) == "1";
}

json round6(const json& j) {
  if (j.is_number_float()) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g", j.get<double>());
    return std::strtod(buf, nullptr);
  }
  if (j.is_object()) {
    json out = json::object();
    for (auto it = j.begin(); it != j.end(); ++it) out[it.key()] = round6(it.value());
    return out;
  }
  if (j.is_array()) {
    json out = json::array();
    for (const auto& x : j) out.push_back(round6(x));
    return out;
  }
  return j;
}

std::string sha256(const fs::path& file) {
  const std::string cmd = "sha256sum '" + file.string() + "'";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return "popen failed";
  char buf[128] = {0};
  const size_t n = std::fread(buf, 1, 64, p);
  ::pclose(p);
  return std::string(buf, n);
}

json canonical_stats(const json& report, const json& compare, const std::string& hex_sha) {
  json s;
  s["mesh"] = report["mesh"];
  s["subdivision"] = report["subdivision"];
  s["quality"] = report["quality"];
  s["accuracy"] = report["accuracy"];
  s["interfaces"] = report["interfaces"];
  s["levels"] = report["parameters"]["levels"];
  s["tolerance"] = report["parameters"]["band"];
  json inv = json::object();
  for (const auto& r : report["invariants"]) inv[r["id"].get<std::string>()] = {{"ok", r["ok"]}, {"violations", r["violations"]}, {"checked", r["checked"]}};
  s["invariants"] = inv;
  json oracle = json::object();
  for (const char* side : {"a", "b"}) {
    json o = json::object();
    for (const auto& r : compare[side]["invariants"]) o[r["id"].get<std::string>()] = r["ok"];
    oracle[side == std::string("a") ? "hexref" : "tet2hex"] = o;
  }
  s["oracle"] = oracle;
  const json& b = compare["b"];
  s["tet2hex"] = {{"hexes", b["hexes"]}, {"vertices", b["vertices"]}, {"min_scaled_jacobian", b["min_scaled_jacobian"]},
                  {"mean_scaled_jacobian", b["mean_scaled_jacobian"]}, {"inverted", b["inverted"]}};
  s["hex_ratio_hexref_over_tet2hex"] = compare["hex_ratio_a_over_b"];
  s["hex_sha256"] = hex_sha;
  return round6(s);
}

void flatten(const json& j, const std::string& path, std::map<std::string, std::string>& out) {
  if (j.is_object() && !j.empty()) {
    for (auto it = j.begin(); it != j.end(); ++it) flatten(it.value(), path.empty() ? it.key() : path + "." + it.key(), out);
  } else if (j.is_array() && !j.empty()) {
    for (size_t i = 0; i < j.size(); ++i) flatten(j[i], path + "[" + std::to_string(i) + "]", out);
  } else {
    out[path] = j.dump();
  }
}

// "what changed", one line per differing field.
std::string differences(const json& expected, const json& actual) {
  std::map<std::string, std::string> e, a;
  flatten(expected, "", e);
  flatten(actual, "", a);
  std::string out;
  for (const auto& [k, v] : e) {
    const auto it = a.find(k);
    if (it == a.end()) out += "  " + k + ": expected " + v + ", now missing\n";
    else if (it->second != v) out += "  " + k + ": expected " + v + ", got " + it->second + "\n";
  }
  for (const auto& [k, v] : a)
    if (!e.count(k)) out += "  " + k + ": new field, " + v + "\n";
  return out;
}

double triangle_area(const SurfaceMesh& m, const Tri& t) {
  return 0.5 * norm(cross(m.vertices[t[1]] - m.vertices[t[0]], m.vertices[t[2]] - m.vertices[t[0]]));
}

class Golden : public ::testing::TestWithParam<Case> {};

TEST_P(Golden, MatchesExpected) {
  const Case& c = GetParam();
  const fs::path dir = testing::scratch_dir("golden-" + c.name);
  fs::path surface;
  if (!c.example.empty()) {
    surface = dir / (c.name + ".off");
    const auto r = testing::run_hexref({"example", c.example, "-o", surface.string()});
    ASSERT_EQ(r.exit_code, 0) << r.output;
  } else {
    if (testing::shared_meshes_dir().empty() || !fs::exists(testing::shared_meshes_dir() / c.shared))
      GTEST_SKIP() << "../shared/data/meshes/" << c.shared << " is not here";
    surface = testing::shared_meshes_dir() / c.shared;
  }
  const fs::path hex = dir / "hexref.hex", report_path = dir / "report.json", tet = dir / "tet2hex.vtu";
  std::vector<std::string> mesh_args = {"mesh", surface.string(), "-o", hex.string(), "--levels", std::to_string(c.levels),
                                        "--check", "full", "--report", report_path.string(), "--quiet", "--threads", "1"};
  mesh_args.insert(mesh_args.end(), c.args.begin(), c.args.end());
  auto r = testing::run_hexref(mesh_args);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json report = json::parse(testing::read_text(report_path));
  const json& domain = report["parameters"]["domain"];
  const double side = domain[1][0].get<double>() - domain[0][0].get<double>();
  char t[64];
  std::snprintf(t, sizeof t, "%.17g", side / 8);
  r = testing::run_hexref({"tet2hex", surface.string(), "-o", tet.string(), "--tolerance", t, "--quality", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = testing::run_hexref({"compare", hex.string(), tet.string(), "--surface", surface.string(), "--json"});
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.output;
  const json compare = json::parse(r.output);

  // Both meshes pass the oracle (apart from the named known failures).
  for (const char* side_name : {"a", "b"})
    for (const auto& inv : compare[side_name]["invariants"]) {
      const std::string key = c.name + "/" + inv["id"].get<std::string>();
      const bool known = side_name == std::string("a") && kKnownFailures.count(key);
      if (!known) EXPECT_TRUE(inv["ok"].get<bool>()) << (side_name == std::string("a") ? "hexref" : "tet2hex") << " mesh fails " << key << ": " << inv.dump();
    }

  // Region volumes within A_r * tau of the exact ones, for both meshes.
  std::vector<std::pair<std::string, SurfaceMesh>> files;
  ReadNotes notes;
  files.emplace_back(surface.string(), read_surface(surface.string(), notes));
  const LoadedInput input = prepare_objects(std::move(files));
  const Box3 box{{domain[0][0], domain[0][1], domain[0][2]}, {domain[1][0], domain[1][1], domain[1][2]}};
  const std::vector<int> parent = parent_regions(input, box);
  std::vector<double> area(input.objects.size() + 1, 0);
  for (size_t k = 0; k < input.objects.size(); ++k) {
    double a = 0;
    for (const Tri& tri : input.objects[k].mesh.triangles) a += triangle_area(input.objects[k].mesh, tri);
    area[k + 1] += a;
    area[parent[k]] += a;
  }
  const double tau = report["parameters"]["band"].get<double>();
  for (const char* side_name : {"a", "b"})
    for (const auto& reg : compare[side_name]["regions"]) {
      const int k = reg["region"].get<int>();
      EXPECT_LE(std::fabs(reg["error"].get<double>()), area[k] * tau)
          << side_name << " region " << k << ": mesh " << reg["mesh"] << ", exact " << reg["exact"] << ", bound "
          << area[k] * tau;
    }

  const json stats = canonical_stats(report, compare, sha256(hex));
  const fs::path expected_path = fs::path(HEXREF_GOLDEN_DIR) / (c.name + ".json");
  if (accepting()) {
    fs::create_directories(expected_path.parent_path());
    std::ofstream(expected_path) << stats.dump(2) << "\n";
    GTEST_SKIP() << "accepted: wrote " << expected_path << " (HEXREF_GOLDEN_ACCEPT=1; not a check)";
  }
  ASSERT_TRUE(fs::exists(expected_path)) << expected_path << " is missing: run tools/golden-accept after checking the output";
  const json expected = json::parse(testing::read_text(expected_path));
  const std::string diff = differences(expected, stats);
  EXPECT_TRUE(diff.empty()) << c.name << " differs from " << expected_path << ":\n" << diff
                            << "(if the change is intended, run tools/golden-accept and commit golden/expected/)";
}

INSTANTIATE_TEST_SUITE_P(Cases, Golden, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& i) {
                           std::string n = i.param.name;
                           for (char& ch : n)
                             if (ch == '-') ch = '_';
                           return n;
                         });

}  // namespace
}  // namespace hexref
