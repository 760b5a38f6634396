// The TetGen baseline (S89): the 4-hex split of a tet, the whole tet2hex mesh passing the oracle, TetGen
// failures becoming named errors, and the tet2hex / compare commands.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "examples/generators.h"
#include "input/domain.h"
#include "input/load_input.h"
#include "invariants/check_mesh.h"
#include "io/hex_mesh_io.h"
#include "io/surface_writers.h"
#include "quality/hex_volume.h"
#include "support/test_support.h"
#include "tet2hex/mesh_summary.h"
#include "tet2hex/tet2hex.h"

namespace hexref {
namespace {

bool all_ok(const CheckMeshResult& r, std::string& failed) {
  for (const auto& i : r.invariants)
    if (!i.ok()) failed += i.id + (i.examples.empty() ? "" : ": " + i.examples[0].detail) + "\n";
  return r.ok();
}

// A lone tet is not a box: only the element-local invariants apply (not I-CONF / I-VOL against the bounding box).
bool element_checks_ok(const HexMesh& h, std::string& failed) {
  bool ok = true;
  for (const auto& i : check_mesh(h, nullptr, {}).invariants)
    if (i.id != "I-CONF" && i.id != "I-VOL" && !i.ok()) {
      ok = false;
      failed += i.id + "\n";
    }
  return ok;
}

TEST(Tet2Hex, OneTetGivesFourPositiveHexesSharingItsDerivedPoints) {
  TetMesh t;
  t.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  t.tets = {{0, 1, 2, 3}};
  t.region = {0};
  const HexMesh h = tets_to_hexes(t);
  EXPECT_EQ(h.hexes.size(), 4u);
  EXPECT_EQ(h.vertices.size(), 4u + 6 + 4 + 1);  // corners, edge midpoints, face centroids, centroid
  std::string failed;
  EXPECT_TRUE(element_checks_ok(h, failed)) << failed;
  double volume = 0;
  for (const Hex& x : h.hexes) volume += hex_volume(h.vertices, x);
  EXPECT_NEAR(volume, t.tets.size() == 1 ? 1.0 / 6 : 1.0 / 6 + 2.0 / 6, 1e-15);
}

TEST(Tet2Hex, TwoTetsShareTheirFacePoints) {
  TetMesh t;
  t.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  t.tets = {{0, 1, 2, 3}, {1, 2, 3, 4}};
  t.region = {0, 0};
  // (1,2,3,4): det[p2-p1, p3-p1, p4-p1] = det[(-1,1,0),(-1,0,1),(0,1,1)] = 2 > 0: positive as required.
  const HexMesh h = tets_to_hexes(t);
  EXPECT_EQ(h.hexes.size(), 8u);
  // 5 corners, 9 edges, 7 faces, 2 centroids: the shared face (1,2,3) and its 3 edges are created once.
  EXPECT_EQ(h.vertices.size(), 5u + 9 + 7 + 2);
  std::string failed;
  EXPECT_TRUE(element_checks_ok(h, failed)) << failed;
  double volume = 0;
  for (const Hex& x : h.hexes) volume += hex_volume(h.vertices, x);
  EXPECT_NEAR(volume, t.tets.size() == 1 ? 1.0 / 6 : 1.0 / 6 + 2.0 / 6, 1e-15);
}

LoadedInput nested_input() {
  const SurfaceMesh outer = examples::icosphere({0.01, 0.02, 0.03}, 1.0, 1);
  const SurfaceMesh inner = examples::torus({0.0, 0.01, 0.0}, 0.5, 0.2, 8, 5);
  std::vector<std::pair<std::string, SurfaceMesh>> files;
  files.emplace_back("outer.off", outer);
  files.emplace_back("inner.off", inner);
  return prepare_objects(std::move(files));
}

TEST(Tet2Hex, NestedObjectsMeshPassesEveryInvariantWithExactVolumes) {
  const LoadedInput in = nested_input();
  std::vector<int> nesting;
  for (const auto& i : in.info) nesting.push_back(i.orientation.nesting_depth);
  const Box3 domain = cube_around(domain_from_margin(in.objects, 0.1));
  TetgenOptions o;
  o.max_volume = regular_tet_volume(domain.longest_side() / 8);
  const TetMesh tets = tetrahedralize_domain(in.objects, nesting, domain, o);
  for (size_t r = 0; r < 3; ++r)
    EXPECT_NE(std::count(tets.region.begin(), tets.region.end(), int32_t(r)), 0) << "region " << r;
  const HexMesh h = tets_to_hexes(tets);
  const MeshSummary s = summarize_mesh(h, &in);
  std::string failed;
  EXPECT_TRUE(all_ok(s.check, failed)) << failed;
  EXPECT_EQ(s.hanging, 0u);
  EXPECT_EQ(s.jacobians.inverted, 0);
  ASSERT_EQ(s.regions.size(), 3u);
  for (const auto& r : s.regions) EXPECT_NEAR(r.mesh, r.exact, 1e-9 * std::fabs(r.exact)) << "region " << r.region;
}

TEST(Tet2Hex, RegionPointsLieInTheirRegions) {
  const LoadedInput in = nested_input();
  std::vector<int> nesting;
  for (const auto& i : in.info) nesting.push_back(i.orientation.nesting_depth);
  const Box3 domain = cube_around(domain_from_margin(in.objects, 0.1));
  const auto pts = region_points(in.objects, nesting, domain);
  ASSERT_EQ(pts.size(), 3u);
  EXPECT_GT(norm(pts[0]), 1.0);   // exterior: outside the sphere
  EXPECT_LT(norm(pts[1]), 1.0);   // inside the sphere ...
  EXPECT_GT(std::fabs(std::hypot(pts[1].x, pts[1].y - 0.01) - 0.5), 0.19);  // ... but not in the torus tube
}

TEST(Tet2Hex, SwitchesAlwaysCarryPlcIndexingRegionsAndQuiet) {
  TetgenOptions o;
  o.max_volume = 1.5e-7;
  const std::string s = tetgen_switches(o);
  EXPECT_EQ(s.rfind("pq1.414a0.00000015", 0), 0u) << s;
  for (char c : std::string("pzAQ")) EXPECT_NE(s.find(c), std::string::npos) << s;
  o.switches = "pq1.2";
  EXPECT_EQ(tetgen_switches(o), "pq1.2zAQ");
}

TEST(Tet2Hex, TetgenFailureIsANamedErrorNotACrash) {
  // Two overlapping boxes handed to TetGen without validation: TetGen's error (or death) is caught.
  std::vector<std::pair<std::string, SurfaceMesh>> a, b;
  a.emplace_back("a.off", examples::box({0, 0, 0}, {1, 1, 1}, 1));
  b.emplace_back("b.off", examples::box({0.5, 0.3, 0.2}, {1.5, 1.4, 1.3}, 1));
  std::vector<SurfaceObject> objects = prepare_objects(std::move(a)).objects;
  objects.push_back(prepare_objects(std::move(b)).objects[0]);
  const Box3 domain{{-1, -1, -1}, {3, 3, 3}};
  try {
    tetrahedralize_domain(objects, {0, 0}, domain, {});
    ADD_FAILURE() << "TetGen accepted intersecting facets";
  } catch (const Error& e) {
    // TetGen's error code 3 reaches us through the terminatetetgen override (child exit status), not a crash.
    EXPECT_EQ(e.kind(), ErrorKind::TetgenFailed) << e.what();
    EXPECT_EQ(e.exit_code(), 2);
    EXPECT_NE(std::string(e.what()).find("self-intersecting facets"), std::string::npos) << e.what();
  }
}

TEST(Tet2HexCli, WritesAMeshTheOracleAcceptsAndCompareReadsBoth) {
  const auto dir = testing::scratch_dir("tet2hex");
  const auto surface = (dir / "sphere.off").string();
  write_surface(surface, examples::icosphere({0.013, 0.021, 0.007}, 1.0, 2));
  const auto tet = (dir / "tet.vtu").string(), hex = (dir / "hex.hex").string();
  auto r = testing::run_hexref({"tet2hex", surface, "-o", tet, "--tolerance", "0.5"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = testing::run_hexref({"check", tet, "--surface", surface});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  r = testing::run_hexref({"mesh", surface, "-o", hex, "--levels", "4", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = testing::run_hexref({"compare", hex, tet, "--surface", surface, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["b"]["hanging_nodes"], 0);
  EXPECT_EQ(j["a"]["regions"].size(), 2u);
  EXPECT_LT(std::fabs(j["b"]["regions"][1]["error"].get<double>()), 1e-9);
  r = testing::run_hexref({"compare", hex, tet, "--surface", surface});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("region 1 exact"), std::string::npos) << r.output;
}

TEST(Tet2HexCli, BadOptionsAreRefusedBeforeAnyWork) {
  const auto dir = testing::scratch_dir("tet2hex-bad");
  const auto surface = (dir / "s.off").string();
  write_surface(surface, examples::icosphere({}, 1.0, 1));
  const auto out = dir / "o.vtu";
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{"--tolerance", "0.1", "--max-volume", "0.1"}, {"--tolerance", "-1"},
        {"--switches", "-pq"}, {"--quality", "0.5"}}) {
    std::vector<std::string> args = {"tet2hex", surface, "-o", out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = testing::run_hexref(args);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("bad-option"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
  const auto r = testing::run_hexref({"compare", out.string()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

}  // namespace
}  // namespace hexref
