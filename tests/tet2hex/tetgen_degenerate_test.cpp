// Degenerate PLCs handed to TetGen directly (validation bypassed, as a caller of the library could): every one is
// the named error tetgen-failed (exit 2), never a crash of hexref, whatever TetGen does in its child process.
#include <gtest/gtest.h>

#include "core/error.h"
#include "examples/generators.h"
#include "tet2hex/tet2hex.h"

namespace hexref {
namespace {

SurfaceObject object_of(SurfaceMesh mesh) {
  SurfaceObject o;
  o.file = "degenerate.off";
  o.mesh = std::move(mesh);
  return o;
}

void expect_tetgen_failed(const std::vector<SurfaceObject>& objects, const Box3& domain, const char* what) {
  std::vector<int> nesting(objects.size(), 0);
  try {
    (void)tetrahedralize_domain(objects, nesting, domain, {});
    ADD_FAILURE() << what << ": TetGen accepted it";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::TetgenFailed) << what << ": " << e.what();
    EXPECT_EQ(e.exit_code(), 2) << what;
  }
}

TEST(TetgenDegenerate, AllPointsCoplanarIsANamedError) {
  // A flat domain box: every PLC point lies in the plane z = 0.
  expect_tetgen_failed({}, Box3{{0, 0, 0}, {1, 1, 0}}, "flat domain");
}

TEST(TetgenDegenerate, AFlatObjectIsANamedError) {
  // A closed "pillow" of zero volume: the two triangles of one square, both ways round, all points coplanar.
  SurfaceMesh flat;
  flat.vertices = {{0.2, 0.2, 0.5}, {0.8, 0.2, 0.5}, {0.8, 0.8, 0.5}, {0.2, 0.8, 0.5}};
  flat.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 2, 1}, {0, 3, 2}};
  expect_tetgen_failed({object_of(flat)}, Box3{{0, 0, 0}, {1, 1, 1}}, "flat object");
}

TEST(TetgenDegenerate, ASelfIntersectingObjectIsANamedError) {
  // One object made of two overlapping boxes: its own facets cross (a region point still exists).
  const SurfaceMesh two = examples::merge({examples::box({0.2, 0.2, 0.2}, {0.6, 0.6, 0.6}, 1),
                                          examples::box({0.4, 0.3, 0.35}, {0.8, 0.7, 0.75}, 1)});
  expect_tetgen_failed({object_of(two)}, Box3{{0, 0, 0}, {1, 1, 1}}, "self-intersecting object");
}

TEST(TetgenDegenerate, AFacetThroughItsOwnObjectIsANamedError) {
  // One box whose corner is pushed through the opposite face: no region point, or TetGen's error.
  SurfaceMesh box = examples::box({0.2, 0.2, 0.2}, {0.8, 0.8, 0.8}, 1);
  size_t far = 0;
  for (size_t i = 0; i < box.vertices.size(); ++i)
    if (box.vertices[i].x > 0.7 && box.vertices[i].y > 0.7 && box.vertices[i].z > 0.7) far = i;
  box.vertices[far] = {0.1, 0.15, 0.1};
  expect_tetgen_failed({object_of(box)}, Box3{{0, 0, 0}, {1, 1, 1}}, "corner through the opposite face");
}

}  // namespace
}  // namespace hexref
