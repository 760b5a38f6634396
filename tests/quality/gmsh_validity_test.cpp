// The hex certificate against a peer: Gmsh 4.8's Plugin(AnalyseMeshQuality) (Bezier bounds of the Jacobian per
// element, minJ/maxJ) on the same meshes. The hexes each calls invalid must agree; Gmsh decides in floating point
// with its own tolerances, so a hex whose Gmsh bound lies within 1e-9 of 0 is not counted against either
// (spec/invariants.md). Skipped when gmsh is not installed (Debian package gmsh).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "examples/generators.h"
#include "exact/hex_validity.h"
#include "io/hex_mesh_io.h"
#include "io/surface_writers.h"
#include "quality/jacobian.h"
#include "support/test_support.h"

namespace hexref {
namespace {

namespace fs = std::filesystem;

bool have_gmsh() { return std::system("command -v gmsh > /dev/null 2>&1") == 0; }

Vec3 centroid(const std::array<Vec3, 8>& x) {
  Vec3 c;
  for (const Vec3& p : x) c += p;
  return 0.125 * c;
}

// Hexes are matched by their centroid (Gmsh may reorder elements and prints rounded coordinates): binned at a
// millionth of the mesh's extent, the nearest centroid in the 27 bins around.
using Key = std::array<long long, 3>;
struct Ratios {
  double unit = 1;
  std::map<Key, std::vector<std::pair<Vec3, double>>> bins;
  Key key(const Vec3& c) const { return {std::llround(c.x / unit), std::llround(c.y / unit), std::llround(c.z / unit)}; }
  const double* find(const Vec3& c) const {
    const Key k = key(c);
    const double* best = nullptr;
    double best_distance = 2 * unit;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = bins.find({k[0] + dx, k[1] + dy, k[2] + dz});
          if (it == bins.end()) continue;
          for (const auto& [p, value] : it->second)
            if (norm(p - c) < best_distance) best_distance = norm(p - c), best = &value;
        }
    return best;
  }
};

// Gmsh's minJ/maxJ per hex, keyed by centroid.
Ratios gmsh_ratios(const fs::path& mesh, double unit) {
  const fs::path dir = mesh.parent_path(), pos = dir / (mesh.stem().string() + "-quality.pos");
  testing::write_text(dir / "quality.geo",
                      "Merge \"" + mesh.string() + "\";\n"
                      "Plugin(AnalyseMeshQuality).JacobianDeterminant = 1;\n"
                      "Plugin(AnalyseMeshQuality).IGEMeasure = 0;\nPlugin(AnalyseMeshQuality).ICNMeasure = 0;\n"
                      "Plugin(AnalyseMeshQuality).HidingThreshold = 99;\nPlugin(AnalyseMeshQuality).CreateView = 1;\n"
                      "Plugin(AnalyseMeshQuality).DimensionOfElements = 3;\nPlugin(AnalyseMeshQuality).Run;\n"
                      "Save View[PostProcessing.NbViews - 1] \"" + pos.string() + "\";\n");
  const std::string cmd = "gmsh -nopopup '" + (dir / "quality.geo").string() + "' -0 > '" + (dir / "quality.log").string() + "' 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << testing::read_text(dir / "quality.log");
  Ratios out;
  out.unit = unit;
  std::ifstream in(pos);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("SH(", 0) != 0) continue;
    std::array<Vec3, 8> x;
    double value = 0;
    const char* p = line.c_str() + 3;
    for (int i = 0; i < 24; ++i) {
      char* end;
      x[i / 3][i % 3] = std::strtod(p, &end);
      p = end + 1;  // ',' or ')'
    }
    value = std::strtod(p + 1, nullptr);  // after '{'
    out.bins[out.key(centroid(x))].push_back({centroid(x), value});
  }
  return out;
}

struct Agreement {
  int64_t hexes = 0, ours_invalid = 0, gmsh_invalid = 0, disagree = 0, unmatched = 0, near_zero = 0;
};

Agreement compare_with_gmsh(const fs::path& mesh_path) {
  const HexMesh mesh = read_hex_mesh(mesh_path.string());
  Box3 box{mesh.vertices[0], mesh.vertices[0]};
  for (const Vec3& p : mesh.vertices)
    for (int i = 0; i < 3; ++i) box.lo[i] = std::min(box.lo[i], p[i]), box.hi[i] = std::max(box.hi[i], p[i]);
  const double unit = std::max(box.longest_side(), 1e-300) * 1e-6;
  const Ratios gmsh = gmsh_ratios(mesh_path, unit);
  Agreement a;
  for (size_t e = 0; e < mesh.hexes.size(); ++e) {
    ++a.hexes;
    const std::array<Vec3, 8> x = hex_points(mesh, e);
    const bool ours = !exact::hex_certified_valid(x);
    a.ours_invalid += ours;
    const double* ratio = gmsh.find(centroid(x));
    if (!ratio) { ++a.unmatched; continue; }
    const bool theirs = !(*ratio > 0);
    a.gmsh_invalid += theirs;
    if (std::fabs(*ratio) < 1e-9) { ++a.near_zero; continue; }
    if (ours != theirs) ++a.disagree;
  }
  return a;
}

void expect_agreement(const Agreement& a, const std::string& what) {
  EXPECT_EQ(a.unmatched, 0) << what;
  EXPECT_EQ(a.disagree, 0) << what << ": " << a.ours_invalid << " invalid for hexref, " << a.gmsh_invalid << " for Gmsh";
  std::printf("%s: %lld hexes, %lld invalid (hexref), %lld (Gmsh), %lld near zero\n", what.c_str(), (long long)a.hexes,
              (long long)a.ours_invalid, (long long)a.gmsh_invalid, (long long)a.near_zero);
}

