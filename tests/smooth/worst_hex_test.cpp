// The worst hex and what holds its corners (smooth/worst_hex.h), on a hand-made mesh: two unit cubes in the box
// [0, 2] x [0, 1] x [0, 1], the second one sheared (the worst), with a hanging node, an interface and feature tags.
#include "smooth/worst_hex.h"

#include <gtest/gtest.h>

#include <cstring>

#include "quality/jacobian.h"

namespace hexref {
namespace {

HexMesh two_cubes() {
  HexMesh m;
  for (int k = 0; k <= 1; ++k)
    for (int j = 0; j <= 1; ++j)
      for (int i = 0; i <= 2; ++i) m.vertices.push_back({double(i), double(j), double(k)});
  auto id = [](int i, int j, int k) { return static_cast<uint32_t>(i + 3 * (j + 2 * k)); };
  for (int i = 0; i < 2; ++i)
    m.hexes.push_back({id(i, 0, 0), id(i + 1, 0, 0), id(i + 1, 1, 0), id(i, 1, 0), id(i, 0, 1), id(i + 1, 0, 1),
                       id(i + 1, 1, 1), id(i, 1, 1)});
  m.region = {0, 1};
  m.level = {1, 2};
  m.vertices[id(2, 1, 1)] = {2.0, 1.0, 1.0};
  m.vertices[id(1, 1, 1)] = {1.4, 0.9, 0.95};  // shared top corner pushed: both hexes bent, the second more
  m.vertices[id(2, 0, 1)] = {2.0, 0.3, 1.0};
  return m;
}

TEST(WorstHex, FindsTheSmallestScaledJacobianAndNamesWhatHoldsEachCorner) {
  HexMesh m = two_cubes();
  const Box3 box{{0, 0, 0}, {2, 1, 1}};
  InterfaceSet iface;
  iface.vertex_object.assign(m.vertices.size(), -1);
  std::vector<FeatureTag> tags(m.vertices.size(), FeatureTag::Smooth);
  // Vertex 4 (1, 1, 1) moved off the box: make it an interface crease vertex; vertex 1 a hanging node's master.
  const uint32_t moved = 10, master = 1;
  iface.vertex_object[moved] = 0;
  tags[moved] = FeatureTag::Edge;
  m.vertices.push_back({1.0, 0.5, 0.5});  // an unused vertex standing for a hanging node with master 1
  m.hanging.push_back({static_cast<uint32_t>(m.vertices.size() - 1), 2, {master, 4, 0, 0}});
  iface.vertex_object.push_back(-1);
  tags.push_back(FeatureTag::Smooth);
  const WorstHex w = diagnose_worst_hex(m, box, iface, tags);
  ASSERT_GE(w.hex, 0);
  // Which hex is worst is computed independently here from the two scaled Jacobians.
  const double q0 = scaled_jacobian(hex_points(m, 0)), q1 = scaled_jacobian(hex_points(m, 1));
  EXPECT_EQ(w.hex, q1 < q0 ? 1 : 0);
  EXPECT_DOUBLE_EQ(w.scaled_jacobian, std::min(q0, q1));
  EXPECT_EQ(w.region, m.region[w.hex]);
  EXPECT_EQ(w.level, m.level[w.hex]);
  for (int k = 0; k < 8; ++k) {
    const uint32_t v = w.vertices[k];
    EXPECT_EQ(v, m.hexes[w.hex][k]);
    const Vec3 p = m.vertices[v];
    const int planes = (p.x == 0 || p.x == 2) + (p.y == 0 || p.y == 1) + (p.z == 0 || p.z == 1);
    const char* box = planes == 3 ? "box corner" : planes == 2 ? "box edge" : "box face";
    // The masters (1 and 4, both on the box) are named by their constraint: box vertices may slide, they may not.
    const char* expected = v == master || v == 4 ? "master" : planes ? box : v == moved ? "crease" : "free";
    EXPECT_STREQ(w.held_by[k], expected) << "corner " << k << " vertex " << v;
  }
  EXPECT_NE(w.summary().find("crease"), std::string::npos) << w.summary();
}

// The optimiser's pins come first: the same interior vertex as a hanging node's master is "master", not "crease";
// its other master, on the box, is "master" too.
TEST(WorstHex, APinnedVertexIsNamedByItsPin) {
  HexMesh m = two_cubes();
  const uint32_t moved = 10;
  InterfaceSet iface;
  iface.vertex_object.assign(m.vertices.size() + 1, -1);
  iface.vertex_object[moved] = 0;
  std::vector<FeatureTag> tags(m.vertices.size() + 1, FeatureTag::Edge);
  m.vertices.push_back({1.0, 0.5, 0.5});
  m.hanging.push_back({static_cast<uint32_t>(m.vertices.size() - 1), 2, {moved, 4, 0, 0}});
  const WorstHex w = diagnose_worst_hex(m, Box3{{0, 0, 0}, {2, 1, 1}}, iface, tags);
  int masters = 0;
  for (int k = 0; k < 8; ++k) masters += std::strcmp(w.held_by[k], "master") == 0;
  EXPECT_EQ(masters, 2) << w.summary();
}

TEST(WorstHex, NoHexesIsNoWorstHex) {
  const WorstHex w = diagnose_worst_hex(HexMesh{}, Box3{{0, 0, 0}, {1, 1, 1}}, InterfaceSet{}, {});
  EXPECT_EQ(w.hex, -1);
  EXPECT_EQ(w.summary(), "no hexes");
}

}  // namespace
}  // namespace hexref
