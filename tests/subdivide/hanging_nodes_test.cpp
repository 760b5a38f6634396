// Hanging nodes (subdivide/hanging_nodes.h): a coarse lattice box next to finer ones, listed with the right masters.
#include <gtest/gtest.h>

#include <map>

#include "subdivide/hanging_nodes.h"

namespace hexref {
namespace {

struct TwoToOne {
  Lattice lattice{Box3{{0, 0, 0}, {1, 1, 1}}, 3};
  std::vector<Vec3> vertices;
  VertexHash hash{lattice, vertices, 0};
  std::vector<LatticeBox> boxes;
  void box(LatticeIndex o, uint32_t size) {
    boxes.push_back({0, o, size});
    for (int c = 0; c < 8; ++c)
      hash.lattice_point(0, {o.i + (c & 1) * size, o.j + ((c >> 1) & 1) * size, o.k + ((c >> 2) & 1) * size});
  }
  uint32_t id(uint32_t i, uint32_t j, uint32_t k) {
    uint32_t v = UINT32_MAX;
    EXPECT_TRUE(hash.find_lattice_point(0, {i, j, k}, v));
    return v;
  }
};

TEST(HangingNodes, AFaceCentreAndFourEdgeMidpointsOfACoarseFace) {
  TwoToOne m;
  m.box({0, 0, 0}, 4);  // the coarse box; its face i = 4 meets four boxes of half its size
  for (uint32_t j : {0u, 2u})
    for (uint32_t k : {0u, 2u}) m.box({4, j, k}, 2);
  const std::vector<HangingNode> hanging = find_hanging_nodes(m.boxes, m.hash);
  ASSERT_EQ(hanging.size(), 5u);
  std::map<uint32_t, HangingNode> by_vertex;
  for (size_t i = 0; i < hanging.size(); ++i) {
    by_vertex[hanging[i].vertex] = hanging[i];
    if (i > 0) EXPECT_LT(hanging[i - 1].vertex, hanging[i].vertex);  // sorted, one per vertex
  }
  const HangingNode& centre = by_vertex.at(m.id(4, 2, 2));
  EXPECT_EQ(centre.kind, 4);
  // The face's corners in cyclic order (either way round, from any corner).
  const std::array<uint32_t, 4> ring = {m.id(4, 0, 0), m.id(4, 4, 0), m.id(4, 4, 4), m.id(4, 0, 4)};
  int start = -1;
  for (int s = 0; s < 4; ++s)
    if (centre.masters[0] == ring[s]) start = s;
  ASSERT_GE(start, 0);
  const bool forward = centre.masters[1] == ring[(start + 1) % 4];
  for (int s = 0; s < 4; ++s) EXPECT_EQ(centre.masters[s], ring[(start + (forward ? s : 4 - s)) % 4]);
  auto expect_edge = [&](uint32_t mid, uint32_t a, uint32_t b) {
    const HangingNode& h = by_vertex.at(mid);
    EXPECT_EQ(h.kind, 2);
    EXPECT_TRUE((h.masters[0] == a && h.masters[1] == b) || (h.masters[0] == b && h.masters[1] == a));
  };
  expect_edge(m.id(4, 2, 0), m.id(4, 0, 0), m.id(4, 4, 0));
  expect_edge(m.id(4, 4, 2), m.id(4, 4, 0), m.id(4, 4, 4));
  expect_edge(m.id(4, 2, 4), m.id(4, 0, 4), m.id(4, 4, 4));
  expect_edge(m.id(4, 0, 2), m.id(4, 0, 0), m.id(4, 0, 4));
  // Every constraint holds on the positions: the node is the average of its masters.
  for (const HangingNode& h : hanging) {
    Vec3 s;
    for (int i = 0; i < h.kind; ++i) s += m.vertices[h.masters[i]];
    EXPECT_EQ((1.0 / h.kind) * s, m.vertices[h.vertex]);
  }
}

TEST(HangingNodes, AnEdgeJumpHasOneAndAConformingSplitNone) {
  TwoToOne m;
  m.box({0, 0, 0}, 4);
  m.box({4, 4, 0}, 2);  // shares only the coarse box's edge i = j = 4, at its lower half
  std::vector<HangingNode> hanging = find_hanging_nodes(m.boxes, m.hash);
  ASSERT_EQ(hanging.size(), 1u);
  EXPECT_EQ(hanging[0].vertex, m.id(4, 4, 2));
  EXPECT_EQ(hanging[0].kind, 2);

  // The finest jump: a box of 2 lattice units next to one of 1.
  TwoToOne fine;
  fine.box({0, 0, 0}, 2);
  fine.box({2, 0, 0}, 1);
  hanging = find_hanging_nodes(fine.boxes, fine.hash);
  ASSERT_EQ(hanging.size(), 3u);  // the face centre (2, 1, 1) and the edge midpoints (2, 1, 0), (2, 0, 1)
  EXPECT_EQ(hanging[0].vertex, fine.id(2, 1, 0));
  EXPECT_EQ(hanging[1].vertex, fine.id(2, 0, 1));
  EXPECT_EQ(hanging[2].vertex, fine.id(2, 1, 1));
  EXPECT_EQ(hanging[2].kind, 4);

  TwoToOne conforming;
  for (int octant = 0; octant < 8; ++octant)
    conforming.box({(octant & 1) * 2u, ((octant >> 1) & 1) * 2u, ((octant >> 2) & 1) * 2u}, 2);
  conforming.box({4, 0, 0}, 2);
  EXPECT_TRUE(find_hanging_nodes(conforming.boxes, conforming.hash).empty());
}

}  // namespace
}  // namespace hexref
