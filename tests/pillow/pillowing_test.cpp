// Pillowing (pillow/pillowing.h, spec/pillowing.md): one layer of hexes on each side of every interface, the
// interface's quads and topology kept, every hex certified valid, the other hexes' regions unchanged.
#include <gtest/gtest.h>

#include <map>
#include <optional>

#include "examples/generators.h"
#include "features/interface_quads.h"
#include "input/domain.h"
#include "input/load_input.h"
#include "pipeline/mesh_pipeline.h"
#include "quality/move_gate.h"
#include "subdivide/cell_tree.h"

namespace hexref {
namespace {

PipelineInput pipeline_input(const std::string& name) {
  const LoadedInput loaded = prepare_objects({{name, examples::example(name)}});
  return make_pipeline_input(loaded, choose_domain(loaded.objects, std::nullopt, 0.1));
}

MeshOptions unsmoothed(int levels, bool pillow) {
  MeshOptions o;
  o.levels = levels;
  o.smooth.steps = 0;
  o.optimise.sweeps = 0;
  o.lift.rounds = 0;
  o.features.enabled = false;
  o.pillow.enabled = pillow;
  return o;
}

std::map<int, int64_t> region_counts(const HexMesh& m) {
  std::map<int, int64_t> c;
  for (int32_t r : m.region) ++c[r];
  return c;
}

// On the unsmoothed final split: the layer is two hexes per interface quad, one on each side, each interface
// vertex gets two copies, every hex is certified valid and every invariant holds (I-IFACE: the same topology).
TEST(Pillowing, AddsOneLayerOnEachSideOfEveryInterface) {
  for (const std::string name : {"icosphere", "torus", "two-ellipsoids", "nested-spheres", "sharp-box"}) {
    SCOPED_TRACE(name);
    const PipelineInput in = pipeline_input(name);
    const MeshResult plain = run_mesh_pipeline(in, unsmoothed(4, false), {});
    const MeshResult pillowed = run_mesh_pipeline(in, unsmoothed(4, true), {});
    ASSERT_TRUE(plain.ok());
    ASSERT_TRUE(pillowed.ok());
    ASSERT_TRUE(pillowed.pillow.applied) << pillowed.pillow.not_applied_because;
    const InterfaceSet before = interface_quads(plain.mesh, plain.parent_region);
    const InterfaceSet after = interface_quads(pillowed.mesh, pillowed.parent_region);
    EXPECT_EQ(after.quads.size(), before.quads.size());
    EXPECT_EQ(pillowed.pillow.layer_hexes, int64_t(2 * before.quads.size()));
    EXPECT_EQ(pillowed.mesh.hexes.size(), plain.mesh.hexes.size() + 2 * before.quads.size());
    EXPECT_EQ(pillowed.mesh.vertices.size(), plain.mesh.vertices.size() + size_t(pillowed.pillow.copies));
    EXPECT_EQ(pillowed.pillow.copies, 2 * pillowed.pillow.interface_vertices);
    // The interface vertices keep their positions (the layer is made before any smoothing).
    for (const InterfaceQuad& q : after.quads)
      for (uint32_t v : q.v) {
        ASSERT_LT(v, plain.mesh.vertices.size());
        EXPECT_EQ(pillowed.mesh.vertices[v], plain.mesh.vertices[v]);
      }
    // Every interface vertex now belongs to layer hexes only, whose other 4 corners are copies.
    std::vector<char> on_interface(pillowed.mesh.vertices.size(), 0);
    for (const InterfaceQuad& q : after.quads)
      for (uint32_t v : q.v) on_interface[v] = 1;
    for (size_t e = 0; e < plain.mesh.hexes.size(); ++e)
      for (uint32_t v : pillowed.mesh.hexes[e]) EXPECT_FALSE(on_interface[v]) << "hex " << e;
    for (size_t e = plain.mesh.hexes.size(); e < pillowed.mesh.hexes.size(); ++e)
      for (int k = 0; k < 8; ++k) {
        const uint32_t v = pillowed.mesh.hexes[e][k];
        EXPECT_EQ(bool(on_interface[v]), k < 4) << "layer hex " << e << " corner " << k;
        if (k >= 4) EXPECT_GE(v, plain.mesh.vertices.size());
      }
    for (const Hex& h : pillowed.mesh.hexes) ASSERT_TRUE(hex_valid(pillowed.mesh.vertices, h));
    // The regions: each side gains one hex per quad.
    const auto a = region_counts(plain.mesh), b = region_counts(pillowed.mesh);
    int64_t gained = 0;
    for (const auto& [region, count] : b) gained += count - (a.count(region) ? a.at(region) : 0);
    EXPECT_EQ(gained, int64_t(2 * before.quads.size()));
    ASSERT_EQ(pillowed.interfaces.size(), plain.interfaces.size());
    for (size_t k = 0; k < plain.interfaces.size(); ++k) EXPECT_EQ(pillowed.interfaces[k].euler, plain.interfaces[k].euler);
  }
}

// One side only: one layer hex per interface quad, in that side's region; the other side's hexes keep the
// interface vertices.
TEST(Pillowing, OneSideGetsOneLayer) {
  const PipelineInput in = pipeline_input("two-ellipsoids");
  const MeshResult plain = run_mesh_pipeline(in, unsmoothed(4, false), {});
  const InterfaceSet quads = interface_quads(plain.mesh, plain.parent_region);
  for (const bool inside : {true, false}) {
    SCOPED_TRACE(inside ? "inside" : "outside");
    MeshOptions o = unsmoothed(4, true);
    o.pillow.inside = inside;
    o.pillow.outside = !inside;
    const MeshResult r = run_mesh_pipeline(in, o, {});
    ASSERT_TRUE(r.pillow.applied) << r.pillow.not_applied_because;
    EXPECT_TRUE(r.ok());
    EXPECT_EQ(r.pillow.copies, r.pillow.interface_vertices);
    ASSERT_EQ(r.mesh.hexes.size(), plain.mesh.hexes.size() + quads.quads.size());
    for (size_t i = 0; i < quads.quads.size(); ++i) {
      const InterfaceQuad& q = quads.quads[i];
      const int expected = inside ? q.object + 1 : plain.parent_region[q.object];
      EXPECT_EQ(r.mesh.region[plain.mesh.hexes.size() + i], expected);
    }
  }
}

// With the defaults after it (smoothing, optimisation, fits, lift), every invariant still holds.
TEST(Pillowing, TheDefaultsAfterItKeepEveryInvariant) {
  for (const std::string name : {"torus", "sharp-box"}) {
    SCOPED_TRACE(name);
    MeshOptions o;
    o.levels = 5;
    o.pillow.enabled = true;
    const MeshResult r = run_mesh_pipeline(pipeline_input(name), o, {});
    EXPECT_TRUE(r.pillow.applied) << r.pillow.not_applied_because;
    EXPECT_TRUE(r.ok());
    EXPECT_EQ(r.inverted, 0);
  }
}

// A mesh with hanging nodes is left as it is, and says why.
TEST(Pillowing, LeavesAMeshWithHangingNodesAlone) {
  MeshOptions o = unsmoothed(4, true);
  o.transitions = TransitionMode::Hanging;
  const MeshResult r = run_mesh_pipeline(pipeline_input("torus"), o, {});
  ASSERT_FALSE(r.mesh.hanging.empty());
  EXPECT_FALSE(r.pillow.applied);
  EXPECT_NE(r.pillow.not_applied_because.find("hanging"), std::string::npos);
  EXPECT_TRUE(r.ok());
}

}  // namespace
}  // namespace hexref
