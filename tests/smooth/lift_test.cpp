// The minimum's lift (smooth/quality_optimisation.h): where the sweeps have converged (a sweep moves nothing) the
// lift still raises the minimum; it never lowers it, never leaves a hex the certificate refuses, and keeps the
// pinned vertices; in the pipeline it runs after the crease fit on every bundled example.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "examples/generators.h"
#include "features/interface_quads.h"
#include "input/domain.h"
#include "input/load_input.h"
#include "octree/surface_index.h"
#include "io/surface_readers.h"
#include "pipeline/mesh_pipeline.h"
#include "quality/jacobian.h"
#include "quality/move_gate.h"
#include "smooth/quality_optimisation.h"
#include "support/test_support.h"

namespace hexref {
namespace {

// An n^3 grid of unit cubes over [0, n]^3 whose vertices are moved by up to `shake` in each coordinate that does
// not put them on a box face (a fixed pseudo-random sequence; box vertices stay on their planes, box corners
// where they are). Every hex stays valid (checked by the caller).
HexMesh shaken_grid(int n, double shake) {
  HexMesh m;
  uint32_t seed = 7;
  auto rnd = [&] { seed = seed * 1664525u + 1013904223u; return (seed >> 8) / double(1 << 24) - 0.5; };
  auto id = [&](int i, int j, int k) { return static_cast<uint32_t>((k * (n + 1) + j) * (n + 1) + i); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        auto moved = [&](int c) { return c + (c > 0 && c < n ? 2 * shake * rnd() : 0.0); };  // on the box's planes
        const double x = moved(i), y = moved(j), z = moved(k);
        m.vertices.push_back({x, y, z});
      }
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        m.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k), id(i, j, k + 1),
                           id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)});
        m.region.push_back(0);
      }
  return m;
}

bool every_hex_certified(const HexMesh& m) {
  for (const Hex& h : m.hexes)
    if (!hex_valid(m.vertices, h)) return false;
  return true;
}

// The lift's guarantees where the sweeps have converged (a sweep moved nothing) on a grid whose pinned box
// vertices hold distorted hexes: it never lowers the minimum, every hex stays certified, box vertices stay on
// their planes (sliding within their face or along their edge) and box corners stay.
TEST(Lift, NeverLowersTheMinimumAndKeepsTheBox) {
  const int n = 3;
  const Box3 domain{{0, 0, 0}, {double(n), double(n), double(n)}};
  HexMesh m = shaken_grid(n, 0.3);
  ASSERT_TRUE(every_hex_certified(m));
  std::vector<SurfaceObject> objects(1);  // a surface index is required; no vertex is on it
  objects[0].mesh = examples::box({0.1, 0.1, 0.1}, {0.2, 0.2, 0.2}, 1);
  const SurfaceIndex index(objects, {0}, domain, 4);
  const InterfaceSet iface = interface_quads(m, {0});
  OptimiseOptions sweeps;
  sweeps.sweeps = 100;    // to convergence: the last sweep kept no move
  sweeps.target = 0.999;  // above what either reaches: both work on every hex
  OptimiseStats os;
  optimise_worst_hexes(m, domain, iface, {}, index, sweeps, os);
  ASSERT_LT(os.sweeps_performed, 100);
  const HexMesh converged = m;
  LiftOptions lift;
  lift.target = sweeps.target;
  LiftStats ls;
  lift_minimum(m, domain, iface, {}, index, lift, ls);
  std::printf("shaken grid: minimum %.4f, after %d sweeps %.4f, after the lift (%d rounds, %lld moves) %.4f\n",
              os.min_scaled_jacobian_before, os.sweeps_performed, os.min_scaled_jacobian_after, ls.rounds_performed,
              static_cast<long long>(ls.moves_kept), ls.min_scaled_jacobian_after);
  EXPECT_DOUBLE_EQ(ls.min_scaled_jacobian_before, os.min_scaled_jacobian_after);
  EXPECT_GE(ls.min_scaled_jacobian_after, ls.min_scaled_jacobian_before);
  EXPECT_GT(ls.moves_kept, 0);  // it works on the plateau the sweeps left (measured: 3 moves)
  EXPECT_TRUE(every_hex_certified(m));
  int slid = 0;  // box vertices moved within their face or along their edge
  for (size_t v = 0; v < m.vertices.size(); ++v) {
    const Vec3& p = converged.vertices[v];
    for (int a = 0; a < 3; ++a)
      if (p[a] == 0 || p[a] == n) EXPECT_EQ(m.vertices[v][a], p[a]) << "vertex " << v << " left its box plane";
    slid += !(m.vertices[v] == p) && (p.x == 0 || p.y == 0 || p.z == 0 || p.x == n || p.y == n || p.z == n);
  }
  EXPECT_EQ(m.vertices[0], converged.vertices[0]);  // a box corner
  std::printf("box vertices slid: %d\n", slid);
}

