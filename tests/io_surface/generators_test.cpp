// Example generators: counts, closed oriented manifold, Euler characteristic, volume, catalogue.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <numeric>

#include "core/error.h"
#include "examples/generators.h"

namespace hexref {
namespace {

using namespace hexref::examples;
constexpr double kPi = std::numbers::pi;

// Every undirected edge in exactly 2 triangles, once in each direction. Returns the edge count.
int64_t check_closed_oriented(const SurfaceMesh& m) {
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  for (const Tri& t : m.triangles)
    for (int i = 0; i < 3; ++i) {
      EXPECT_NE(t[i], t[(i + 1) % 3]);
      ++directed[{t[i], t[(i + 1) % 3]}];
    }
  for (const auto& [e, n] : directed) {
    EXPECT_EQ(n, 1) << "edge " << e.first << "-" << e.second << " used " << n << " times in one direction";
    auto rev = directed.find({e.second, e.first});
    EXPECT_TRUE(rev != directed.end() && rev->second == 1) << "edge " << e.first << "-" << e.second;
  }
  return int64_t(directed.size() / 2);
}

int64_t euler(const SurfaceMesh& m) {
  return int64_t(m.vertices.size()) - check_closed_oriented(m) + int64_t(m.triangles.size());
}

double volume_of(const SurfaceMesh& m, const std::vector<size_t>& tris) {
  double v = 0;
  for (size_t t : tris) {
    const Tri& tr = m.triangles[t];
    v += dot(m.vertices[tr[0]], cross(m.vertices[tr[1]], m.vertices[tr[2]])) / 6.0;
  }
  return v;
}

double volume(const SurfaceMesh& m) {
  std::vector<size_t> all(m.triangles.size());
  std::iota(all.begin(), all.end(), 0);
  return volume_of(m, all);
}

// Triangles grouped by vertex-connected component.
std::vector<std::vector<size_t>> components(const SurfaceMesh& m) {
  std::vector<uint32_t> parent(m.vertices.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const Tri& t : m.triangles) {
    parent[find(t[1])] = find(t[0]);
    parent[find(t[2])] = find(t[0]);
  }
  std::map<uint32_t, std::vector<size_t>> groups;
  for (size_t i = 0; i < m.triangles.size(); ++i) groups[find(m.triangles[i][0])].push_back(i);
  std::vector<std::vector<size_t>> out;
  for (auto& [root, tris] : groups) out.push_back(std::move(tris));
  return out;
}

TEST(Generators, Icosphere) {
  for (int s = 0; s <= 4; ++s) {
    SurfaceMesh m = icosphere({0.013, 0.021, 0.007}, 1.3, s);
    int64_t f = 20 * (int64_t(1) << (2 * s));
    EXPECT_EQ(int64_t(m.triangles.size()), f);
    EXPECT_EQ(int64_t(m.vertices.size()), f / 2 + 2);
    EXPECT_EQ(euler(m), 2);
    double exact = 4.0 / 3.0 * kPi * std::pow(1.3, 3);
    double v = volume(m);
    EXPECT_GT(v, 0);
    EXPECT_LT(v, exact);
    if (s >= 3) EXPECT_NEAR(v / exact, 1.0, 0.02) << s;
  }
}

TEST(Generators, Ellipsoid) {
  Vec3 r{0.5, 0.8, 0.3};
  SurfaceMesh m = ellipsoid({0.1, -0.2, 0.3}, r, 4);
  EXPECT_EQ(m.triangles.size(), 5120u);
  EXPECT_EQ(euler(m), 2);
  EXPECT_NEAR(volume(m) / (4.0 / 3.0 * kPi * r.x * r.y * r.z), 1.0, 0.01);
}

TEST(Generators, Torus) {
  SurfaceMesh m = torus({0.013, 0.021, 0.007}, 1.0, 0.3, 64, 32);
  EXPECT_EQ(m.vertices.size(), 64u * 32u);
  EXPECT_EQ(m.triangles.size(), 2u * 64u * 32u);
  EXPECT_EQ(euler(m), 0);
  EXPECT_NEAR(volume(m) / (2 * kPi * kPi * 1.0 * 0.3 * 0.3), 1.0, 0.01);
}

TEST(Generators, Box) {
  for (int n : {1, 2, 5}) {
    Vec3 lo{-0.487, -0.493, -0.511}, hi{0.509, 0.503, 0.497};
    SurfaceMesh m = box(lo, hi, n);
    EXPECT_EQ(int64_t(m.vertices.size()), 6 * n * n + 2);
    EXPECT_EQ(int64_t(m.triangles.size()), 12 * n * n);
    EXPECT_EQ(euler(m), 2);
    Vec3 s = hi - lo;
    EXPECT_NEAR(volume(m), s.x * s.y * s.z, 1e-12);
    for (const Vec3& v : m.vertices) {  // every vertex exactly on a face plane
      bool on = false;
      for (int a = 0; a < 3; ++a) on = on || v[a] == lo[a] || v[a] == hi[a];
      EXPECT_TRUE(on);
    }
  }
}

TEST(Generators, MergeAndFlip) {
  SurfaceMesh a = icosphere({0, 0, 0}, 1, 1), b = box({3, 3, 3}, {4, 4, 4}, 2);
  SurfaceMesh m = merge({a, b});
  EXPECT_EQ(m.vertices.size(), a.vertices.size() + b.vertices.size());
  EXPECT_EQ(m.triangles.size(), a.triangles.size() + b.triangles.size());
  EXPECT_EQ(euler(m), 4);
  EXPECT_NEAR(volume(m), volume(a) + volume(b), 1e-12);
  SurfaceMesh f = flipped(m);
  EXPECT_EQ(euler(f), 4);
  EXPECT_NEAR(volume(f), -volume(m), 1e-12);
}

TEST(Generators, BadParameters) {
  auto kind = [](auto f) {
    try {
      f();
    } catch (const Error& e) {
      return e.kind();
    }
    return ErrorKind::InvariantViolated;
  };
  EXPECT_EQ(kind([] { icosphere({0, 0, 0}, -1, 2); }), ErrorKind::BadOption);
  EXPECT_EQ(kind([] { icosphere({0, 0, 0}, 1, 12); }), ErrorKind::BadOption);
  EXPECT_EQ(kind([] { torus({0, 0, 0}, 1, 2, 10, 10); }), ErrorKind::BadOption);
  EXPECT_EQ(kind([] { torus({0, 0, 0}, 1, 0.5, 2, 10); }), ErrorKind::BadOption);
  EXPECT_EQ(kind([] { box({0, 0, 0}, {1, 0, 1}, 2); }), ErrorKind::BadOption);
  EXPECT_EQ(kind([] { box({0, 0, 0}, {1, 1, 1}, 0); }), ErrorKind::BadOption);
  EXPECT_EQ(kind([] { ellipsoid({0, 0, 0}, {1, 0, 1}, 2); }), ErrorKind::BadOption);
  EXPECT_EQ(kind([] { example("no-such-example"); }), ErrorKind::BadOption);
}

TEST(Generators, CatalogueIsClosedOutwardAndDeterministic) {
  std::map<std::string, std::pair<size_t, int64_t>> expected = {  // components, Euler characteristic
      {"icosphere", {1, 2}}, {"torus", {1, 0}}, {"two-ellipsoids", {2, 4}}, {"nested-spheres", {2, 4}},
      {"sharp-box", {1, 2}}};
  ASSERT_EQ(example_names().size(), expected.size());
  for (const std::string& name : example_names()) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(expected.count(name));
    SurfaceMesh m = example(name);
    EXPECT_EQ(euler(m), expected[name].second);
    auto comps = components(m);
    EXPECT_EQ(comps.size(), expected[name].first);
    for (const auto& c : comps) EXPECT_GT(volume_of(m, c), 0);  // every component outward, inner one too
    SurfaceMesh again = example(name);
    EXPECT_TRUE(again.vertices == m.vertices && again.triangles == m.triangles);
  }
}

}  // namespace
}  // namespace hexref
