#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "fixtures.h"
#include "input/components.h"
#include "input/domain.h"
#include "input/load_input.h"
#include "input/topology.h"

namespace hexref {
namespace {

TEST(Components, OrderedByFirstTriangleWithCompactNumbering) {
  // Two tetrahedra with interleaved triangles, the second listed first, plus an unreferenced vertex.
  SurfaceMesh a = fixtures::tetrahedron({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1});
  SurfaceMesh b = fixtures::tetrahedron({5, 0, 0}, {6, 0, 0}, {5, 1, 0}, {5, 0, 1});
  SurfaceMesh m = fixtures::concat({a, b});
  m.vertices.push_back({9, 9, 9});  // vertex 8, unused
  std::vector<Tri> tris;
  for (int k = 0; k < 4; ++k) {
    tris.push_back(m.triangles[4 + k]);  // b first
    tris.push_back(m.triangles[k]);
  }
  m.triangles = tris;
  const std::vector<SurfaceObject> objs = split_components("f.obj", m);
  ASSERT_EQ(objs.size(), 2u);
  EXPECT_EQ(objs[0].component, 0);
  EXPECT_EQ(objs[0].file, "f.obj");
  EXPECT_EQ(objs[0].source_triangle, (std::vector<int64_t>{0, 2, 4, 6}));
  EXPECT_EQ(objs[1].source_triangle, (std::vector<int64_t>{1, 3, 5, 7}));
  for (const SurfaceObject& o : objs) {
    ASSERT_EQ(o.mesh.vertices.size(), 4u);
    ASSERT_EQ(o.source_vertex.size(), 4u);
    for (size_t t = 0; t < o.mesh.triangles.size(); ++t)
      for (int k = 0; k < 3; ++k) {
        const uint32_t local = o.mesh.triangles[t][k];
        const uint32_t file_v = m.triangles[o.source_triangle[t]][k];
        EXPECT_EQ(o.source_vertex[local], file_v);
        EXPECT_EQ(o.mesh.vertices[local], m.vertices[file_v]);
      }
  }
  EXPECT_EQ(objs[0].mesh.vertices[0].x, 5);  // numbering follows first use
}

TEST(Components, OutOfRangeIndexIsGarbage) {
  SurfaceMesh m = fixtures::octahedron();
  m.triangles[2][1] = 99;
  try {
    split_components("x.off", m);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Garbage);
    EXPECT_EQ(e.elements(), std::vector<int64_t>{2});
  }
}

TEST(Topology, SphereAndTorus) {
  const ObjectTopology s = compute_topology(fixtures::sphere(2));
  EXPECT_EQ(s.triangles, 128);
  EXPECT_EQ(s.vertices, 66);
  EXPECT_EQ(s.edges, 192);
  EXPECT_EQ(s.euler, 2);
  EXPECT_EQ(s.genus, 0);
  const ObjectTopology t = compute_topology(fixtures::torus(12, 8, 2, 0.5));
  EXPECT_EQ(t.vertices, 96);
  EXPECT_EQ(t.edges, 288);
  EXPECT_EQ(t.triangles, 192);
  EXPECT_EQ(t.euler, 0);
  EXPECT_EQ(t.genus, 1);
  const ObjectTopology c = compute_topology(fixtures::box_surface({1, 2, 3}, {2, 4, 7}, 3));
  EXPECT_EQ(c.euler, 2);
  EXPECT_EQ(c.bbox.lo, (Vec3{1, 2, 3}));
  EXPECT_EQ(c.bbox.hi, (Vec3{2, 4, 7}));
  EXPECT_EQ(c.signed_volume_exact, 8);
  EXPECT_EQ(c.signed_volume, 8.0);
}

TEST(Domain, MarginIsRelativeToTheLongestSide) {
  // A flat single triangle: the thin axis still gets margin * longest side.
  SurfaceObject flat;
  flat.mesh = {{{0, 0, 0}, {4, 0, 0}, {0, 2, 0}}, {{0, 1, 2}}};
  const Box3 d = domain_from_margin({flat}, 0.25);
  EXPECT_EQ(d.lo, (Vec3{-1, -1, -1}));
  EXPECT_EQ(d.hi, (Vec3{5, 3, 1}));
  EXPECT_THROW(domain_from_margin({flat}, 0), Error);
  EXPECT_THROW(domain_from_margin({flat}, NAN), Error);
  EXPECT_THROW(domain_from_margin(std::vector<SurfaceObject>{}, 0.1), Error);
  EXPECT_THROW(domain_from_margin(std::vector<const SurfaceMesh*>{}, 0.1), Error);
}

TEST(Domain, GrownBoxStrictlyContainsEvenWhenTheMarginRoundsAway) {
  SurfaceObject far;
  far.mesh = {{{1e20, 0, 0}, {1e20, 1, 0}, {1e20, 0, 1}}, {{0, 1, 2}}};
  const Box3 d = domain_from_margin({far}, 1e-3);
  EXPECT_NO_THROW(check_inside_domain({far}, d));
}

TEST(LoadInput, PreparesOrientsAndReports) {
  SurfaceMesh scrambled = fixtures::concat({fixtures::reversed(fixtures::sphere(2, 3)), fixtures::sphere(1, 1)});
  for (size_t t = 1; t < scrambled.triangles.size(); t += 5) std::swap(scrambled.triangles[t][1], scrambled.triangles[t][2]);
  const LoadedInput in = prepare_objects({{"nested.off", scrambled}, {"ring.off", [] {
                                             SurfaceMesh r = fixtures::torus(12, 8, 2, 0.5);
                                             for (Vec3& p : r.vertices) p.x += 20;
                                             return r;
                                           }()}});
  ASSERT_EQ(in.objects.size(), 3u);
  ASSERT_EQ(in.info.size(), 3u);
  EXPECT_EQ(in.objects[2].file, "ring.off");
  EXPECT_EQ(in.info[0].orientation.nesting_depth, 0);
  EXPECT_EQ(in.info[1].orientation.nesting_depth, 1);
  EXPECT_EQ(in.info[2].orientation.nesting_depth, 0);
  EXPECT_TRUE(in.info[0].orientation.flipped_globally);
  EXPECT_EQ(in.objects_flipped_globally, 1);
  EXPECT_GT(in.triangles_flipped_for_consistency, 0);
  for (const ObjectInfo& i : in.info) EXPECT_GT(sgn(i.topology.signed_volume_exact), 0);
  EXPECT_EQ(in.info[2].topology.genus, 1);
  EXPECT_EQ(in.validation.objects, 3);
}

TEST(LoadInput, FileWithoutTrianglesIsEmpty) {
  try {
    prepare_objects({{"e.off", SurfaceMesh{}}});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::EmptyInput);
  }
}

}  // namespace
}  // namespace hexref
