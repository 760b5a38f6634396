// Parts thinner than a cell (subdivide/thin_parts.h, spec/subdivision.md "Thin parts"): a square frame whose hole
// is closed by a membrane (one solid, genus 0) with the membrane between two planes of leaf corners. No corner
// samples the membrane, so the interface has a hole there: a torus (one handle too many), as the skull's temporal
// walls at levels 6 to 9. The run reports the thin edges where the membrane is and the thin-part repair snaps
// corners into it, which restores the sphere's topology.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>

#include "input/domain.h"
#include "input/load_input.h"
#include "io/surface_writers.h"
#include "pipeline/mesh_pipeline.h"
#include "pipeline_support.h"

namespace hexref {
namespace {

constexpr int kLevels = 4;
constexpr double kHole = 0.25, kHeight = 0.36;  // frame [0,1]^2 x [0, kHeight], hole (kHole, 1 - kHole)^2

// The boundary of a union of boxes of a 3x3x3 rectilinear grid, outward, two triangles per cell face.
SurfaceMesh grid_solid(const std::array<double, 4>& xs, const std::array<double, 4>& ys, const std::array<double, 4>& zs,
                       const std::function<bool(int, int, int)>& filled) {
  SurfaceMesh m;
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) m.vertices.push_back({xs[i], ys[j], zs[k]});
  auto id = [](int i, int j, int k) { return static_cast<uint32_t>(i + 4 * j + 16 * k); };
  auto in = [&](int i, int j, int k) { return i >= 0 && j >= 0 && k >= 0 && i < 3 && j < 3 && k < 3 && filled(i, j, k); };
  auto quad = [&](uint32_t a, uint32_t b, uint32_t c, uint32_t d) {  // counter-clockwise seen from outside
    m.triangles.push_back({a, b, c});
    m.triangles.push_back({a, c, d});
  };
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) {
        if (!in(i, j, k)) continue;
        if (!in(i - 1, j, k)) quad(id(i, j, k), id(i, j, k + 1), id(i, j + 1, k + 1), id(i, j + 1, k));
        if (!in(i + 1, j, k)) quad(id(i + 1, j, k), id(i + 1, j + 1, k), id(i + 1, j + 1, k + 1), id(i + 1, j, k + 1));
        if (!in(i, j - 1, k)) quad(id(i, j, k), id(i + 1, j, k), id(i + 1, j, k + 1), id(i, j, k + 1));
        if (!in(i, j + 1, k)) quad(id(i, j + 1, k), id(i, j + 1, k + 1), id(i + 1, j + 1, k + 1), id(i + 1, j + 1, k));
        if (!in(i, j, k - 1)) quad(id(i, j, k), id(i, j + 1, k), id(i + 1, j + 1, k), id(i + 1, j, k));
        if (!in(i, j, k + 1)) quad(id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1));
      }
  return m;
}

struct Membrane {
  double lo = 0, hi = 0;  // its z range
  PipelineInput input;
};

// The framed membrane; `cells` is its thickness in leaf cells of kLevels, its middle `offset` leaf cells above a
// plane of corners (0.5 and a thickness below 1: between two planes; 0.25: also between two planes one level deeper).
Membrane framed_membrane(double cells, double offset = 0.5) {
  const std::array<double, 4> xy = {0, kHole, 1 - kHole, 1};
  auto frame_or_membrane = [](int i, int j, int k) { return !(i == 1 && j == 1) || k == 1; };
  // The domain depends on the frame's bounding box only, so the membrane can be placed on its lattice.
  const SurfaceMesh frame = grid_solid(xy, xy, {0, kHeight / 3, 2 * kHeight / 3, kHeight}, frame_or_membrane);
  const LoadedInput bare = prepare_objects({{"frame", frame}});
  const Box3 domain = cube_around(domain_from_margin(bare.objects, 0.1));
  const double leaf = domain.size().z / (1 << (kLevels - 1));
  const double plane = domain.lo.z + std::round((0.5 * kHeight - domain.lo.z) / leaf) * leaf;  // a corner plane
  Membrane m;
  const double middle = plane + offset * leaf;
  m.lo = middle - 0.5 * cells * leaf;
  m.hi = middle + 0.5 * cells * leaf;
  m.input = make_pipeline_input(prepare_objects({{"framed-membrane", grid_solid(xy, xy, {0, m.lo, m.hi, kHeight}, frame_or_membrane)}}),
                                domain);
  return m;
}

MeshOptions options(bool repair) {
  MeshOptions o;
  o.levels = kLevels;
  o.extra_levels = 0;  // the deepest level is the first: the thin parts are looked at there
  o.smooth.steps = 0;
  o.optimise.sweeps = 0;
  o.features.enabled = false;
  o.thin_part_repair = repair;
  return o;
}