TEST(Lift, OffLeavesTheMeshAlone) {
  const int n = 3;
  const Box3 domain{{0, 0, 0}, {double(n), double(n), double(n)}};
  HexMesh m = shaken_grid(n, 0.3);
  const HexMesh before = m;
  std::vector<SurfaceObject> objects(1);
  objects[0].mesh = examples::box({0.1, 0.1, 0.1}, {0.2, 0.2, 0.2}, 1);
  const SurfaceIndex index(objects, {0}, domain, 4);
  LiftOptions off;
  off.rounds = 0;
  LiftStats ls;
  lift_minimum(m, domain, interface_quads(m, {0}), {}, index, off, ls);
  EXPECT_EQ(ls.moves_kept, 0);
  for (size_t v = 0; v < m.vertices.size(); ++v) EXPECT_EQ(m.vertices[v], before.vertices[v]);
}

// The CLI's default domain (input/domain.h).
PipelineInput pipeline_input(const std::string& name, const SurfaceMesh& surface) {
  const LoadedInput loaded = prepare_objects({{name, surface}});
  return make_pipeline_input(loaded, choose_domain(loaded.objects, std::nullopt, 0.1));
}

TEST(Lift, BundledExamplesNeverLowerTheMinimumAndTheTorusRises) {
  for (const std::string& name : {"icosphere", "torus", "two-ellipsoids", "sharp-box"}) {
    SCOPED_TRACE(name);
    const PipelineInput in = pipeline_input(name, examples::example(name));
    MeshOptions o;
    o.levels = 5;
    const MeshResult r = run_mesh_pipeline(in, o, {});
    ASSERT_TRUE(r.ok());
    EXPECT_GE(r.lift.min_scaled_jacobian_after, r.lift.min_scaled_jacobian_before);
    EXPECT_GE(r.lift.min_scaled_jacobian_before, r.crease_fit.min_scaled_jacobian_after);
    EXPECT_EQ(r.min_scaled_jacobian, r.lift.min_scaled_jacobian_after);
    EXPECT_EQ(r.inverted, 0);
    if (name == std::string("torus")) EXPECT_GT(r.lift.min_scaled_jacobian_after, r.lift.min_scaled_jacobian_before);
  }
}

// The joint moves (LiftOptions::group_margin) start where the single moves stop, so the run without them is a
// prefix of the run with them: aiming higher than the default so that the single moves stop below the target, the
// minimum with joint moves is at least the minimum without, and on these two bundled examples higher (measured:
// torus 0.586 -> 0.653, two-ellipsoids 0.472 -> 0.569; icosphere and sharp-box rise too); every hex certified.
TEST(Lift, JointMovesRaiseWhereSingleMovesStop) {
  for (const std::string& name : {"torus", "two-ellipsoids"}) {
    SCOPED_TRACE(name);
    const PipelineInput in = pipeline_input(name, examples::example(name));
    MeshOptions o;
    o.levels = 4;
    o.optimise.target = 0.8;
    o.lift.rounds = 400;  // to convergence: the prefix argument needs the single moves to stop by themselves
    o.lift.group_margin = 0;
    const MeshResult alone = run_mesh_pipeline(in, o, {});
    o.lift.group_margin = LiftOptions{}.group_margin;
    const MeshResult both = run_mesh_pipeline(in, o, {});
    ASSERT_TRUE(alone.ok() && both.ok());
    ASSERT_LT(alone.lift.rounds_performed, o.lift.rounds);
    std::printf("%s level 4, target 0.8: single moves %.4f (%lld moves, %d rounds); with joint moves %.4f (%lld "
                "joint)\n", name.c_str(), alone.min_scaled_jacobian, static_cast<long long>(alone.lift.moves_kept),
                alone.lift.rounds_performed, both.min_scaled_jacobian,
                static_cast<long long>(both.lift.group_moves_kept));
    EXPECT_EQ(alone.lift.group_moves_kept, 0);
    EXPECT_GE(both.min_scaled_jacobian, alone.min_scaled_jacobian);
    EXPECT_GT(both.min_scaled_jacobian, alone.min_scaled_jacobian);
    EXPECT_EQ(both.inverted, 0);
  }
}

