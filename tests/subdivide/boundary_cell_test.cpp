// The boundary-cell case machinery over all 256 corner patterns (S37, S38): every pattern is classified,
// every piece is a closed ball whose vertices have degree 3, and midpoint subdivision of the pieces of a
// unit cube gives positive hexes whose volumes sum to the cube's.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <set>

#include "exact/compare_products.h"
#include "exact/predicates.h"
#include "quality/hex_volume.h"
#include "subdivide/boundary_cell.h"
#include "subdivide/mc33_cases.h"
#include "subdivide/midpoint_subdivision.h"

namespace hexref {
namespace {

constexpr Vec3 kCube[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};

struct CellMesh {
  std::vector<Vec3> x;
  std::vector<Hex> hexes;
  int64_t inverted = 0;
};

// Meshes one cut unit cube the way final_split does (derived points keyed by their source ids).
CellMesh mesh_cell(const std::array<bool, 8>& inside, const std::array<double, 8>& value) {
  const CellCut cut = cut_boundary_cell(inside, value);
  CellMesh m;
  std::array<uint32_t, 20> id{};
  for (int c = 0; c < 8; ++c) { id[c] = static_cast<uint32_t>(m.x.size()); m.x.push_back(kCube[c]); }
  for (int e = 0; e < 12; ++e)
    if (cut.edge_cut[e]) {
      const int a = kHexEdges[e][0], b = kHexEdges[e][1];
      double t = std::abs(value[a]) / (std::abs(value[a]) + std::abs(value[b]));
      t = std::clamp(t, 0.1, 0.9);
      id[8 + e] = static_cast<uint32_t>(m.x.size());
      m.x.push_back(kCube[a] + t * (kCube[b] - kCube[a]));
    }
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> edges;
  std::map<std::vector<uint32_t>, uint32_t> faces;
  for (const CellPiece& piece : cut.pieces) {
    PolyhedronFaces poly;
    Vec3 centre;
    std::set<uint32_t> verts;
    for (const auto& f : piece.faces) {
      std::vector<uint32_t> g;
      for (int v : f) { g.push_back(id[v]); verts.insert(id[v]); }
      poly.faces.push_back(g);
    }
    for (uint32_t v : verts) centre += m.x[v];
    DerivedPoints pts;
    pts.edge_point = [&](uint32_t a, uint32_t b) {
      auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto [it, fresh] = edges.emplace(key, 0);
      if (fresh) { it->second = static_cast<uint32_t>(m.x.size()); m.x.push_back(0.5 * (m.x[a] + m.x[b])); }
      return it->second;
    };
    pts.face_point = [&](size_t f) {
      std::vector<uint32_t> key = poly.faces[f];
      std::sort(key.begin(), key.end());
      auto [it, fresh] = faces.emplace(key, 0);
      if (fresh) {
        Vec3 s;
        for (uint32_t v : poly.faces[f]) s += m.x[v];
        it->second = static_cast<uint32_t>(m.x.size());
        m.x.push_back((1.0 / poly.faces[f].size()) * s);
      }
      return it->second;
    };
    pts.centre = static_cast<uint32_t>(m.x.size());
    m.x.push_back((1.0 / verts.size()) * centre);
    const size_t before = m.hexes.size();
    midpoint_subdivide(poly, pts, m.hexes);
    EXPECT_EQ(m.hexes.size() - before, verts.size()) << "one hex per piece vertex";
  }
  for (const Hex& h : m.hexes)
    for (int c = 0; c < 8; ++c) {
      const auto& n = kCornerNeighbours[c];
      if (exact::orient3d(m.x[h[c]], m.x[h[n[0]]], m.x[h[n[1]]], m.x[h[n[2]]]) != Sign::Positive) { ++m.inverted; break; }
    }
  return m;
}

std::array<bool, 8> pattern(int bits) {
  std::array<bool, 8> in{};
  for (int c = 0; c < 8; ++c) in[c] = (bits >> c) & 1;
  return in;
}

TEST(BoundaryCell, AllPatternsGiveClosedPiecesCoveringTheCube) {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> mag(0.05, 1.0);
  for (int bits = 0; bits < 256; ++bits)
    for (int trial = 0; trial < 40; ++trial) {
      std::array<double, 8> v;
      for (double& d : v) d = mag(rng);
      const CellMesh m = mesh_cell(pattern(bits), v);
      double volume = 0;
      for (const Hex& h : m.hexes) volume += hex_volume(m.x, h);
      ASSERT_NEAR(volume, 1.0, 1e-12) << "pattern " << bits;
    }
}

TEST(BoundaryCell, PlanarishCutsArePositive) {
  // Values of a linear function: the cut is (nearly) planar and every hex must be positive.
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g;
  int64_t hexes = 0, inverted = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Vec3 n{g(rng), g(rng), g(rng)};
    const double off = std::uniform_real_distribution<double>(-0.4, 0.4)(rng) + dot(n, Vec3{0.5, 0.5, 0.5});
    std::array<bool, 8> in;
    std::array<double, 8> v;
    for (int c = 0; c < 8; ++c) { v[c] = dot(n, kCube[c]) - off; in[c] = v[c] < 0; }
    const CellMesh m = mesh_cell(in, v);
    hexes += static_cast<int64_t>(m.hexes.size());
    inverted += m.inverted;
  }
  EXPECT_GT(hexes, 3000 * 8);
  EXPECT_EQ(inverted, 0);
}

TEST(BoundaryCell, EveryPatternHasABaseCase) {
  std::map<int, int> counts;
  for (int bits = 0; bits < 256; ++bits) {
    const int c = mc33_base_case(pattern(bits));
    ASSERT_GE(c, 0) << bits;
    ASSERT_LE(c, 14) << bits;
    ++counts[c];
    EXPECT_EQ(mc33_base_case(pattern(255 - bits)), c) << "complement of " << bits;
  }
  // Lorensen's class sizes over the 256 patterns (with complement).
  const std::map<int, int> expected = {{0, 2}, {1, 16}, {2, 24}, {3, 24}, {4, 8}, {5, 48}, {6, 48}, {7, 16},
                                       {8, 6}, {9, 8}, {10, 6}, {11, 12}, {12, 24}, {13, 2}, {14, 12}};
  EXPECT_EQ(counts, expected);
}

TEST(BoundaryCell, FaceDeciderJoinsTheDominantPair) {
  // Case 3: corners 0 and 2 inside on the front face; large inside magnitudes join them.
  std::array<bool, 8> in = pattern(0b101);
  std::array<double, 8> strong{1, 0.1, 1, 0.1, 1, 1, 1, 1}, weak{0.1, 1, 0.1, 1, 1, 1, 1, 1};
  const CellCut joined = cut_boundary_cell(in, strong), apart = cut_boundary_cell(in, weak);
  int in_joined = 0, in_apart = 0;
  for (const auto& p : joined.pieces) in_joined += p.inside;
  for (const auto& p : apart.pieces) in_apart += p.inside;
  EXPECT_EQ(in_joined, 1);
  EXPECT_EQ(in_apart, 2);
  EXPECT_EQ(classify_mc33(in, strong, joined).name, "3.2");
  EXPECT_EQ(classify_mc33(in, weak, apart).name, "3.1");
}

TEST(BoundaryCell, CompareProductsIsExact) {
  using exact::compare_abs_products;
  EXPECT_EQ(compare_abs_products(0.1, 0.3, 0.3, 0.1), Sign::Zero);
  EXPECT_EQ(compare_abs_products(3, 5, 5, 3), Sign::Zero);
  EXPECT_EQ(compare_abs_products(1 + 0x1p-52, 1, 1, 1), Sign::Positive);
  EXPECT_EQ(compare_abs_products(1, 1, 1 + 0x1p-52, 1), Sign::Negative);
  EXPECT_EQ(compare_abs_products(-2, 3, 2, 3), Sign::Zero);
  EXPECT_EQ(compare_abs_products(1e300, 1e300, 1e300, std::nextafter(1e300, 2e300)), Sign::Negative);  // both overflow
  EXPECT_EQ(compare_abs_products(0x1p-1074, 0.75, 0x1p-1074, 1), Sign::Negative);  // both round to the least subnormal
}

}  // namespace
}  // namespace hexref