const std::array<Vec3, 8> kCounterexample = {{{-0.03, 0.35, -0.49}, {1.46, -0.45, 0.30}, {1.10, 0.67, 0.36},
                                              {0.16, 1.82, 0.10}, {0.08, 0.00, 0.97}, {1.44, 0.01, 0.98},
                                              {0.68, 1.24, 0.75}, {0.81, 0.83, 1.21}}};

TEST(GmshValidity, CounterexampleIsInvalidForBoth) {
  if (!have_gmsh()) GTEST_SKIP() << "gmsh is not installed";
  const fs::path dir = testing::scratch_dir("gmsh-validity-cex");
  HexMesh m;
  m.vertices.assign(kCounterexample.begin(), kCounterexample.end());
  m.hexes.push_back({0, 1, 2, 3, 4, 5, 6, 7});
  write_hex_mesh((dir / "cex.msh").string(), m);
  const Agreement a = compare_with_gmsh(dir / "cex.msh");
  expect_agreement(a, "counterexample");
  EXPECT_EQ(a.ours_invalid, 1);
  EXPECT_EQ(a.gmsh_invalid, 1);
}

// hexref's own mesh, the TetGen baseline, and the hexref mesh with hexes made invalid only inside (the far face
// of each of a few hexes twisted, corners kept positive; written as separate hexes beside the mesh).
TEST(GmshValidity, HexrefAndBaselineMeshesAgree) {
  if (!have_gmsh()) GTEST_SKIP() << "gmsh is not installed";
  const fs::path dir = testing::scratch_dir("gmsh-validity-torus");
  write_surface((dir / "torus.off").string(), examples::torus({0, 0, 0}, 1.0, 0.4, 48, 24));
  auto r = testing::run_hexref({"mesh", (dir / "torus.off").string(), "-o", (dir / "torus.msh").string(), "--levels", "4"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_agreement(compare_with_gmsh(dir / "torus.msh"), "hexref torus level 4");
  r = testing::run_hexref({"tet2hex", (dir / "torus.off").string(), "-o", (dir / "base.msh").string(), "--tolerance", "0.5"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_agreement(compare_with_gmsh(dir / "base.msh"), "tet2hex torus");

  HexMesh m = read_hex_mesh((dir / "torus.msh").string());
  m.hanging.clear();
  int twisted = 0;
  for (size_t e = 0; e < m.hexes.size() && twisted < 6; e += m.hexes.size() / 7) {
    std::array<Vec3, 8> x = hex_points(m, e);
    // Turn the far face about the hex's axis until the inside inverts while the corners stay positive.
    Vec3 c;
    for (int i = 4; i < 8; ++i) c += 0.25 * x[i];
    std::array<Vec3, 8> y = x;
    for (double angle = 0.5; angle < 3.1; angle += 0.05) {
      for (int i = 4; i < 8; ++i) {
        const Vec3 d = x[i] - c;
        y[i] = c + Vec3{std::cos(angle) * d.x - std::sin(angle) * d.y, std::sin(angle) * d.x + std::cos(angle) * d.y, d.z};
      }
      const exact::HexCertificate cert = exact::certify_hex(y);
      if (cert.validity == exact::HexValidity::InvalidInterior) break;
    }
    if (exact::certify_hex(y).validity != exact::HexValidity::InvalidInterior) continue;
    const uint32_t base = static_cast<uint32_t>(m.vertices.size());
    for (const Vec3& p : y) m.vertices.push_back(p + Vec3{10, 0, 0});  // beside the mesh: its own centroid
    m.hexes.push_back({base, base + 1, base + 2, base + 3, base + 4, base + 5, base + 6, base + 7});
    if (!m.region.empty()) m.region.push_back(0);
    if (!m.level.empty()) m.level.push_back(0);
    ++twisted;
  }
  ASSERT_GT(twisted, 0);
  write_hex_mesh((dir / "twisted.msh").string(), m);
  const Agreement a = compare_with_gmsh(dir / "twisted.msh");
  expect_agreement(a, "hexref torus with twisted hexes");
  EXPECT_EQ(a.ours_invalid, twisted);
}

// Gmsh's own all-hex sphere, with and without Mesh.SecondOrderLinear (without it Gmsh 4.8 inverts boundary hexes).
TEST(GmshValidity, GmshAllHexMeshesAgree) {
  if (!have_gmsh()) GTEST_SKIP() << "gmsh is not installed";
  const fs::path dir = testing::scratch_dir("gmsh-validity-allhex");
  write_surface((dir / "s.stl").string(), examples::icosphere({0.013, 0.021, 0.007}, 1.0, 3));
  testing::write_text(dir / "s.geo", "Merge \"s.stl\";\nCreateTopology;\nSurface Loop(1) = Surface{:};\nVolume(1) = {1};\n");
  for (bool linear : {true, false}) {
    const fs::path out = dir / (linear ? "linear.msh" : "curved.msh");
    const std::string cmd = "cd '" + dir.string() + "' && gmsh s.geo -3 -setnumber Mesh.SubdivisionAlgorithm 2 " +
                            (linear ? "-setnumber Mesh.SecondOrderLinear 1 " : "") +
                            "-setnumber Mesh.MeshSizeMax 0.3 -format msh41 -o '" + out.string() + "' > gmsh.log 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << testing::read_text(dir / "gmsh.log");
    const Agreement a = compare_with_gmsh(out);
    expect_agreement(a, linear ? "Gmsh all-hex sphere, SecondOrderLinear" : "Gmsh all-hex sphere");
    if (linear) EXPECT_EQ(a.ours_invalid, 0);
    else EXPECT_GT(a.ours_invalid, 0);
  }
}

}  // namespace
}  // namespace hexref