bool interface_ok(const MeshResult& r) {
  for (const InvariantReport& i : r.invariants)
    if (i.id == "I-IFACE") return i.ok();
  ADD_FAILURE() << "no I-IFACE report";
  return false;
}

TEST(ThinParts, TheMissedMembraneIsAHoleAndIsReported) {
  const Membrane m = framed_membrane(0.1);
  ASSERT_EQ(m.input.euler, std::vector<int64_t>{2});
  const MeshResult r = run_mesh_pipeline(m.input, options(false), {});
  EXPECT_FALSE(interface_ok(r));
  ASSERT_EQ(r.interfaces.size(), 1u);
  EXPECT_EQ(r.interfaces[0].euler, 0);  // a torus: the frame without its membrane
  ASSERT_TRUE(r.thin_parts.diagnosed);
  EXPECT_TRUE(r.thin_parts.attempts.empty());
  EXPECT_GT(r.thin_parts.wall_edges, 0);
  ASSERT_FALSE(r.thin_parts.spots.empty());
  // The narrowest spot is the membrane: a wall, inside the hole, crossed straight by a vertical edge.
  const ThinSpot& s = r.thin_parts.spots[0];
  EXPECT_TRUE(s.wall);
  EXPECT_GT(s.at.x, kHole);
  EXPECT_LT(s.at.x, 1 - kHole);
  EXPECT_GT(s.at.y, kHole);
  EXPECT_LT(s.at.y, 1 - kHole);
  EXPECT_GE(s.at.z, m.lo);
  EXPECT_LE(s.at.z, m.hi);
  EXPECT_NEAR(s.width, m.hi - m.lo, 1e-9);
  EXPECT_LT(s.width, r.thin_parts.leaf_edge);
}

TEST(ThinParts, TheRepairSnapsCornersIntoTheMembrane) {
  const MeshResult r = run_mesh_pipeline(framed_membrane(0.1).input, options(true), {});
  EXPECT_TRUE(interface_ok(r));
  EXPECT_TRUE(r.ok());  // no inverted hex either
  ASSERT_EQ(r.interfaces.size(), 1u);
  EXPECT_EQ(r.interfaces[0].euler, 2);
  EXPECT_EQ(r.interfaces[0].components, 1);
  ASSERT_TRUE(r.thin_parts.diagnosed);
  EXPECT_TRUE(r.thin_parts.repaired);
  ASSERT_EQ(r.thin_parts.attempts.size(), 1u);
  EXPECT_TRUE(r.thin_parts.attempts[0].walls);
  EXPECT_TRUE(r.thin_parts.attempts[0].kept);
  EXPECT_GT(r.thin_parts.attempts[0].snapped, 0);
  EXPECT_EQ(r.final_split.thin_part_snaps, r.thin_parts.attempts[0].snapped);
}

TEST(ThinParts, ARunWhoseTopologyMatchesIsNotDiagnosed) {
  // A membrane two cells thick has corners inside it: nothing is missed, nothing is snapped.
  const MeshResult r = run_mesh_pipeline(framed_membrane(2, 0).input, options(true), {});
  EXPECT_TRUE(interface_ok(r));
  EXPECT_FALSE(r.thin_parts.diagnosed);
  EXPECT_EQ(r.final_split.thin_part_snaps, 0);
}

// The membrane is missed at kLevels and one level deeper. With half the snap band, its corners one level deeper are
// too far from it to snap (0.2 leaf cells of kLevels against 0.125), those at kLevels are not (against 0.25): the
// repair fails at the deepest level and the run goes back to the shallower one, where it succeeds.
TEST(ThinParts, AFailedRepairAtTheDeepestLevelGoesBackToAShallowerOne) {
  const Membrane m = framed_membrane(0.1, 0.25);
  MeshOptions o = options(true);
  o.extra_levels = 1;
  o.snap_factor = 0.5;
  const MeshResult r = run_mesh_pipeline(m.input, o, {});
  EXPECT_TRUE(interface_ok(r));
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.tolerance.levels, kLevels);
  EXPECT_EQ(r.levels_raised, 0);
  EXPECT_TRUE(r.thin_parts.repaired);
  ASSERT_GE(r.thin_parts.attempts.size(), 2u);
  EXPECT_EQ(r.thin_parts.attempts.front().levels, kLevels + 1);
  EXPECT_FALSE(r.thin_parts.attempts.front().kept);
  EXPECT_EQ(r.thin_parts.attempts.back().levels, kLevels);
  EXPECT_TRUE(r.thin_parts.attempts.back().kept);
  EXPECT_NE(r.raise_reason.find("restored the topology at " + std::to_string(kLevels)), std::string::npos) << r.raise_reason;
}

