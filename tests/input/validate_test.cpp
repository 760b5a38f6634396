#include "input/validate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.h"
#include "fixtures.h"
#include "input/components.h"

namespace hexref {
namespace {

using fixtures::box_surface;
using fixtures::concat;

// Runs validation on the file's components and returns the error (fails the test if there is none).
Error validation_error(const std::vector<std::pair<std::string, SurfaceMesh>>& files) {
  std::vector<SurfaceObject> objs;
  for (const auto& [name, mesh] : files)
    for (SurfaceObject& o : split_components(name, mesh)) objs.push_back(std::move(o));
  ValidationReport report;
  try {
    validate_objects(objs, report);
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "validation passed";
  return Error(ErrorKind::InvariantViolated, "none");
}
Error validation_error(const SurfaceMesh& m) { return validation_error({{"in.off", m}}); }

bool mentions(const Error& e, const std::string& s) { return std::string(e.what()).find(s) != std::string::npos; }
bool has_element(const Error& e, int64_t i) {
  for (int64_t x : e.elements())
    if (x == i) return true;
  return false;
}

const SurfaceMesh kTet = fixtures::tetrahedron({5, 0, 0}, {6, 0, 0}, {5, 1, 0}, {5, 0, 1});

TEST(Validate, ValidInputPassesAllChecksInOrder) {
  std::vector<SurfaceObject> objs;
  for (auto& o : split_components("a.off", concat({box_surface({0, 0, 0}, {1, 1, 1}, 2), kTet, fixtures::torus(12, 8, 2, 0.5)})))
    objs.push_back(o);
  ValidationReport report;
  validate_objects(objs, report);
  EXPECT_EQ(report.objects, 3);
  EXPECT_EQ(report.triangles, 48 + 4 + 192);
  const std::vector<std::string> order{"non-finite-coordinate", "degenerate-triangle", "open-surface",
                                       "non-manifold-edge",     "non-manifold-vertex", "non-orientable",
                                       "self-intersection",     "objects-intersect"};
  EXPECT_EQ(report.checks_passed, order);
}

TEST(Validate, NonFiniteNamesComponentAndFileVertex) {
  SurfaceMesh cube = box_surface({0, 0, 0}, {1, 1, 1});
  cube.vertices[3].y = std::numeric_limits<double>::quiet_NaN();
  const Error e = validation_error(concat({kTet, cube}));  // the cube is component 1, its vertex 3 is file vertex 7
  EXPECT_EQ(e.kind(), ErrorKind::NonFinite);
  EXPECT_TRUE(mentions(e, "component 1")) << e.what();
  EXPECT_TRUE(mentions(e, "vertex 7")) << e.what();
  EXPECT_EQ(e.elements(), std::vector<int64_t>{7});
  EXPECT_EQ(e.file(), "in.off");
}

TEST(Validate, RepeatedIndexIsDegenerate) {
  SurfaceMesh cube = box_surface({0, 0, 0}, {1, 1, 1});
  cube.triangles[5][1] = cube.triangles[5][0];
  const Error e = validation_error(cube);
  EXPECT_EQ(e.kind(), ErrorKind::DegenerateTriangle);
  EXPECT_TRUE(mentions(e, "component 0") && mentions(e, "triangle 5")) << e.what();
  EXPECT_EQ(e.elements()[0], 5);
}

TEST(Validate, CollinearCornersAreDegenerate) {
  // Distinct indices, but vertex 3 of this tetrahedron lies on the line through vertices 0 and 1.
  SurfaceMesh tet = fixtures::tetrahedron({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1});
  tet.vertices[3] = {0.5, 0, 0};
  const Error e = validation_error(concat({kTet, tet}));
  EXPECT_EQ(e.kind(), ErrorKind::DegenerateTriangle);
  EXPECT_TRUE(mentions(e, "component 1") && mentions(e, "zero area")) << e.what();
  EXPECT_GE(e.elements()[0], 4);  // a triangle of the second tetrahedron, in file numbering
}

TEST(Validate, MissingTriangleIsOpen) {
  SurfaceMesh cube = box_surface({0, 0, 0}, {1, 1, 1});
  cube.triangles.erase(cube.triangles.begin() + 4);
  const Error e = validation_error(cube);
  EXPECT_EQ(e.kind(), ErrorKind::OpenSurface);
  EXPECT_TRUE(mentions(e, "component 0") && mentions(e, "edge (")) << e.what();
  EXPECT_EQ(e.elements().size(), 3u);  // triangle, then the edge's two vertices
}

TEST(Validate, EdgeSharedByFourTrianglesIsNonManifold) {
  // Two tetrahedra glued along the edge (0, 1) by index.
  SurfaceMesh m = fixtures::tetrahedron({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1});
  const uint32_t p = 4, q = 5;
  m.vertices.push_back({0, -1, 0});
  m.vertices.push_back({0, 0, -1});
  for (Tri t : fixtures::tetrahedron({0, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 0, -1}).triangles) {
    for (uint32_t& v : t) v = v == 2 ? p : (v == 3 ? q : v);
    m.triangles.push_back(t);
  }
  const Error e = validation_error(m);
  EXPECT_EQ(e.kind(), ErrorKind::NonManifoldEdge);
  EXPECT_TRUE(mentions(e, "edge (0, 1)") && mentions(e, "4 triangles")) << e.what();
  EXPECT_EQ(e.elements().size(), 6u);
}

TEST(Validate, ConesTouchingAtTheTipAreNonManifoldVertex) {
  const Error e = validation_error(fixtures::two_pyramids_sharing_apex());
  EXPECT_EQ(e.kind(), ErrorKind::NonManifoldVertex);
  EXPECT_TRUE(mentions(e, "vertex 0") && mentions(e, "2 separate fans")) << e.what();
  EXPECT_EQ(e.elements(), std::vector<int64_t>{0});
}

TEST(Validate, ProjectivePlaneIsNonOrientable) {
  const Error e = validation_error({{"rp2.off", fixtures::projective_plane()}});
  EXPECT_EQ(e.kind(), ErrorKind::NonOrientable);
  EXPECT_TRUE(mentions(e, "rp2.off, component 0") && mentions(e, "triangles")) << e.what();
  EXPECT_EQ(e.elements().size(), 2u);
}

TEST(Validate, DentedThroughBoxSelfIntersects) {
  SurfaceMesh box = box_surface({0, 0, 0}, {1, 1, 1}, 2);
  for (Vec3& p : box.vertices)
    if (p == Vec3{0.5, 0.5, 1}) p.z = -0.5;  // the top face's centre pushed through the bottom face
  const Error e = validation_error(concat({kTet, box}));
  EXPECT_EQ(e.kind(), ErrorKind::SelfIntersection);
  EXPECT_TRUE(mentions(e, "component 1")) << e.what();
  ASSERT_EQ(e.elements().size(), 2u);
  EXPECT_GE(e.elements()[0], 4);
}

TEST(Validate, SelfIntersectionFoundWhateverTheOrientation) {
  // A valid torus with random flips must not produce false intersections along its edges.
  SurfaceMesh ring = fixtures::torus(12, 8, 2, 0.5);
  for (size_t t = 0; t < ring.triangles.size(); t += 3) std::swap(ring.triangles[t][1], ring.triangles[t][2]);
  std::vector<SurfaceObject> objs = split_components("t.off", ring);
  ValidationReport report;
  EXPECT_NO_THROW(validate_objects(objs, report));
}

TEST(Validate, OverlappingObjectsFromTwoFiles) {
  const Error e = validation_error({{"a.off", box_surface({0, 0, 0}, {1, 1, 1})},
                                    {"b.off", box_surface({0.5, 0.5, 0.5}, {2, 2, 2})}});
  EXPECT_EQ(e.kind(), ErrorKind::ObjectsIntersect);
  EXPECT_TRUE(mentions(e, "a.off, component 0") && mentions(e, "b.off, component 0")) << e.what();
  EXPECT_EQ(e.elements().size(), 2u);
}

TEST(Validate, TouchingComponentsOfOneFile) {
  // Two boxes sharing the face x = 1 by coordinates, not by index: two components that touch.
  const Error e = validation_error(concat({box_surface({0, 0, 0}, {1, 1, 1}), box_surface({1, 0, 0}, {2, 1, 1})}));
  EXPECT_EQ(e.kind(), ErrorKind::ObjectsIntersect);
  EXPECT_TRUE(mentions(e, "component 0") && mentions(e, "component 1")) << e.what();
}

TEST(Validate, NestedDisjointObjectsPass) {
  std::vector<SurfaceObject> objs = split_components("n.off", concat({fixtures::sphere(2, 2), fixtures::sphere(1, 1)}));
  ValidationReport report;
  EXPECT_NO_THROW(validate_objects(objs, report));
}

TEST(Validate, InsideDomainIsStrict) {
  const std::vector<SurfaceObject> objs = split_components("c.off", box_surface({0, 0, 0}, {1, 1, 1}));
  EXPECT_NO_THROW(check_inside_domain(objs, {{-1, -1, -1}, {2, 2, 2}}));
  try {
    check_inside_domain(objs, {{0, -1, -1}, {2, 2, 2}});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::OutsideDomain);
    EXPECT_TRUE(mentions(e, "component 0") && mentions(e, "vertex")) << e.what();
    EXPECT_EQ(e.elements().size(), 1u);
  }
  EXPECT_THROW(check_inside_domain(objs, {{-1, -1, -1}, {2, 1, 2}}), Error);
  EXPECT_THROW(check_inside_domain(objs, {{-1, -1, -1}, {2, 2, std::nextafter(1.0, 0.0)}}), Error);
}

}  // namespace
}  // namespace hexref
