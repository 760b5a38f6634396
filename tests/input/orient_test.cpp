#include "input/orient.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "core/error.h"
#include "exact/ray_parity.h"
#include "exact/signed_volume.h"
#include "fixtures.h"
#include "input/load_input.h"
#include "support/surface_variants.h"

namespace hexref {
namespace {

void flip_random_subset_and_restore(const SurfaceMesh& mesh, unsigned seed) {
  const SurfaceObject original = fixtures::object_of(mesh);
  ASSERT_GT(sgn(exact_signed_volume(original.mesh)), 0);
  std::mt19937 rng(seed);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<SurfaceObject> objs{original};
    int64_t flipped = 0;
    for (Tri& t : objs[0].mesh.triangles)
      if (rng() % 2) {
        flip_triangle(t);
        ++flipped;
      }
    const bool seed_flipped = objs[0].mesh.triangles[0] != original.mesh.triangles[0];
    const std::vector<OrientationReport> rep = orient_objects(objs);
    EXPECT_EQ(objs[0].mesh.triangles, original.mesh.triangles);
    const int64_t n = static_cast<int64_t>(original.mesh.triangles.size());
    // The seed keeps its orientation; when it was the flipped one, the whole object comes out inside out.
    EXPECT_EQ(rep[0].flipped_globally, seed_flipped);
    EXPECT_EQ(rep[0].triangles_flipped_for_consistency, seed_flipped ? n - flipped : flipped);
    EXPECT_EQ(rep[0].nesting_depth, 0);
    EXPECT_GT(rep[0].signed_volume, 0);
  }
}

TEST(Orient, RandomFlipsOnSphereAreRestored) { flip_random_subset_and_restore(fixtures::sphere(2), 1); }
TEST(Orient, RandomFlipsOnTorusAreRestored) { flip_random_subset_and_restore(fixtures::torus(12, 8, 2, 0.7), 2); }

TEST(Orient, InsideOutObjectIsFlippedAndReported) {
  std::vector<SurfaceObject> objs{fixtures::object_of(fixtures::reversed(fixtures::box_surface({0, 0, 0}, {1, 1, 1})))};
  const auto rep = orient_objects(objs);
  EXPECT_TRUE(rep[0].flipped_globally);
  EXPECT_EQ(rep[0].triangles_flipped_for_consistency, 0);
  EXPECT_EQ(exact_signed_volume(objs[0].mesh), 1);
}

TEST(Orient, NestedSpheresGetDepthsAndAllPointOutward) {
  std::vector<SurfaceObject> objs{
      fixtures::object_of(fixtures::sphere(2, 3)),                               // outer
      fixtures::object_of(fixtures::reversed(fixtures::sphere(2, 2))),           // middle, given inside out
      fixtures::object_of(fixtures::sphere(1, 1)),                               // inner
      fixtures::object_of(fixtures::octahedron(1, {10, 0, 0}))};                 // apart
  const auto rep = orient_objects(objs);
  EXPECT_EQ(rep[0].nesting_depth, 0);
  EXPECT_EQ(rep[1].nesting_depth, 1);
  EXPECT_EQ(rep[2].nesting_depth, 2);
  EXPECT_EQ(rep[3].nesting_depth, 0);
  EXPECT_FALSE(rep[0].flipped_globally);
  EXPECT_TRUE(rep[1].flipped_globally);
  EXPECT_FALSE(rep[2].flipped_globally);
  for (const SurfaceObject& o : objs) EXPECT_GT(sgn(exact_signed_volume(o.mesh)), 0);
}

TEST(Orient, ConflictIsNonOrientable) {
  const SurfaceObject rp2 = fixtures::object_of(fixtures::projective_plane(), "rp2.off");
  try {
    consistency_flips(rp2);
    FAIL() << "expected NonOrientable";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::NonOrientable);
    EXPECT_EQ(e.elements().size(), 2u);
  }
}

// S6 (c) as a test: after orientation, a point just off each triangle along its normal is outside its object
// (and one just behind it is inside), by exact ray parity. Only the probe points are floating-point.
TEST(Orient, NormalsAgreeWithRayParity) {
  std::mt19937 rng(4);
  for (const SurfaceMesh& m : {fixtures::sphere(2), fixtures::torus(16, 8, 2, 0.7)}) {
    std::vector<SurfaceObject> objs{fixtures::object_of(m)};
    for (Tri& t : objs[0].mesh.triangles)
      if (rng() % 3 == 0) flip_triangle(t);
    orient_objects(objs);
    const SurfaceMesh& o = objs[0].mesh;
    for (const Tri& t : o.triangles) {
      const Vec3 a = o.vertices[t[0]], b = o.vertices[t[1]], c = o.vertices[t[2]];
      const Vec3 n = cross(b - a, c - a);
      const Vec3 centre = (1.0 / 3) * (a + b + c);
      const Vec3 step = (1e-4 / norm(n)) * n;
      EXPECT_EQ(exact::side_of_closed_surface(o, centre + step), Sign::Positive);
      EXPECT_EQ(exact::side_of_closed_surface(o, centre - step), Sign::Negative);
    }
  }
}

