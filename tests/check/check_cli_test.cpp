// `hexref check` (the oracle) passes hexref's own output and rejects deliberately corrupted meshes with the
// right invariant and exit code 1; unreadable input is exit 2.
#include <gtest/gtest.h>

#include <sstream>

#include <nlohmann/json.hpp>

#include "examples/generators.h"
#include "io/hex_mesh_io.h"
#include "io/surface_writers.h"
#include "support/test_support.h"

namespace hexref {
namespace {

using testing::run_hexref;
using testing::scratch_dir;

struct Fixture {
  std::filesystem::path dir, surface, mesh;
};

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture x;
    x.dir = scratch_dir("check");
    x.surface = x.dir / "sphere.off";
    x.mesh = x.dir / "sphere.hex";
    write_surface(x.surface.string(), examples::icosphere({0.013, 0.021, 0.007}, 1.0, 3));
    const auto r = run_hexref({"mesh", x.surface.string(), "-o", x.mesh.string(), "--levels", "5", "--quiet"});
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return x;
  }();
  return f;
}

// Writes a corrupted copy and returns the check's output; expects exit code 1 and the invariant named.
void expect_caught(const std::string& name, HexMesh mesh, const std::string& invariant) {
  const auto path = fixture().dir / (name + ".vtu");
  write_hex_mesh(path.string(), mesh);
  const auto r = run_hexref({"check", path.string(), "--surface", fixture().surface.string()});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  bool named = false;
  std::istringstream lines(r.output);
  for (std::string line; std::getline(lines, line);)
    named |= line.rfind(invariant + " ", 0) == 0 && line.find("FAILED") != std::string::npos;
  EXPECT_TRUE(named) << name << " should fail " << invariant << ":\n" << r.output;
}

TEST(CheckCli, PassesHexrefOutputInEveryFormat) {
  const HexMesh mesh = read_hex_mesh(fixture().mesh.string());
  for (const std::string ext : {".hex", ".vtu", ".vtk", ".msh", ".inp", ".mesh"}) {
    const auto path = fixture().dir / ("copy" + ext);
    write_hex_mesh(path.string(), mesh);
    const auto r = run_hexref({"check", path.string(), "--surface", fixture().surface.string(), "--json"});
    EXPECT_EQ(r.exit_code, 0) << ext << "\n" << r.output;
  }
}

TEST(CheckCli, CatchesFlippedNodeOrder) {
  HexMesh m = read_hex_mesh(fixture().mesh.string());
  std::swap(m.hexes[10][1], m.hexes[10][3]);
  expect_caught("flipped", m, "I-JAC");
}

TEST(CheckCli, CatchesDuplicatedVertex) {
  HexMesh m = read_hex_mesh(fixture().mesh.string());
  m.vertices.push_back(m.vertices[m.hexes[0][6]]);
  m.hexes[0][6] = static_cast<uint32_t>(m.vertices.size() - 1);
  expect_caught("duplicate", m, "I-DUP");
}

TEST(CheckCli, CatchesRemovedHex) {
  HexMesh m = read_hex_mesh(fixture().mesh.string());
  const size_t e = m.hexes.size() / 3;
  m.hexes.erase(m.hexes.begin() + e);
  m.region.erase(m.region.begin() + e);
  m.level.erase(m.level.begin() + e);
  expect_caught("removed", m, "I-CONF");
}

TEST(CheckCli, CatchesVertexPushedAcrossItsNeighbours) {
  HexMesh m = read_hex_mesh(fixture().mesh.string());
  const Hex h = m.hexes[50];
  m.vertices[h[0]] = m.vertices[h[6]] + (m.vertices[h[6]] - m.vertices[h[0]]);
  expect_caught("pushed", m, "I-JAC");
}

TEST(CheckCli, CatchesWrongRegionTag) {
  HexMesh m = read_hex_mesh(fixture().mesh.string());
  size_t e = 0;
  while (m.region[e] != 0 || m.vertices[m.hexes[e][0]].x > -1.0) ++e;  // an exterior hex far from the sphere
  m.region[e] = 1;
  expect_caught("region", m, "I-SIDE");
}

TEST(CheckCli, CatchesVertexMovedFarFromTheSurface) {
  HexMesh m = read_hex_mesh(fixture().mesh.string());
  // Move every vertex of the interface outwards by scaling: the mesh stays valid but leaves the surface.
  for (Vec3& p : m.vertices) p = 1.3 * p;
  expect_caught("far", m, "I-DIST");
}

// I-DIST is one-sided: a surface spike the interface's chords cut off may lie up to 2T (--surface-tolerance) from
// the interfaces, while interface vertices must lie within T of the surface.
TEST(CheckCli, SurfaceToInterfaceBoundIsTwiceTheToleranceUnlessGiven) {
  const auto json_of = [](const testing::CommandResult& r) {
    const size_t brace = r.output.find('{');
    return nlohmann::json::parse(r.output.substr(brace == std::string::npos ? 0 : brace));
  };
  const auto base = run_hexref({"check", fixture().mesh.string(), "--surface", fixture().surface.string(), "--json"});
  ASSERT_EQ(base.exit_code, 0) << base.output;
  const double t = json_of(base)["distances"]["tolerance"].get<double>();
  SurfaceMesh spiked = examples::icosphere({0.013, 0.021, 0.007}, 1.0, 3);
  size_t tip = 0;
  for (size_t i = 0; i < spiked.vertices.size(); ++i)
    if (spiked.vertices[i].x > spiked.vertices[tip].x) tip = i;
  spiked.vertices[tip].x += 1.6 * t;
  const auto surface = fixture().dir / "spiked.off";
  write_surface(surface.string(), spiked);
  const auto lenient = run_hexref({"check", fixture().mesh.string(), "--surface", surface.string(), "--json"});
  const nlohmann::json d = json_of(lenient)["distances"];
  ASSERT_GT(d["max_distance_surface_to_mesh"].get<double>(), t) << lenient.output;
  ASSERT_LT(d["max_distance_surface_to_mesh"].get<double>(), 2 * t) << lenient.output;
  EXPECT_LE(d["max_distance_mesh_to_surface"].get<double>(), t) << lenient.output;
  EXPECT_EQ(lenient.exit_code, 0) << lenient.output;
  const auto strict = run_hexref({"check", fixture().mesh.string(), "--surface", surface.string(),
                                  "--surface-tolerance", std::to_string(t)});
  EXPECT_EQ(strict.exit_code, 1) << strict.output;
  EXPECT_NE(strict.output.find("I-DIST   FAILED"), std::string::npos) << strict.output;
}

TEST(CheckCli, UnreadableInputIsExitTwo) {
  const auto path = fixture().dir / "garbage.vtu";
  testing::write_text(path, "<VTKFile nonsense");
  EXPECT_EQ(run_hexref({"check", path.string()}).exit_code, 2);
  EXPECT_EQ(run_hexref({"check", (fixture().dir / "missing.vtu").string()}).exit_code, 2);
  EXPECT_EQ(run_hexref({"check"}).exit_code, 2);
}

}  // namespace
}  // namespace hexref
