// TriangleOctree cross-checked against CGAL on curved closed surfaces: nearest squared distance vs
// CGAL::AABB_tree, side vs CGAL::Side_of_triangle_mesh (exact predicates kernel).
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <gtest/gtest.h>

#include <random>

#include "octree/shapes.h"
#include "octree/triangle_octree.h"

namespace hexref {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalMesh = CGAL::Surface_mesh<K::Point_3>;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<CgalMesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

CgalMesh to_cgal(const SurfaceMesh& m) {
  CgalMesh out;
  std::vector<CgalMesh::Vertex_index> v;
  for (const Vec3& p : m.vertices) v.push_back(out.add_vertex(K::Point_3(p.x, p.y, p.z)));
  for (const Tri& t : m.triangles) out.add_face(v[t[0]], v[t[1]], v[t[2]]);
  return out;
}

void cross_check(const SurfaceMesh& mesh, const Box3& domain, int depth, uint64_t seed) {
  const CgalMesh cm = to_cgal(mesh);
  ASSERT_TRUE(CGAL::is_closed(cm));
  Tree aabb(faces(cm).first, faces(cm).second, cm);
  aabb.accelerate_distance_queries();
  CGAL::Side_of_triangle_mesh<CgalMesh, K> cgal_side(cm);
  const TriangleOctree tree(mesh, domain, depth, 6);

  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(domain.lo.x, domain.hi.x), uy(domain.lo.y, domain.hi.y),
      uz(domain.lo.z, domain.hi.z);
  int inside = 0, outside = 0, checked = 0, far = 0;
  for (int i = 0; i < 20000; ++i) {
    Vec3 p{ux(rng), uy(rng), uz(rng)};
    if (i % 4 == 0) p = mesh.vertices[i % mesh.vertices.size()] + 1e-3 * Vec3{ux(rng), uy(rng), uz(rng)};  // near Σ
    const NearestResult near = tree.nearest(p);
    const double reference = aabb.squared_distance(K::Point_3(p.x, p.y, p.z));
    // Tolerance: 1e-12 relative, plus an absolute floor 1e-15 d for points near Σ, where any double evaluation
    // has error ~ eps * (triangle size) * d in d^2 (both ours and CGAL's constructed closest point). Points
    // farther than 1e-2 are held to the pure 1e-12 relative bound.
    const Tri& t = mesh.triangles[near.triangle];
    const double exact = testing::reference_squared_distance(p, mesh.vertices[t[0]], mesh.vertices[t[1]],
                                                             mesh.vertices[t[2]]).get_d();
    ASSERT_NEAR(near.squared_distance, exact, 1e-12 * exact + 1e-15 * std::sqrt(exact)) << i;
    ASSERT_NEAR(near.squared_distance, reference, 1e-12 * reference + 1e-15 * std::sqrt(reference)) << i;
    ++checked;
    if (std::sqrt(reference) > 1e-2) {
      ASSERT_NEAR(near.squared_distance, reference, 1e-12 * reference) << i;
      ++far;
    }
    const CGAL::Bounded_side s = cgal_side(K::Point_3(p.x, p.y, p.z));
    if (s == CGAL::ON_BOUNDARY) continue;
    const Sign expected = s == CGAL::ON_BOUNDED_SIDE ? Sign::Negative : Sign::Positive;
    ASSERT_EQ(tree.side(p), expected) << i;
    (expected == Sign::Negative ? inside : outside)++;
  }
  EXPECT_EQ(checked, 20000);
  EXPECT_GT(far, 10000);
  EXPECT_GT(inside, 1000);
  EXPECT_GT(outside, 1000);
}

TEST(TriangleOctreeCgal, SphereNearestAndSide) {
  cross_check(testing::octa_sphere(16), Box3{{-1.25, -1.25, -1.25}, {1.25, 1.25, 1.25}}, 7, 1);
}

TEST(TriangleOctreeCgal, OffCentreSphereNearestAndSide) {
  cross_check(testing::octa_sphere(9, 0.7, {0.1, -0.2, 0.3}), Box3{{-1, -1, -1}, {1, 1, 1}}, 6, 2);
}

TEST(TriangleOctreeCgal, TorusNearestAndSide) {
  cross_check(testing::torus(64, 24), Box3{{-1.5, -1.5, -0.5}, {1.5, 1.5, 0.5}}, 7, 3);
}

}  // namespace
}  // namespace hexref