TEST(SignedVolume, UnitCubeIsExactlyOne) {
  EXPECT_EQ(exact_signed_volume(fixtures::box_surface({0, 0, 0}, {1, 1, 1})), 1);
  EXPECT_EQ(exact_signed_volume(fixtures::box_surface({0, 0, 0}, {1, 1, 1}, 3)), 1);
  EXPECT_EQ(exact_signed_volume(fixtures::reversed(fixtures::box_surface({-5, 2, 7}, {-4, 3, 8}))), -1);
}

// The same rational from a different formula: the divergence theorem against a vertex instead of the origin.
mpq_class volume_against_first_vertex(const SurfaceMesh& m) {
  const Vec3 o = m.vertices[0];
  mpq_class sum = 0;
  for (const Tri& t : m.triangles) {
    mpq_class r[3][3];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) r[i][k] = mpq_class(m.vertices[t[i]][k]) - mpq_class(o[k]);
    sum += r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
           r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
  }
  return sum / 6;
}

TEST(SignedVolume, DecimalCoordinatesGiveTheIndependentRational) {
  const SurfaceMesh box = fixtures::box_surface({0.1, 0.2, 0.3}, {0.7, 1.1, 0.4}, 2);
  const mpq_class v = exact_signed_volume(box);
  EXPECT_EQ(v, volume_against_first_vertex(box));
  // And the product of the double side lengths taken exactly.
  EXPECT_EQ(v, (mpq_class(0.7) - mpq_class(0.1)) * (mpq_class(1.1) - mpq_class(0.2)) * (mpq_class(0.4) - mpq_class(0.3)));
  const SurfaceMesh tet = fixtures::tetrahedron({0.1, 0.2, 0.3}, {1.3, 0.1, 0.2}, {0.2, 0.9, 0.1}, {0.3, 0.3, 1.7});
  EXPECT_EQ(exact_signed_volume(tet), volume_against_first_vertex(tet));
  EXPECT_GT(sgn(exact_signed_volume(tet)), 0);
  const SurfaceMesh ball = fixtures::sphere(2, 0.1, {0.3, 0.7, 0.9});
  EXPECT_EQ(exact_signed_volume(ball), volume_against_first_vertex(ball));
  const double ball_volume = 4.0 / 3 * std::acos(-1.0) * 1e-3;  // the inscribed polyhedron is a bit smaller
  EXPECT_GT(signed_volume(ball), 0.85 * ball_volume);
  EXPECT_LT(signed_volume(ball), ball_volume);
}

// S6 (d): the same oriented surface with its corners rotated, some or all triangles reversed as (c, b, a) (the
// repair gives back a rotation, not the original sequence), the triangles shuffled and the vertices renumbered
// comes out of prepare_objects as the same object: same vertex array, same triangles, corner for corner.
TEST(Orient, CanonicalFormDependsOnlyOnTheOrientedGeometry) {
  const SurfaceMesh original = fixtures::torus(12, 8, 2, 0.7);
  const LoadedInput want = prepare_objects({{"t.off", original}});
  std::mt19937 rng(3);
  for (int trial = 0; trial < 8; ++trial) {
    SurfaceMesh m = original;
    for (Tri& t : m.triangles) {
      std::rotate(t.begin(), t.begin() + rng() % 3, t.end());
      if (trial % 2 || rng() % 3 == 0) std::swap(t[0], t[2]);  // odd trials: all inward
    }
    std::shuffle(m.triangles.begin(), m.triangles.end(), rng);
    testing_support::renumber_vertices(m, rng);
    const LoadedInput got = prepare_objects({{"t.off", m}});
    ASSERT_EQ(got.objects.size(), 1u);
    EXPECT_TRUE(got.objects[0].mesh.vertices == want.objects[0].mesh.vertices) << "trial " << trial;
    EXPECT_EQ(got.objects[0].mesh.triangles, want.objects[0].mesh.triangles) << "trial " << trial;
    // The file indices follow the renumbering (messages still name the file's elements).
    for (size_t i = 0; i < got.objects[0].mesh.vertices.size(); ++i)
      EXPECT_TRUE(m.vertices[got.objects[0].source_vertex[i]] == got.objects[0].mesh.vertices[i]);
    for (size_t t = 0; t < got.objects[0].mesh.triangles.size(); ++t) {
      const Tri& in = m.triangles[got.objects[0].source_triangle[t]];
      const Tri& out = got.objects[0].mesh.triangles[t];
      for (int k = 0; k < 3; ++k)  // the same corner set (the orientation may have been repaired)
        EXPECT_TRUE(std::count(in.begin(), in.end(), got.objects[0].source_vertex[out[k]]) == 1);
    }
  }
  // Each triangle starts at its lexicographically smallest corner, and the triangles are sorted.
  const SurfaceMesh& c = want.objects[0].mesh;
  for (size_t t = 0; t < c.triangles.size(); ++t) {
    for (int k = 1; k < 3; ++k) EXPECT_TRUE(lex_less(c.vertices[c.triangles[t][0]], c.vertices[c.triangles[t][k]]));
    if (t > 0) EXPECT_FALSE(lex_less(c.vertices[c.triangles[t][0]], c.vertices[c.triangles[t - 1][0]]));
  }
}

}  // namespace
}  // namespace hexref
