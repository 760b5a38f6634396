// Meshing on hex scaffolds (issue 5 part 5) on random inputs:
//  - any valid scene (one shape, 2-3 disjoint ones, nested ones) meshed on a random skewed 2x2x2 block scaffold of
//    its domain (random inner vertices, block orientations and vertex ids) keeps every invariant of the full check;
//  - random side-by-side scenes meshed on their own Voronoi scaffold, when it builds (the site bound is kept low so
//    ctest stays fast; the refusal is then the named scaffold-failed) and its blocks pass I-SCAF-SJ after block
//    shaping (as the CLI requires), keep every invariant of the full check; meshed through the library's entry point
//    (pipeline/mesh_run.h), as `hexref mesh --scaffold voronoi` does. Scaffolds of more than kMaxMeshedBlocks
//    blocks are built, shaped and checked but not meshed here: measured, a 58-block scaffold (shaped from 0.000 to
//    0.208) meshed at block level 5, raised to 6 by an inverted cut piece: 15.4 M hexes in 188 s.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <memory>

#include "../tests/subdivide/block_scaffold.h"
#include "scaffold/block_quality.h"
#include "pipeline/mesh_run.h"
#include "scaffold/block_shaping.h"
#include "scaffold/build_scaffold.h"
#include "support/scene_gen.h"

namespace hexref::props {
namespace {

std::string failed(const MeshResult& r) {
  std::string out;
  for (const InvariantReport& inv : r.invariants)
    if (!inv.ok()) out += inv.id + " ";
  return out;
}

// The unit-box scaffold mapped onto the domain (scaling and translation keep every corner positive).
std::shared_ptr<HexScaffold> blocks_of(const Box3& domain, uint64_t seed, double skew) {
  auto s = std::make_shared<HexScaffold>(testing::skewed_blocks(seed, skew).scaffold);
  const Vec3 size = domain.size();
  for (Vec3& p : s->points) {
    Vec3 q = p;
    for (int a = 0; a < 3; ++a) q[a] = p[a] == 1 ? domain.hi[a] : domain.lo[a] + p[a] * size[a];  // box faces exact
    p = q;
  }
  return s;
}

RC_GTEST_PROP(ScaffoldMeshProperties, AnyValidSceneOnSkewedBlocksKeepsEveryInvariant, ()) {
  const Scene scene = *gen_valid();
  const uint64_t seed = *rc::gen::inRange<uint64_t>(1, 1000000);
  const double skew = *rc::gen::element(0.0, 0.06, 0.12);
  const LoadedInput input = prepare_objects(files_of(scene));
  const Box3 domain = default_domain(input);
  const Meshed m = mesh_scene(scene, CheckLevel::Full, &domain, -1, -1, blocks_of(domain, seed, skew));
  RC_TAG(scene.shapes.size());
  RC_ASSERT(m.result.scaffold_blocks == 8);
  RC_ASSERT(failed(m.result) == std::string());
  RC_ASSERT(m.result.inverted == 0);
}

constexpr size_t kMaxMeshedBlocks = 40;
constexpr size_t kMaxShapedBlocks = 150;

RC_GTEST_PROP(ScaffoldMeshProperties, SideBySideScenesOnTheirVoronoiScaffoldKeepEveryInvariant, ()) {
  const Scene scene = *gen_disjoint();
  const LoadedInput input = prepare_objects(files_of(scene));
  const Box3 domain = default_domain(input);
  scaffold::ScaffoldOptions options;
  options.max_sites = 24;
  scaffold::VoronoiScaffold v;
  try {
    v = scaffold::build_voronoi_scaffold(input.objects, domain, options);
  } catch (const Error& e) {
    RC_ASSERT(e.kind() == ErrorKind::ScaffoldFailed);
    RC_TAG("scaffold refused");
    return;
  }
  RC_ASSERT(v.ok());
  if (v.scaffold.hexes.size() > kMaxShapedBlocks) {  // shaping dominates the time (BlockShaping.* cover it)
    RC_TAG("built, too many blocks to shape here");
    return;
  }
  if (v.scaffold.hexes.size() > kMaxMeshedBlocks) {
    const scaffold::MeshingBlocks blocks = scaffold::meshing_blocks(v.scaffold, domain);
    RC_ASSERT(blocks.rounded_jacobians.ok());
    RC_ASSERT(blocks.shaped_jacobians.ok());
    RC_TAG("built and shaped, too many blocks to mesh here");
    return;
  }
  // Meshed the way `hexref mesh --scaffold voronoi` does (pipeline/mesh_run.h): the scaffold built again (the same,
  // deterministically), rounded, shaped, certified, then subdivided.
  MeshSource source;
  source.surfaces = files_of(scene);
  MeshRunOptions o;
  o.domain = domain;
  o.scaffold = ScaffoldChoice::Voronoi;
  o.mesh.levels = effective_levels(scene, domain.longest_side());
  o.mesh.split = scene.split;
  o.mesh.check = CheckLevel::Full;
  MeshRunResult run;
  try {
    run = run_mesh(std::move(source), o);
  } catch (const Error& e) {
    // Only I-SCAF-SJ may refuse a scaffold that built (the CLI refuses it too; auto: the cuboid instead).
    RC_ASSERT(e.kind() == ErrorKind::ScaffoldFailed);
    RC_ASSERT(std::string(e.what()).find("I-SCAF-SJ") != std::string::npos);
    RC_TAG("blocks too flat (I-SCAF-SJ)");
    return;
  }
  if (run.report["scaffold"]["block_shaping"]["blocks_below_target_before"].get<int>() > 0) RC_TAG("shaped");
  RC_TAG("meshed");
  const MeshResult& r = run.mesh;
  RC_LOG() << "inverted pieces " << r.final_split.inverted_pieces << ", levels raised " << r.levels_raised << " ("
           << r.raise_reason << "), smoothing min SJ before " << r.smoothing.min_scaled_jacobian_before << ", blocks "
           << r.scaffold_blocks << ", block levels " << r.block_levels << ", inverted " << r.inverted << "\n";
  RC_ASSERT(r.scaffold_blocks == static_cast<int>(v.scaffold.hexes.size()));
  RC_ASSERT(failed(r) == std::string());
  RC_ASSERT(r.inverted == 0);
}

}  // namespace
}  // namespace hexref::props
