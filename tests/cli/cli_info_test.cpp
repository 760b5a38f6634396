// `hexref info` on the bundled examples (checked against an independent count in the test), on the shared
// public meshes (checked against the table of shared/data/meshes/README.md) and on repaired input.
#include <map>
#include <numeric>
#include <random>

#include "cli/cli_support.h"
#include "examples/generators.h"

namespace hexref::testing {
namespace {

namespace fs = std::filesystem;

struct Component {
  int64_t triangles = 0;
  long double volume = 0;  // sum of det(a, b, c) / 6, in the file's orientation
};

// Components by shared vertices, in order of their first triangle (the order `info` lists objects in).
std::vector<Component> components(const SurfaceMesh& m) {
  std::vector<uint32_t> parent(m.vertices.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const Tri& t : m.triangles) parent[find(t[1])] = parent[find(t[2])] = find(t[0]);
  std::map<uint32_t, size_t> index;
  std::vector<Component> out;
  for (const Tri& t : m.triangles) {
    const uint32_t root = find(t[0]);
    auto [it, fresh] = index.emplace(root, out.size());
    if (fresh) out.emplace_back();
    const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    const long double det = (long double)a.x * ((long double)b.y * c.z - (long double)b.z * c.y) -
                            (long double)a.y * ((long double)b.x * c.z - (long double)b.z * c.x) +
                            (long double)a.z * ((long double)b.x * c.y - (long double)b.y * c.x);
    out[it->second].triangles += 1;
    out[it->second].volume += det / 6;
  }
  return out;
}

TEST(CliInfo, BundledExamples) {
  const fs::path dir = scratch_dir("info-examples");
  for (const std::string& name : examples::example_names()) {
    SCOPED_TRACE(name);
    const fs::path file = dir / (name + ".off");
    const CommandResult w = run_hexref({"example", name, "-o", file.string()});
    ASSERT_EQ(w.exit_code, 0) << w.output;
    const std::vector<Component> expected = components(examples::example(name));

    const nlohmann::json j = run_json({"info", file.string(), "--json"});
    ASSERT_TRUE(j.contains("objects"));
    const auto& objects = j["objects"];
    ASSERT_EQ(objects.size(), expected.size());
    const size_t expected_objects = (name == "two-ellipsoids" || name == "nested-spheres") ? 2 : 1;
    EXPECT_EQ(objects.size(), expected_objects);
    for (size_t k = 0; k < objects.size(); ++k) {
      const auto& o = objects[k];
      EXPECT_EQ(o["triangles"].get<int64_t>(), expected[k].triangles);
      EXPECT_EQ(o["genus"].get<int64_t>(), name == "torus" ? 1 : 0);
      EXPECT_EQ(o["nesting_depth"].get<int>(), (name == "nested-spheres" && k == 1) ? 1 : 0);
      // The generators write outward surfaces: nothing to repair.
      EXPECT_EQ(o["repairs"]["triangles_flipped_for_consistency"].get<int64_t>(), 0);
      EXPECT_FALSE(o["repairs"]["flipped_outward"].get<bool>());
      ASSERT_GT(expected[k].volume, 0);
      const long double exact = rational_to_ld(o["volume_exact"].get<std::string>());
      EXPECT_NEAR((double)(exact / expected[k].volume), 1.0, 1e-12) << o["volume_exact"];
      EXPECT_NEAR(o["volume"].get<double>() / (double)exact, 1.0, 1e-15);
    }
    // The text form states the same object count and triangle counts.
    const CommandResult text = run_hexref({"info", file.string()});
    EXPECT_EQ(text.exit_code, 0) << text.output;
    EXPECT_NE(text.output.find("valid: " + std::to_string(expected.size()) + " objects"), std::string::npos) << text.output;
    for (const Component& c : expected)
      EXPECT_NE(text.output.find(std::to_string(c.triangles) + " triangles"), std::string::npos) << text.output;
  }
}

// shared/data/meshes/README.md, "Summary": triangles, genus per component; orientation "INWARD" for openmeeg.
struct SharedMesh {
  std::string file;
  int64_t triangles;  // total; -1: only "> 0" is documented
  std::vector<int> genus;
  bool inward;
};

const std::vector<SharedMesh> kShared = {
    {"fandisk.obj", 12946, {0}, false},        {"rocker-arm.obj", 20088, {1}, false},
    {"joint.off", 41808, {2}, false},          {"bracket-3.stl", 14538, {2}, false},
    {"fertility.off", 9000, {4}, false},       {"torus.obj", 4608, {1}, false},
    {"spot.obj", 5856, {0}, false},            {"armadillo.obj", 29170, {0}, false},
    {"springer.obj", 19368, {0}, false},       {"decimated-max.obj", 10540, {0}, false},
    {"skull_low_resolution.obj", 10312, {2}, false}, {"openmeeg_head3.off", 4982, {0, 0, 0}, true},
    {"openmeeg_scalp.off", 1736, {0}, true},   {"openmeeg_skull.off", 1680, {0}, true},
    {"openmeeg_brain.off", 1566, {0}, true},   {"fuze.ply", -1, {}, false},
};

TEST(CliInfo, SharedMeshesMatchTheirReadme) {
  const fs::path dir = shared_meshes_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/data/meshes is absent";
  std::set<std::string> seen;
  for (const SharedMesh& s : kShared) {
    SCOPED_TRACE(s.file);
    if (!fs::exists(dir / s.file)) {
      ADD_FAILURE() << "listed in the README but missing";
      continue;
    }
    seen.insert(s.file);
    const nlohmann::json j = run_json({"info", (dir / s.file).string(), "--json"});
    if (!j.contains("objects")) continue;
    const auto& objects = j["objects"];
    int64_t triangles = 0;
    std::vector<int> depths;
    for (const auto& o : objects) {
      triangles += o["triangles"].get<int64_t>();
      depths.push_back(o["nesting_depth"].get<int>());
      // The README: consistent orientation everywhere; inward files are flipped whole, and reported.
      EXPECT_EQ(o["repairs"]["triangles_flipped_for_consistency"].get<int64_t>(), 0);
      EXPECT_EQ(o["repairs"]["flipped_outward"].get<bool>(), s.inward);
      EXPECT_GT(o["volume"].get<double>(), 0);
    }
    if (s.triangles < 0) {
      EXPECT_GT(triangles, 0);
      continue;
    }
    EXPECT_EQ(triangles, s.triangles);
    ASSERT_EQ(objects.size(), s.genus.size());
    for (size_t k = 0; k < s.genus.size(); ++k) EXPECT_EQ(objects[k]["genus"].get<int>(), s.genus[k]) << k;
    if (s.genus.size() == 3) {  // head3: scalp > skull > brain, nested
      std::sort(depths.begin(), depths.end());
      EXPECT_EQ(depths, (std::vector<int>{0, 1, 2}));
    }
  }
  // A surface added to the folder later should be added to this table too.
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n != "README.md" && e.is_regular_file()) EXPECT_TRUE(seen.count(n)) << n << " is not in the test's table";
  }
}

