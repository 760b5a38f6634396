// TriangleOctree against brute force on exact-coordinate surfaces (grid box) and on spheres.
#include "octree/triangle_octree.h"

#include <gtest/gtest.h>

#include <random>
#include <thread>

#include "core/error.h"
#include "octree/shapes.h"

namespace hexref {
namespace {

using testing::brute_compare_distance;
using testing::brute_meeting_box;
using testing::grid_box;

constexpr int kN = 4;                                   // grid box [0,4]^3, unit grid on every face
const Box3 kDomain{{-1, -1, -1}, {5, 5, 5}};

TEST(TriangleOctree, BuildParametersAndStats) {
  const SurfaceMesh box = grid_box(kN);
  EXPECT_THROW(TriangleOctree(box, kDomain, -1), Error);
  EXPECT_THROW(TriangleOctree(box, kDomain, TriangleOctree::kMaxDepthLimit + 1), Error);
  TriangleOctree flat(box, kDomain, 0);
  EXPECT_EQ(flat.leaf_count(), 1u);
  EXPECT_EQ(flat.stats().stored_ids, box.triangles.size());
  TriangleOctree deep(box, kDomain, 6, 2);
  EXPECT_GT(deep.leaf_count(), 100u);
  EXPECT_LE(deep.stats().depth, 6);
  EXPECT_GE(deep.stats().stored_ids, box.triangles.size());
  EXPECT_GT(deep.stats().bytes, 0u);
  EXPECT_EQ(deep.stats().overflow_triangles, 0u);
  EXPECT_EQ(deep.mesh().triangles.size(), box.triangles.size());
}

// Random boxes and boxes snapped to the grid (faces touching triangles, triangles in box face planes).
TEST(TriangleOctree, TrianglesMeetingBoxEqualsBruteForce) {
  const SurfaceMesh box = grid_box(kN);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.5, 5.5);
  std::uniform_int_distribution<int> g(-1, 5);
  for (auto [depth, leaf] : {std::pair{5, 4}, std::pair{3, 1}, std::pair{0, 8}}) {
    TriangleOctree tree(box, kDomain, depth, leaf);
    for (int i = 0; i < 3000; ++i) {
      Box3 q;
      for (int k = 0; k < 3; ++k) {
        double s = i % 2 ? u(rng) : g(rng) * 0.5, t = i % 2 ? u(rng) : g(rng) * 0.5;
        if (i % 5 == 0) t = s;  // flat query boxes
        q.lo[k] = std::min(s, t);
        q.hi[k] = std::max(s, t);
      }
      const std::vector<uint32_t> expected = brute_meeting_box(box, q);
      ASSERT_EQ(tree.triangles_meeting_box(q), expected) << i;
      ASSERT_EQ(tree.any_triangle_meets_box(q), !expected.empty()) << i;
    }
  }
  // A box lying on the face z = 0 from below meets exactly the triangles of that face that touch it.
  TriangleOctree tree(box, kDomain, 5, 4);
  const Box3 below{{1, 1, -1}, {2, 2, 0}};
  EXPECT_EQ(tree.triangles_meeting_box(below), brute_meeting_box(box, below));
  EXPECT_FALSE(tree.triangles_meeting_box(below).empty());
  const Box3 gap{{1, 1, -1}, {2, 2, std::nextafter(0.0, -1.0)}};
  EXPECT_TRUE(tree.triangles_meeting_box(gap).empty());
}

TEST(TriangleOctree, DomainSmallerThanMeshStillExact) {
  const SurfaceMesh box = grid_box(kN);
  TriangleOctree tree(box, Box3{{1, 1, 1}, {3, 3, 3}}, 4, 2);
  EXPECT_GT(tree.stats().overflow_triangles, 0u);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-1.5, 5.5);
  for (int i = 0; i < 500; ++i) {
    Box3 q{{u(rng), u(rng), u(rng)}, {}};
    q.hi = q.lo + Vec3{1, 1, 1};
    ASSERT_EQ(tree.triangles_meeting_box(q), brute_meeting_box(box, q));
    const Vec3 p{u(rng), u(rng), u(rng)};
    ASSERT_EQ(tree.compare_distance_to_surface(p, 0.5), brute_compare_distance(box, p, 0.5));
    const bool inside = p.x > 0 && p.x < 4 && p.y > 0 && p.y < 4 && p.z > 0 && p.z < 4;
    ASSERT_EQ(tree.side(p), inside ? Sign::Negative : Sign::Positive);
  }
}

