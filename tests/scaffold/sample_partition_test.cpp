#include "scaffold/sample_partition.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "examples/generators.h"
#include "scaffold_support.h"

namespace hexref::scaffold {
namespace {

using testing::domain_of;
using testing::objects_of;

TEST(SamplePartition, CoarseBoxesNeedRefinementAndGetIt) {
  // Two 8-vertex cubes 0.1 apart, the second shifted by half a side: the centre of the first one's facing side
  // is 0.1 from a corner of the second and 0.7 from its own corners, so the vertex samples do not separate them.
  const auto objects = objects_of({examples::box({0, 0, 0}, {1, 1, 1}, 1), examples::box({1.1, 0.5, 0.5}, {2.1, 1.5, 1.5}, 1)});
  const Box3 box = domain_of(objects);
  const Samples initial = surface_vertex_samples(objects);
  EXPECT_EQ(initial.points.size(), 16u);
  const SampleDelaunay d = delaunay_of_samples(initial.points);
  EXPECT_GT(d.cospherical_facets, 0);  // the 8 corners of a cube lie on one sphere
  EXPECT_FALSE(check_sample_separation(objects, initial, d, box).ok());
  const SamplePartition p = partition_samples(objects, box);
  EXPECT_TRUE(p.separation.ok());
  EXPECT_GT(p.samples_added, 0);
  EXPECT_GE(p.refinement_rounds, 1);
  EXPECT_TRUE(check_sample_separation(objects, p.samples, p.delaunay, box).ok());
}

TEST(SamplePartition, WellSampledEllipsoidsNeedNoRefinement) {
  const auto objects = objects_of({examples::example("two-ellipsoids")});
  ASSERT_EQ(objects.size(), 2u);
  const SamplePartition p = partition_samples(objects, domain_of(objects));
  EXPECT_TRUE(p.separation.ok());
  EXPECT_EQ(p.samples_added, 0);
  EXPECT_EQ(p.samples.points.size(), objects[0].mesh.vertices.size() + objects[1].mesh.vertices.size());
}

TEST(SamplePartition, RoundBoundIsAClearError) {
  const auto objects = objects_of({examples::box({0, 0, 0}, {1, 1, 1}, 1), examples::box({1.1, 0.5, 0.5}, {2.1, 1.5, 1.5}, 1)});
  try {
    partition_samples(objects, domain_of(objects), 0);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::ScaffoldFailed);
    EXPECT_NE(std::string(e.what()).find("S10"), std::string::npos);
  }
}

}  // namespace
}  // namespace hexref::scaffold