TEST(CliInfo, RepairsAreReportedAndMeshingSucceeds) {
  const fs::path dir = scratch_dir("info-repair");
  // A torus with a random 30% of its triangles flipped (never the first: orientation is seeded there, so the
  // count of repairs is exactly the count of flips), and an inside-out torus in a second file.
  SurfaceMesh scrambled = examples::torus({0.013, 0.021, 0.007}, 1.0, 0.37, 24, 12);
  std::mt19937 rng(12345);
  std::bernoulli_distribution coin(0.3);
  int64_t flipped = 0;
  for (size_t i = 1; i < scrambled.triangles.size(); ++i)
    if (coin(rng)) std::swap(scrambled.triangles[i][1], scrambled.triangles[i][2]), ++flipped;
  ASSERT_GT(flipped, 0);
  const SurfaceMesh inside_out = examples::flipped(examples::torus({3.011, 0.017, -0.009}, 1.0, 0.37, 24, 12));
  const fs::path a = dir / "scrambled.off", b = dir / "inside-out.ply";
  write_surface(a.string(), scrambled);
  write_surface(b.string(), inside_out);

  const nlohmann::json j = run_json({"info", a.string(), b.string(), "--json"});
  ASSERT_EQ(j["objects"].size(), 2u);
  const auto& r0 = j["objects"][0]["repairs"];
  const auto& r1 = j["objects"][1]["repairs"];
  EXPECT_EQ(r0["triangles_flipped_for_consistency"].get<int64_t>(), flipped);
  EXPECT_FALSE(r0["flipped_outward"].get<bool>());
  EXPECT_EQ(r1["triangles_flipped_for_consistency"].get<int64_t>(), 0);
  EXPECT_TRUE(r1["flipped_outward"].get<bool>());
  for (const auto& o : j["objects"]) {
    EXPECT_EQ(o["genus"].get<int>(), 1);
    EXPECT_GT(o["volume"].get<double>(), 0);
  }
  // The text form says so too.
  const CommandResult text = run_hexref({"info", a.string(), b.string()});
  EXPECT_NE(text.output.find(std::to_string(flipped) + " triangles flipped for consistency"), std::string::npos)
      << text.output;
  EXPECT_NE(text.output.find("whole object flipped outward"), std::string::npos) << text.output;

  // Repaired input meshes like any other; the report carries the repairs.
  const fs::path out = dir / "two.vtu", report = dir / "two.json";
  const CommandResult m = run_hexref({"mesh", a.string(), b.string(), "-o", out.string(), "--levels", "5",
                                      "--report", report.string(), "--quiet"});
  EXPECT_EQ(m.exit_code, 0) << m.output;
  EXPECT_TRUE(fs::exists(out));
  const nlohmann::json rep = nlohmann::json::parse(read_text(report));
  EXPECT_EQ(rep["input"]["objects"][0]["repairs"], r0);
  EXPECT_EQ(rep["input"]["objects"][1]["repairs"], r1);
  EXPECT_EQ(rep["mesh"]["regions"].size(), 3u);
}

}  // namespace
}  // namespace hexref::testing