// When no level's repair succeeds, the result is the deepest level's mesh, as without the repair.
TEST(ThinParts, WhenNoRepairSucceedsTheDeepestAttemptStays) {
  const Membrane m = framed_membrane(0.1, 0.25);
  MeshOptions o = options(true);
  o.extra_levels = 1;
  o.snap_factor = 0.1;  // no corner is this close to the membrane at either level
  const MeshResult repaired = run_mesh_pipeline(m.input, o, {});
  o.thin_part_repair = false;
  const MeshResult plain = run_mesh_pipeline(m.input, o, {});
  EXPECT_FALSE(interface_ok(repaired));
  EXPECT_FALSE(repaired.thin_parts.repaired);
  EXPECT_EQ(repaired.thin_parts.attempts.size(), 2u);  // walls at both levels
  EXPECT_EQ(repaired.tolerance.levels, kLevels + 1);
  EXPECT_EQ(repaired.tolerance.levels, plain.tolerance.levels);
  EXPECT_EQ(repaired.mesh.hexes, plain.mesh.hexes);
  EXPECT_EQ(repaired.mesh.vertices, plain.mesh.vertices);
  ASSERT_EQ(repaired.interfaces.size(), 1u);
  EXPECT_EQ(repaired.interfaces[0].euler, plain.interfaces[0].euler);
}

TEST(ThinParts, TheCliReportsTheSpotsAndTheRepair) {
  const auto dir = testing::scratch_dir("thin_parts_cli");
  const Membrane m = framed_membrane(0.1);
  const std::string surface = (dir / "framed-membrane.off").string();
  write_surface(surface, m.input.objects[0].mesh);  // the CLI's default domain is the test's: cube_around, margin 0.1
  const std::vector<std::string> common = {"--levels", std::to_string(kLevels), "--extra-levels", "0", "--smooth", "0"};
  auto with = [&](std::vector<std::string> extra) {
    extra.insert(extra.begin(), common.begin(), common.end());
    return extra;
  };
  const testing::MeshRun repaired = testing::mesh_run({surface}, dir / "repaired.vtu", with({}));
  EXPECT_EQ(repaired.result.exit_code, 0) << repaired.result.output;
  ASSERT_TRUE(repaired.report.contains("thin_parts")) << repaired.report.dump(2);
  EXPECT_TRUE(repaired.report["thin_parts"]["repaired"].get<bool>());
  EXPECT_EQ(repaired.report["thin_parts"]["spots"][0]["kind"], "wall");
  EXPECT_NE(repaired.result.output.find("restored the topology (kept)"), std::string::npos) << repaired.result.output;
  const testing::MeshRun kept_hole = testing::mesh_run({surface}, dir / "hole.vtu", with({"--no-thin-part-repair"}));
  EXPECT_EQ(kept_hole.result.exit_code, 1) << kept_hole.result.output;
  ASSERT_TRUE(kept_hole.report.contains("thin_parts"));
  EXPECT_FALSE(kept_hole.report["thin_parts"]["repaired"].get<bool>());
  EXPECT_NE(kept_hole.result.output.find("thinner than a cell"), std::string::npos) << kept_hole.result.output;
}

// The snapped corners are 0.45 leaf cells from the membrane and their cut points up to a clamped cut beyond them:
// the membrane's one-cell piece lies up to 1.3 tau_r from it, and its interface vertices cannot move alone
// towards it without inverting a hex of the piece (the skull's temporal walls at 8 levels). The distance fit's
// group moves (smooth/distance_fit.h) carry the piece with them; the rest of the pipeline is the default one.
TEST(ThinParts, TheDistanceFitCarriesTheSnappedPieceWithinTheTolerance) {
  const Membrane m = framed_membrane(0.1);
  MeshOptions o;
  o.levels = kLevels;
  o.extra_levels = 0;
  o.distance_fit.group_moves = false;
  const MeshResult alone = run_mesh_pipeline(m.input, o, {});
  o.distance_fit.group_moves = true;
  const MeshResult carried = run_mesh_pipeline(m.input, o, {});
  ASSERT_TRUE(alone.thin_parts.repaired);
  ASSERT_TRUE(carried.thin_parts.repaired);
  const double tau = carried.tolerance.rounded;
  EXPECT_GT(alone.max_distance_mesh_to_surface, tau);  // the mechanism: single-vertex moves leave them beyond
  EXPECT_GT(alone.distance_fit.far_after, 0);
  EXPECT_LE(carried.max_distance_mesh_to_surface, tau);
  EXPECT_EQ(carried.distance_fit.far_after, 0);
  EXPECT_GT(carried.distance_fit.moves_group, 0);
  EXPECT_LE(carried.max_distance_surface_to_mesh, 2 * tau);
  EXPECT_TRUE(carried.ok());  // every default invariant, no inverted hex
  EXPECT_TRUE(interface_ok(carried));
  EXPECT_GE(carried.min_scaled_jacobian, std::min(alone.min_scaled_jacobian, o.smooth.min_quality));
}

}  // namespace
}  // namespace hexref

