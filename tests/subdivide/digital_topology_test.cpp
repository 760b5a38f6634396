// Digital topology of a corner's 3x3x3 neighbourhood (subdivide/digital_topology.h), on hand-drawn sets.
#include <gtest/gtest.h>

#include <functional>

#include "subdivide/digital_topology.h"

namespace hexref {
namespace {

int at(int dx, int dy, int dz) { return (dx + 1) + 3 * (dy + 1) + 9 * (dz + 1); }

Neighbourhood where(const std::function<bool(int, int, int)>& member) {
  Neighbourhood n{};
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) n[at(dx, dy, dz)] = member(dx, dy, dz);
  return n;
}

TEST(DigitalTopology, CountsComponentsUnderEachAdjacency) {
  // Two points touching only at a corner: one 26-component, two 6-components.
  const Neighbourhood diagonal = where([](int x, int y, int z) { return (x == 1 && y == 0 && z == 0) || (x == 0 && y == 1 && z == 1); });
  EXPECT_EQ(components_around(diagonal, Adjacency::TwentySix, false), 1);
  EXPECT_EQ(components_around(diagonal, Adjacency::Six, false), 2);
  // Opposite face neighbours are apart in the block without its centre.
  const Neighbourhood line = where([](int x, int y, int z) { return x == 0 && y == 0 && z != 0; });
  EXPECT_EQ(components_around(line, Adjacency::TwentySix, false), 2);
  // A corner point alone is no face neighbour of the centre.
  const Neighbourhood corner = where([](int x, int y, int z) { return x == 1 && y == 1 && z == 1; });
  EXPECT_EQ(components_around(corner, Adjacency::TwentySix, false), 1);
  EXPECT_EQ(components_around(corner, Adjacency::TwentySix, true), 0);
  // The centre never counts.
  Neighbourhood centre{};
  centre[kNeighbourhoodCentre] = true;
  EXPECT_EQ(components_around(centre, Adjacency::TwentySix, false), 0);
}

TEST(DigitalTopology, EighteenNeighbourhoodDropsTheEightCorners) {
  Neighbourhood all;
  all.fill(true);
  const Neighbourhood y = in_18_neighbourhood(all);
  int members = 0;
  for (bool b : y) members += b;
  EXPECT_EQ(members, 27 - 8);
  EXPECT_FALSE(y[at(-1, 1, -1)]);
  EXPECT_TRUE(y[at(-1, 1, 0)]);
}

TEST(DigitalTopology, APointOnAFlatInterfaceIsSimple) {
  const Neighbourhood below = where([](int, int, int z) { return z < 0; });
  EXPECT_TRUE(simple_26_6(below));
  EXPECT_TRUE(simple_point(below));
  const Neighbourhood half = where([](int x, int, int) { return x <= 0; });  // p's own plane included
  EXPECT_TRUE(simple_point(half));
}

TEST(DigitalTopology, PointsWhoseMoveChangesTheTopologyAreNotSimple) {
  // Isolated (removing p deletes a component), interior (it makes a cavity), on a line (it cuts the line), in
  // a membrane (it punches a hole), in the hole of a ring (it closes a tunnel).
  EXPECT_FALSE(simple_point(where([](int, int, int) { return false; })));
  EXPECT_FALSE(simple_point(where([](int, int, int) { return true; })));
  EXPECT_FALSE(simple_point(where([](int x, int y, int) { return x == 0 && y == 0; })));
  EXPECT_FALSE(simple_point(where([](int, int, int z) { return z == 0; })));
  // Two face neighbours touching each other only diagonally: one part for (26, 6), two for (6, 26).
  const Neighbourhood elbow = where([](int x, int y, int z) { return z == 0 && x >= 0 && y >= 0 && x + y == 1; });
  EXPECT_TRUE(simple_26_6(elbow));
  EXPECT_FALSE(simple_point(elbow));
  const Neighbourhood ring = where([](int x, int y, int z) { return z == 0 && (x != 0 || y != 0); });
  EXPECT_FALSE(simple_26_6(ring));
  EXPECT_FALSE(simple_point(ring));
}

TEST(DigitalTopology, JoinsOnceExtendsOnePartThroughAFace) {
  EXPECT_TRUE(joins_once(where([](int x, int y, int z) { return x == 1 && y == 0 && z == 0; })));
  EXPECT_TRUE(joins_once(where([](int, int, int z) { return z < 0; })));
  // A wall seen only at diagonal corners is closed (it joins 6-components of one 26-component).
  EXPECT_TRUE(joins_once(where([](int x, int y, int z) { return z == 0 && x >= 0 && y >= 0 && x + y == 1; })));
  // Two parts kept apart, none at all, or touching only at a corner of the block: refused.
  EXPECT_FALSE(joins_once(where([](int x, int y, int z) { return y == 0 && z == 0 && x != 0; })));
  EXPECT_FALSE(joins_once(where([](int, int, int) { return false; })));
  EXPECT_FALSE(joins_once(where([](int x, int y, int z) { return x == 1 && y == 1 && z == 1; })));
}

}  // namespace
}  // namespace hexref