namespace hexref {
namespace {

// Every MC33 configuration the classifier can name shows up over random corner values on all 256 patterns.
TEST(BoundaryCell, SubcasesCoverTheMc33Configurations) {
  std::mt19937_64 rng(33);
  std::uniform_real_distribution<double> mag(0.01, 1.0);
  std::set<std::string> seen;
  for (int bits = 1; bits < 255; ++bits)
    for (int trial = 0; trial < 400; ++trial) {
      std::array<bool, 8> in;
      std::array<double, 8> v;
      for (int c = 0; c < 8; ++c) { in[c] = (bits >> c) & 1; v[c] = mag(rng); }
      const CellCut cut = cut_boundary_cell(in, v);
      seen.insert(classify_mc33(in, v, cut).name);
    }
  const std::set<std::string> expected = {"1", "2", "3.1", "3.2", "4.1.1", "4.1.2", "5", "6.1.1", "6.1.2", "6.2",
                                          "7.1", "7.2", "7.3", "7.4.1", "7.4.2", "8", "9", "10.1.1", "10.1.2", "10.2",
                                          "11", "12.1.1", "12.1.2", "12.2", "12.3", "13.1", "13.2", "13.3", "13.4",
                                          "13.5.2", "14"};
  for (const auto& name : seen) EXPECT_TRUE(expected.count(name)) << "unexpected " << name;
  for (const auto& name : expected) EXPECT_TRUE(seen.count(name)) << "never produced: " << name;
}

}  // namespace
}  // namespace hexref
