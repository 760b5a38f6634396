// Contouring (S4): analytic fields give exactly their known topology at every resolution tried, the surfaces
// pass the whole input validation (closed, manifold, oriented, no degenerate or intersecting triangle), volumes
// converge, nested isovalues nest, borders close, and ties at the isovalue stay valid.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "core/error.h"
#include "levelset/analytic.h"
#include "levelset/contour.h"
#include "levelset/level_set_input.h"

namespace hexref::testing {
namespace {

ScalarVolume grid(std::array<int64_t, 3> dims, double h, const std::function<double(const Vec3&)>& f) {
  ScalarVolume v;
  v.dims = dims;
  v.spacing = {h, h, h};
  v.origin = {0, 0, 0};
  v.source = "test";
  for (int64_t k = 0; k < dims[2]; ++k)
    for (int64_t j = 0; j < dims[1]; ++j)
      for (int64_t i = 0; i < dims[0]; ++i) v.values.push_back(f(v.point(i, j, k)));
  return v;
}

// Extracts, then validates and orients like surface files (throws on any defect).
LoadedInput load(const ScalarVolume& v, LevelSetOptions o, std::vector<IsoSurface>* out = nullptr) {
  std::vector<IsoSurface> s = extract_level_sets(v, o);
  check_expected_topology(s, o);
  if (out) *out = s;
  return prepare_level_sets(s);
}

TEST(LevelSetContour, AnalyticFieldsHaveTheirKnownTopologyAtEveryResolution) {
  for (const char* spec : {"sphere", "torus", "torus:R=1,r=0.2", "two-blobs", "two-blobs:r=0.4,d=0.9", "ellipsoids"}) {
    const AnalyticLevelSet ls = make_level_set(spec);
    for (int res : {13, 20, 29, 40}) {
      SCOPED_TRACE(std::string(spec) + " at " + std::to_string(res));
      LevelSetOptions o;
      o.isos = {ls.iso};
      o.expect_components = {ls.components};
      o.expect_genus = {ls.genus};
      std::vector<IsoSurface> s;
      const LoadedInput in = load(sample_level_set(ls, res), o, &s);
      EXPECT_EQ(static_cast<int>(in.objects.size()), ls.components);
      EXPECT_EQ(s[0].kept.components, ls.components);
      EXPECT_EQ(s[0].kept.genus, ls.genus);
      for (const ObjectInfo& info : in.info) EXPECT_EQ(info.orientation.nesting_depth, 0);
      EXPECT_EQ(in.objects_flipped_globally, 0);  // the contour is already oriented outward
      EXPECT_EQ(in.triangles_flipped_for_consistency, 0);
    }
  }
}

TEST(LevelSetContour, EnclosedVolumeConvergesToTheAnalyticVolume) {
  for (const char* spec : {"sphere", "torus", "two-blobs", "ellipsoids:n=2,a=0.6,b=0.45,c=0.3"}) {
    const AnalyticLevelSet ls = make_level_set(spec);
    double previous = INFINITY;
    for (int res : {12, 24, 48}) {
      LevelSetOptions o;
      o.isos = {ls.iso};
      const std::vector<IsoSurface> s = extract_level_sets(sample_level_set(ls, res), o);
      const double error = std::fabs(s[0].kept.volume - ls.volume) / ls.volume;
      EXPECT_LT(error, previous) << spec << " at " << res;
      previous = error;
    }
    EXPECT_LT(previous, 0.02) << spec;  // at 48 samples along the longest side
  }
}

TEST(LevelSetContour, CutPointsAreStrictlyInsideTheirEdges) {
  // Integer samples and integer isovalues: many samples lie exactly on the isovalue (they count as inside).
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> value(0, 4);
  for (int trial = 0; trial < 20; ++trial) {
    const ScalarVolume v = grid({7, 6, 5}, 1, [&](const Vec3&) { return static_cast<double>(value(rng)); });
    for (double iso : {1.0, 2.0, 3.0}) {
      ContourStats stats;
      const SurfaceMesh m = contour_volume(v, iso, -1, &stats);
      EXPECT_GT(stats.samples_at_iso, 0);
      for (const Vec3& p : m.vertices) {
        int on_grid = 0;
        for (int a = 0; a < 3; ++a) on_grid += p[a] == std::round(p[a]) ? 1 : 0;
        EXPECT_LT(on_grid, 3) << "vertex on a sample at " << p.x << "," << p.y << "," << p.z;
      }
    }
  }
}

TEST(LevelSetContour, RandomFieldsGiveValidSurfacesForEveryCase) {
  // Noise exercises every marching-cubes case, the face ambiguities and ties; each surface must pass the whole
  // validation (closed, manifold, no degenerate triangle, no self-intersection). (Several isovalues of noise can
  // give surfaces that cross inside a cell: spec/levelset.md; smooth fields are nested below.)
  std::mt19937 rng(11);
  int64_t ambiguous = 0, tunnels = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const bool integers = trial % 2 == 0;
    std::uniform_real_distribution<double> u(0, 10);
    const ScalarVolume v = grid({6, 5, 5}, 1, [&](const Vec3&) { return integers ? std::floor(u(rng)) : u(rng); });
    for (double iso : {3.0, 5.0, 7.0}) {
      LevelSetOptions o;
      o.isos = {iso};
      std::vector<IsoSurface> s;
      SCOPED_TRACE("trial " + std::to_string(trial) + " iso " + std::to_string(iso));
      ASSERT_NO_THROW(load(v, o, &s));
      ambiguous += s[0].contour.ambiguous_faces;
      tunnels += s[0].contour.tunnel_cells;
      EXPECT_EQ(s[0].kept.euler % 2, 0);
    }
  }
  EXPECT_GT(ambiguous, 0);
  EXPECT_GT(tunnels, 0);
}

TEST(LevelSetContour, RandomFieldsWithSeveralIsovaluesGiveDisjointSurfaces) {
  // Tetrahedra (the default for several isovalues): within a tetrahedron the isovalues' surfaces are parallel
  // planes, so even noise gives disjoint surfaces that pass every check, objects-intersect included.
  std::mt19937 rng(5);
  for (int trial = 0; trial < 16; ++trial) {
    std::uniform_real_distribution<double> u(0, 10);
    const bool integers = trial % 2 == 0;
    const ScalarVolume v = grid({6, 5, 5}, 1, [&](const Vec3&) { return integers ? std::floor(u(rng)) : u(rng); });
    LevelSetOptions o;
    o.isos = {3, 5, 7};
    o.pad_layers = 1 + trial % 3;
    SCOPED_TRACE("trial " + std::to_string(trial));
    EXPECT_EQ(contour_method(o), ContourMethod::Tetrahedra);
    ASSERT_NO_THROW(load(v, o));
  }
}

TEST(LevelSetContour, TetrahedraGiveTheKnownTopologyToo) {
  for (const char* spec : {"sphere", "torus", "two-blobs", "ellipsoids"}) {
    const AnalyticLevelSet ls = make_level_set(spec);
    for (int res : {13, 24}) {
      LevelSetOptions o;
      o.isos = {ls.iso};
      o.method = ContourMethod::Tetrahedra;
      o.expect_components = {ls.components};
      o.expect_genus = {ls.genus};
      SCOPED_TRACE(std::string(spec) + " at " + std::to_string(res));
      ASSERT_NO_THROW(load(sample_level_set(ls, res), o));
    }
  }
}

TEST(LevelSetContour, SeveralIsovaluesGiveNestedObjects) {
  const ScalarVolume v = sample_level_set(make_level_set("sphere"), 24);
  LevelSetOptions o;
  o.isos = {0, 0.3, 0.6};
  const LoadedInput in = load(v, o);
  ASSERT_EQ(in.objects.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(in.info[k].orientation.nesting_depth, k);
}

TEST(LevelSetContour, VolumeCutAtItsBorderIsClosedByThePadding) {
  // A half-space through the volume and a volume that is inside everywhere: both close against the box.
  LevelSetOptions o;
  o.isos = {0};
  o.expect_components = {1};
  o.expect_genus = {0};
  std::vector<IsoSurface> s;
  load(grid({6, 7, 8}, 0.5, [](const Vec3& p) { return 1.3 - p.x; }), o, &s);
  EXPECT_GT(s[0].kept.volume, 0);
  load(grid({4, 4, 4}, 1, [](const Vec3&) { return 5.0; }), o, &s);
  // The surface lies in the padding layer: more than the sampled box's volume, less than the padded box's.
  EXPECT_GT(s[0].kept.volume, 27);
  EXPECT_LT(s[0].kept.volume, 125);
  // A torus cut in half by the box's top face: still one closed genus-1 surface.
  const AnalyticLevelSet torus = make_level_set("torus");
  ScalarVolume half = sample_level_set(torus, 30);
  half.dims[2] = (half.dims[2] + 1) / 2;
  half.values.resize(static_cast<size_t>(half.count()));
  o.expect_genus = {1};
  load(half, o);
  // Nested isovalues cut by the border close in the padding ramp, further apart with more layers.
  o.expect_genus = {};
  o.expect_components = {};
  o.isos = {0, 0.2};
  double gap[2];
  for (int layers : {1, 4}) {
    o.pad_layers = layers;
    std::vector<IsoSurface> s2;
    load(half, o, &s2);
    double top[2] = {-INFINITY, -INFINITY};
    for (int q = 0; q < 2; ++q)
      for (const Vec3& p : s2[q].mesh.vertices) top[q] = std::max(top[q], p.z);
    gap[layers == 1 ? 0 : 1] = top[0] - top[1];
  }
  EXPECT_GT(gap[1], gap[0]);
}

TEST(LevelSetContour, ComponentOptionsKeepTheLargestAndDropSmallOnes) {
  // Three balls of radii 1.5, 1 and 0.6 (in samples of spacing 0.25).
  const auto f = [](const Vec3& p) {
    const double a = 1.5 - norm(p - Vec3{2, 2, 2}), b = 1 - norm(p - Vec3{5, 2, 2}), c = 0.6 - norm(p - Vec3{7, 2, 2});
    return std::fmax(a, std::fmax(b, c));
  };
  const ScalarVolume v = grid({33, 17, 17}, 0.25, f);
  LevelSetOptions o;
  o.isos = {0};
  std::vector<IsoSurface> s;
  load(v, o, &s);
  ASSERT_EQ(s[0].kept.components, 3);
  const int64_t all = s[0].kept.triangles, largest = s[0].kept.largest_component_triangles;
  o.keep_largest = true;
  load(v, o, &s);
  EXPECT_EQ(s[0].kept.components, 1);
  EXPECT_EQ(s[0].kept.triangles, largest);
  EXPECT_EQ(s[0].extracted.triangles, all);
  o.keep_largest = false;
  o.min_component_volume = 1.0;  // the smallest ball encloses about 0.9
  load(v, o, &s);
  EXPECT_EQ(s[0].kept.components, 2);
  o.min_component_volume = 0;
  o.min_component_triangles = largest;
  load(v, o, &s);
  EXPECT_EQ(s[0].kept.components, 1);
}

TEST(LevelSetContour, KnownTopologyMismatchIsANamedErrorSayingWhatWasFound) {
  const ScalarVolume v = sample_level_set(make_level_set("torus"), 24);
  LevelSetOptions o;
  o.isos = {0};
  o.expect_genus = {0};
  try {
    load(v, o);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::TopologyMismatch);
    EXPECT_NE(std::string(e.what()).find("found 1 components, genus 1"), std::string::npos) << e.what();
  }
  o.expect_genus = {1, 1};  // two expectations for one isovalue
  EXPECT_THROW(load(v, o), Error);
}

TEST(LevelSetContour, BadIsovaluesAndPaddingAreRefused) {
  const ScalarVolume v = sample_level_set(make_level_set("sphere"), 12);
  LevelSetOptions o;
  o.isos = {0, 0};
  EXPECT_THROW(extract_level_sets(v, o), Error);
  o.isos = {0};
  o.pad_value = 0.5;
  EXPECT_THROW(extract_level_sets(v, o), Error);
  o.pad_value.reset();
  o.isos = {100};  // no sample inside
  try {
    extract_level_sets(v, o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::EmptyInput);
  }
}

}  // namespace
}  // namespace hexref::testing