// The joint moves' last fallback puts the shape caps among the functions the ascent raises: on fandisk at level 6
// it finds moves there, and neither the condition number nor the edge ratio ends above the mesh's maxima before
// the lift (the gate's cap; the lift off gives the mesh the lift starts from).
TEST(Lift, JointMovesWithTheShapeCapsKeepThem) {
  const auto dir = testing::shared_meshes_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/data/meshes is not present";
  ReadNotes notes;
  const PipelineInput in = pipeline_input("fandisk", read_surface((dir / "fandisk.obj").string(), notes));
  MeshOptions o;
  o.levels = 6;
  o.lift.rounds = 0;
  const MeshResult before = run_mesh_pipeline(in, o, {});
  o.lift.rounds = LiftOptions{}.rounds;
  const MeshResult after = run_mesh_pipeline(in, o, {});
  ASSERT_TRUE(before.ok() && after.ok());
  const JacobianSummary b = summarize_jacobians(before.mesh), a = summarize_jacobians(after.mesh);
  std::printf("fandisk level 6: minimum %.4f -> %.4f (%lld joint moves, %lld with the caps); max condition %.2f -> "
              "%.2f, edge ratio %.2f -> %.2f\n", b.min_scaled_jacobian, a.min_scaled_jacobian,
              static_cast<long long>(after.lift.group_moves_kept), static_cast<long long>(after.lift.capped_moves_kept),
              b.max_condition, a.max_condition, b.max_edge_ratio, a.max_edge_ratio);
  EXPECT_GT(after.lift.capped_moves_kept, 0);
  EXPECT_GT(a.min_scaled_jacobian, b.min_scaled_jacobian);
  EXPECT_LE(a.max_condition, b.max_condition);
  EXPECT_LE(a.max_edge_ratio, b.max_edge_ratio);
  EXPECT_EQ(after.inverted, 0);
}

// Where the sweeps stall on a tie: openmeeg_brain at level 7, the worst hex a cut cell among cut cells (4 smooth
// interface corners). Measured: the 4 sweeps and the crease fit leave 0.1605 and the lift ends at the target 0.5
// (0.4532 before the joint moves); 100 sweeps without the lift end at 0.1611, each still moving something
// (spec/smoothing.md, S57++).
TEST(Lift, BrainLevel7RisesWhereTheSweepsStall) {
  const auto dir = testing::shared_meshes_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/data/meshes is not present";
  ReadNotes notes;
  const PipelineInput in = pipeline_input("openmeeg_brain", read_surface((dir / "openmeeg_brain.off").string(), notes));
  MeshOptions o;
  o.levels = 7;
  const MeshResult r = run_mesh_pipeline(in, o, {});
  ASSERT_TRUE(r.ok());
  std::printf("openmeeg_brain level 7: after the sweeps and the crease fit %.4f, after the lift %.4f (%lld moves in "
              "%d rounds)\n", r.lift.min_scaled_jacobian_before, r.lift.min_scaled_jacobian_after,
              static_cast<long long>(r.lift.moves_kept), r.lift.rounds_performed);
  EXPECT_GT(r.lift.min_scaled_jacobian_after, r.lift.min_scaled_jacobian_before + 0.1);
  EXPECT_EQ(r.min_scaled_jacobian, r.lift.min_scaled_jacobian_after);
  EXPECT_EQ(r.inverted, 0);
}

}  // namespace
}  // namespace hexref
