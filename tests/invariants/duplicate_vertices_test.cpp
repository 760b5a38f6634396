// I-DUP finds twins by hashing and sorts only them: its report must be the one a sort of every vertex gives
// (the same violations, examples and order), with -0 equal to +0 and NaN equal to nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "invariants/mesh_invariants.h"

namespace hexref {
namespace {

// The definition: sort all vertices lexicographically (ties by id), report each vertex equal to its predecessor.
std::vector<std::pair<uint32_t, uint32_t>> twins_by_full_sort(const std::vector<Vec3>& v) {
  std::vector<uint32_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](uint32_t a, uint32_t b) { return lex_less(v[a], v[b]) || (v[a] == v[b] && a < b); });
  std::vector<std::pair<uint32_t, uint32_t>> out;
  for (size_t i = 1; i < order.size(); ++i)
    if (v[order[i]] == v[order[i - 1]]) out.push_back({order[i - 1], order[i]});
  return out;
}

TEST(DuplicateVertices, ReportIsTheFullSortsOnRandomPositionsWithManyTwins) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coordinate(-3, 3);  // few distinct values: many twins, triples, ...
  for (int round = 0; round < 20; ++round) {
    HexMesh mesh;
    const int n = 50 + round * 40;
    for (int i = 0; i < n; ++i) {
      Vec3 p{0.5 * coordinate(rng), 0.5 * coordinate(rng), 0.5 * coordinate(rng)};
      for (int k = 0; k < 3; ++k)
        if (p[k] == 0 && rng() % 2) p[k] = -0.0;  // -0 and +0 are one position
      mesh.vertices.push_back(p);
    }
    const auto expected = twins_by_full_sort(mesh.vertices);
    const InvariantReport r = check_duplicate_vertices(mesh);
    EXPECT_EQ(r.checked, n);
    ASSERT_EQ(r.violations, static_cast<int64_t>(expected.size()));
    ASSERT_EQ(r.examples.size(), std::min(expected.size(), InvariantReport::kMaxExamples));
    for (size_t i = 0; i < r.examples.size(); ++i) {
      EXPECT_EQ(r.examples[i].element, expected[i].second);
      EXPECT_EQ(r.examples[i].detail.rfind("vertices " + std::to_string(expected[i].first) + " and " +
                                               std::to_string(expected[i].second) + " at ", 0),
                0u)
          << r.examples[i].detail;
    }
  }
}

TEST(DuplicateVertices, SignedZerosAreOnePositionAndNanIsNoTwin) {
  HexMesh mesh;
  mesh.vertices = {{0.0, 1, 2}, {-0.0, 1, 2}, {NAN, 0, 0}, {NAN, 0, 0}, {1, 1, 1}};
  const InvariantReport r = check_duplicate_vertices(mesh);
  ASSERT_EQ(r.violations, 1);
  EXPECT_EQ(r.examples.at(0).element, 1);
}

TEST(DuplicateVertices, DistinctPositionsHaveNoViolation) {
  HexMesh mesh;
  for (int i = 0; i < 1000; ++i) mesh.vertices.push_back({i * 1e-3, 0, std::nextafter(1.0, 2.0 + i)});
  EXPECT_TRUE(check_duplicate_vertices(mesh).ok());
}

}  // namespace
}  // namespace hexref