// Points at exactly distance w from a face: Zero; one ulp nearer or farther: Negative / Positive.
TEST(TriangleOctree, CompareDistanceExactlyOnTheBand) {
  const SurfaceMesh box = grid_box(kN);
  TriangleOctree tree(box, kDomain, 5, 4);
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> yz(1.0, 3.0), wd(0.01, 0.9);
  for (int i = 0; i < 2000; ++i) {
    const double y = yz(rng), z = yz(rng);
    const double px = 4 + wd(rng);
    const double w = px - 4;  // exact (Sterbenz)
    const int axis = i % 3;   // rotate the configuration over the three axes
    auto place = [&](double a, double b, double c) {
      Vec3 v;
      v[axis] = a;
      v[(axis + 1) % 3] = b;
      v[(axis + 2) % 3] = c;
      return v;
    };
    const Vec3 outside = place(px, y, z);
    EXPECT_EQ(tree.compare_distance_to_surface(outside, w), Sign::Zero);
    EXPECT_EQ(tree.compare_distance_to_surface(outside, std::nextafter(w, 1.0)), Sign::Negative);
    EXPECT_EQ(tree.compare_distance_to_surface(outside, std::nextafter(w, 0.0)), Sign::Positive);
    // Inside, near the low face: distance is exactly the coordinate when the other faces are farther.
    const double q = 0.5 * wd(rng);
    const Vec3 inside = place(q, 2, 2);
    EXPECT_EQ(tree.compare_distance_to_surface(inside, q), Sign::Zero);
    EXPECT_EQ(tree.side(inside), Sign::Negative);
    EXPECT_EQ(tree.side(outside), Sign::Positive);
  }
  // On the surface: distance 0.
  EXPECT_EQ(tree.compare_distance_to_surface({4, 2.5, 1.25}, 0), Sign::Zero);
  EXPECT_EQ(tree.compare_distance_to_surface({4, 2.5, 1.25}, 1e-300), Sign::Negative);
  // Corner region: distance from (5, 5, 4) to the edge x = y = 4 is sqrt(2).
  EXPECT_EQ(tree.compare_distance_to_surface({5, 5, 2}, std::sqrt(2.0)), brute_compare_distance(box, {5, 5, 2}, std::sqrt(2.0)));
  EXPECT_EQ(tree.compare_distance_to_surface({7, 8, 16}, 13), Sign::Zero);  // vertex (4,4,4): 3,4,12 -> 13
}

TEST(TriangleOctree, CompareDistanceEqualsBruteForceOnRandomPoints) {
  const SurfaceMesh sphere = testing::octa_sphere(6);
  TriangleOctree tree(sphere, Box3{{-1.5, -1.5, -1.5}, {1.5, 1.5, 1.5}}, 6, 4);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1.6, 1.6);
  int zero_or_near = 0;
  for (int i = 0; i < 10000; ++i) {
    const Vec3 p{u(rng), u(rng), u(rng)};
    // w: random, or the floating nearest distance itself (a near tie decided exactly).
    const double w = i % 2 ? std::sqrt(tree.nearest(p).squared_distance) : 0.2 * std::fabs(u(rng));
    const Sign expected = brute_compare_distance(sphere, p, w);
    ASSERT_EQ(tree.compare_distance_to_surface(p, w), expected) << i;
    zero_or_near += i % 2;
  }
  EXPECT_EQ(zero_or_near, 5000);
}

// Rays along grid lines of the box surface: through vertices, along edges, inside face planes.
TEST(TriangleOctree, SideOnDegenerateRays) {
  const SurfaceMesh box = grid_box(kN);
  TriangleOctree tree(box, kDomain, 5, 4);
  std::mt19937_64 rng(10);
  std::uniform_int_distribution<int> g(-2, 12);  // y, z on the half-grid, including the box's boundary values
  std::uniform_real_distribution<double> ux(-2, 6);
  int checked = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec3 p{i % 3 == 0 ? g(rng) * 0.5 : ux(rng), g(rng) * 0.5, g(rng) * 0.5};
    auto strictly = [](double v) { return v > 0 && v < 4; };
    auto closed = [](double v) { return v >= 0 && v <= 4; };
    const bool on_surface = closed(p.x) && closed(p.y) && closed(p.z) && !(strictly(p.x) && strictly(p.y) && strictly(p.z));
    if (on_surface) {
      // Documented convention: the side of p + (eps^3, eps, eps^2).
      const bool in = p.x < 4 && p.y < 4 && p.z < 4;
      ASSERT_EQ(tree.side(p), in ? Sign::Negative : Sign::Positive) << p.x << " " << p.y << " " << p.z;
      continue;
    }
    const bool inside = strictly(p.x) && strictly(p.y) && strictly(p.z);
    ASSERT_EQ(tree.side(p), inside ? Sign::Negative : Sign::Positive) << p.x << " " << p.y << " " << p.z;
    ++checked;
  }
  EXPECT_GT(checked, 10000);
}

TEST(TriangleOctree, ConcurrentReadersAgree) {
  const SurfaceMesh sphere = testing::octa_sphere(10);
  const TriangleOctree tree(sphere, Box3{{-2, -2, -2}, {2, 2, 2}}, 7, 6);
  std::vector<Vec3> pts;
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int i = 0; i < 4000; ++i) pts.push_back({u(rng), u(rng), u(rng)});
  auto run = [&](std::vector<int>& out) {
    for (const Vec3& p : pts) {
      out.push_back(static_cast<int>(tree.side(p)));
      out.push_back(static_cast<int>(tree.compare_distance_to_surface(p, 0.05)));
      out.push_back(static_cast<int>(tree.nearest(p).triangle));
    }
  };
  std::vector<int> a, b, serial;
  std::thread t1(run, std::ref(a)), t2(run, std::ref(b));
  t1.join();
  t2.join();
  run(serial);
  EXPECT_EQ(a, serial);
  EXPECT_EQ(b, serial);
}

TEST(TriangleOctree, EmptyMesh) {
  TriangleOctree tree(SurfaceMesh{}, kDomain, 4);
  EXPECT_EQ(tree.side({0, 0, 0}), Sign::Positive);
  EXPECT_EQ(tree.compare_distance_to_surface({0, 0, 0}, 1), Sign::Positive);
  EXPECT_EQ(tree.nearest({0, 0, 0}).triangle, std::numeric_limits<uint32_t>::max());
  EXPECT_TRUE(tree.triangles_meeting_box(kDomain).empty());
}

}  // namespace
}  // namespace hexref
