// Exodus II output (io/hex_format_exodus.cpp) and the sets it carries (io/mesh_sets.h). The file is read back by
// readers hexref did not write: VTK's vtkExodusIIReader (python3-vtk9) for blocks, side sets, node sets,
// coordinates and the level variable, and meshio (python3-meshio) for blocks, node sets and coordinates. The side
// sets' quads are the ones VTK derives from (element, side number) with its own HEX8 side table, so comparing
// them with hexref's faces checks the side numbering, and the blocks' connectivity checks the node order.
#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <tuple>

#include "io/mesh_sets.h"
#include "io_hex/io_hex_support.h"
#include "support/test_support.h"

namespace hexref::testing {
namespace {

namespace fs = std::filesystem;

// Orientation-preserving relabellings of a hex (new corner k is old corner p[k]): a quarter turn about z and a
// half turn about x, so that box and interface faces fall on every local face and side number.
constexpr Hex kTurnZ = {1, 2, 3, 0, 5, 6, 7, 4}, kTurnX = {7, 6, 5, 4, 3, 2, 1, 0};

// An n^3 grid of cubes with thirds, sevenths and elevenths for coordinates (17 digits, box planes exact), the
// central 2^3 block object 1, the far corner hex object 2; level (i + j + k) % 3; hexes relabelled by h % 3.
HexMesh objects_grid(int n = 4) {
  HexMesh m;
  auto id = [n](int i, int j, int k) { return uint32_t((k * (n + 1) + j) * (n + 1) + i); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) m.vertices.push_back({i / 3.0, j / 7.0, k / 11.0});
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Hex h = {id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k), id(i, j, k + 1),
                       id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)};
        const Hex* turn = m.hexes.size() % 3 == 1 ? &kTurnZ : m.hexes.size() % 3 == 2 ? &kTurnX : nullptr;
        Hex t = h;
        if (turn)
          for (int c = 0; c < 8; ++c) t[c] = h[(*turn)[c]];
        m.hexes.push_back(t);
        const bool centre = i >= 1 && i <= 2 && j >= 1 && j <= 2 && k >= 1 && k <= 2;
        m.region.push_back(centre ? 1 : (i == n - 1 && j == n - 1 && k == n - 1) ? 2 : 0);
        m.level.push_back((i + j + k) % 3);
      }
  return m;
}

// One coarse cube [0,2]^3 (exterior) beside four unit cubes (object 1) on its x = 2 face, with the face's
// hanging centre and edge midpoints declared.
HexMesh hanging_pair() {
  HexMesh m;
  std::map<std::array<int, 3>, uint32_t> ids;
  auto v = [&](int x, int y, int z) {
    auto [it, added] = ids.insert({{x, y, z}, uint32_t(m.vertices.size())});
    if (added) m.vertices.push_back({double(x), double(y), double(z)});
    return it->second;
  };
  auto cube = [&](int x, int y, int z, int s) {
    return Hex{v(x, y, z), v(x + s, y, z), v(x + s, y + s, z), v(x, y + s, z),
               v(x, y, z + s), v(x + s, y, z + s), v(x + s, y + s, z + s), v(x, y + s, z + s)};
  };
  m.hexes.push_back(cube(0, 0, 0, 2));
  m.region.push_back(0);
  for (int y = 0; y < 2; ++y)
    for (int z = 0; z < 2; ++z) m.hexes.push_back(cube(2, y, z, 1)), m.region.push_back(1);
  m.hanging.push_back({v(2, 1, 1), 4, {v(2, 0, 0), v(2, 2, 0), v(2, 2, 2), v(2, 0, 2)}});
  m.hanging.push_back({v(2, 1, 0), 2, {v(2, 0, 0), v(2, 2, 0), 0, 0}});
  m.hanging.push_back({v(2, 2, 1), 2, {v(2, 2, 0), v(2, 2, 2), 0, 0}});
  m.hanging.push_back({v(2, 1, 2), 2, {v(2, 2, 2), v(2, 0, 2), 0, 0}});
  m.hanging.push_back({v(2, 0, 1), 2, {v(2, 0, 2), v(2, 0, 0), 0, 0}});
  return m;
}

std::map<std::string, size_t> side_counts(const MeshSets& s) {
  std::map<std::string, size_t> out;
  for (const SideSet& x : s.side_sets) out[x.name] = x.sides.size();
  return out;
}

std::map<std::string, size_t> node_counts(const MeshSets& s) {
  std::map<std::string, size_t> out;
  for (const NodeSet& x : s.node_sets) out[x.name] = x.nodes.size();
  return out;
}

TEST(HexIoExodusSets, BoxFacesAndBothSidesOfEveryInterface) {
  const MeshSets s = mesh_sets(objects_grid());
  EXPECT_EQ(s.regions, (std::vector<int32_t>{0, 1, 2}));
  const std::map<std::string, size_t> sides = {
      {"box_xmin", 16}, {"box_xmax", 16}, {"box_ymin", 16}, {"box_ymax", 16}, {"box_zmin", 16}, {"box_zmax", 16},
      {"exterior_to_object_1", 24}, {"object_1_to_exterior", 24}, {"exterior_to_object_2", 3}, {"object_2_to_exterior", 3}};
  EXPECT_EQ(side_counts(s), sides);
  const std::map<std::string, size_t> nodes = {{"box_xmin", 25}, {"box_xmax", 25}, {"box_ymin", 25}, {"box_ymax", 25},
                                               {"box_zmin", 25}, {"box_zmax", 25}, {"exterior_and_object_1", 26},
                                               {"exterior_and_object_2", 7}};
  EXPECT_EQ(node_counts(s), nodes);
  EXPECT_EQ(s.side_sets[0].name, "box_xmin");  // box faces first, then interfaces by region pair
  EXPECT_EQ(s.side_sets.back().name, "object_2_to_exterior");
}

TEST(HexIoExodusSets, HangingFaceIsOneCoarseSideAndFourFineSides) {
  const HexMesh m = hanging_pair();
  const MeshSets s = mesh_sets(m);
  const std::map<std::string, size_t> sides = {{"box_xmin", 1}, {"box_xmax", 4}, {"box_ymin", 3}, {"box_ymax", 3},
                                               {"box_zmin", 3}, {"box_zmax", 3}, {"exterior_to_object_1", 1},
                                               {"object_1_to_exterior", 4}};
  EXPECT_EQ(side_counts(s), sides);
  EXPECT_EQ(node_counts(s).at("exterior_and_object_1"), 9u);  // the coarse face's 4 corners and its 5 hanging nodes
  for (const SideSet& x : s.side_sets)
    if (x.name == "exterior_to_object_1") EXPECT_EQ(x.sides, (std::vector<HexSide>{{0, 3}}));  // the coarse x = 2 face
}

TEST(HexIoExodusSets, MeshWithoutRegionsIsOneBlock) {
  HexMesh m = objects_grid(2);
  m.region.clear();
  const MeshSets s = mesh_sets(m);
  EXPECT_EQ(s.regions, (std::vector<int32_t>{0}));
  EXPECT_EQ(region_set_name(m, 0), "hexes");
  EXPECT_EQ(side_counts(s).size(), 6u);  // the box faces only
}

nlohmann::json describe(const fs::path& dir, const std::string& path, const std::string& reader) {
  const std::string out = run_python(dir, read_text(source_dir() / "tests/io_hex/exodus_describe.py"), {path, reader});
  const size_t at = out.rfind("JSON");
  if (at == std::string::npos) {
    ADD_FAILURE() << reader << " could not read " << path << ":\n" << out;
    return nlohmann::json::object();
  }
  return nlohmann::json::parse(out.substr(at + 4));
}

// A quad's node ids turned so that the smallest comes first (the direction, hence the normal, is kept).
std::vector<int> canonical(std::vector<int> q) {
  std::rotate(q.begin(), std::min_element(q.begin(), q.end()), q.end());
  return q;
}

bool exodus_built() { return hex_format_writable("exo"); }

TEST(HexIoExodus, VtkReadsBlocksSidesNodesCoordinatesAndLevels) {
  if (!exodus_built()) GTEST_SKIP() << "built without Exodus II (libexodusii-dev, HEXREF_EXODUS)";
  if (!have_python_module("vtk")) GTEST_SKIP() << "VTK is not importable by /usr/bin/python3 (apt install python3-vtk9)";
  const HexMesh m = objects_grid();
  const fs::path dir = scratch_dir("exodus-vtk");
  const std::string path = (dir / "grid.exo").string();
  write_hex_mesh(path, m);
  const nlohmann::json d = describe(dir, path, "vtk");
  ASSERT_TRUE(d.contains("blocks"));

  // Blocks: one per region, named, in region order; every cell a VTK hexahedron with the hex's own node order.
  const char* kNames[] = {"exterior", "object_1", "object_2"};
  ASSERT_EQ(d["blocks"].size(), 3u);
  for (int r = 0; r < 3; ++r) {
    SCOPED_TRACE(kNames[r]);
    const nlohmann::json& b = d["blocks"][kNames[r]];
    EXPECT_EQ(b["cell_types"], nlohmann::json::array({12}));
    const std::vector<int> elements = b["elements"].get<std::vector<int>>();
    const auto conn = b["connectivity"].get<std::vector<std::vector<int>>>();
    const auto level = b["level"].get<std::vector<double>>();
    ASSERT_EQ(conn.size(), elements.size());
    ASSERT_EQ(level.size(), elements.size());
    size_t count = 0;
    for (size_t h = 0; h < m.hexes.size(); ++h) count += m.region[h] == r;
    EXPECT_EQ(elements.size(), count);
    for (size_t c = 0; c < elements.size(); ++c) {
      const size_t h = size_t(elements[c] - 1);  // the element number map gives the hex
      ASSERT_LT(h, m.hexes.size());
      EXPECT_EQ(m.region[h], r);
      std::vector<int> want;
      for (uint32_t v : m.hexes[h]) want.push_back(int(v) + 1);
      EXPECT_EQ(conn[c], want) << "hex " << h;
      EXPECT_EQ(level[c], m.level[h]) << "hex " << h;
    }
  }
  // Coordinates: VTK 9.1's reader hands them out as float (vtkPoints of VTK_FLOAT), so the doubles rounded to
  // float, exactly; meshio's test below sees the doubles bit for bit.
  ASSERT_EQ(d["points"].size(), m.vertices.size());
  for (size_t i = 0; i < m.vertices.size(); ++i) {
    const auto p = d["points"][std::to_string(i + 1)].get<std::vector<double>>();
    for (int k = 0; k < 3; ++k) ASSERT_EQ(p[size_t(k)], double(float(m.vertices[i][k]))) << "node " << i + 1;
  }
  // Side sets: VTK's quads from (element, side number) are hexref's faces, outward (same cyclic order). VTK names
  // the element by its number-map id - 1 (the hex) and the side by its own hexahedron face numbering.
  constexpr int kVtkFace[6] = {4, 5, 2, 1, 3, 0};  // kHexFaces index -> vtkHexahedron face
  const MeshSets sets = mesh_sets(m);
  ASSERT_EQ(d["side_sets"].size(), sets.side_sets.size());
  for (const SideSet& s : sets.side_sets) {
    SCOPED_TRACE(s.name);
    ASSERT_TRUE(d["side_sets"].contains(s.name));
    const nlohmann::json& got = d["side_sets"][s.name];
    std::multiset<std::tuple<int, int, std::vector<int>>> want, have;
    for (const HexSide& x : s.sides) {
      std::vector<int> q;
      for (int k : kHexFaces[x.face]) q.push_back(int(m.hexes[x.hex][k]) + 1);
      want.insert({int(x.hex), kVtkFace[x.face], canonical(q)});
    }
    const auto element = got["element"].get<std::vector<int>>();
    const auto side = got["side"].get<std::vector<int>>();
    const auto quads = got["quads"].get<std::vector<std::vector<int>>>();
    ASSERT_EQ(element.size(), quads.size());
    ASSERT_EQ(side.size(), quads.size());
    for (size_t c = 0; c < quads.size(); ++c) have.insert({element[c], side[c], canonical(quads[c])});
    EXPECT_EQ(have, want);
  }
  // Node sets.
  ASSERT_EQ(d["node_sets"].size(), sets.node_sets.size());
  for (const NodeSet& s : sets.node_sets) {
    std::vector<int> want;
    for (uint32_t v : s.nodes) want.push_back(int(v) + 1);
    EXPECT_EQ(d["node_sets"][s.name].get<std::vector<int>>(), want) << s.name;
  }
}

TEST(HexIoExodus, MeshioReadsBlocksNodeSetsAndCoordinates) {
  if (!exodus_built()) GTEST_SKIP() << "built without Exodus II (libexodusii-dev, HEXREF_EXODUS)";
  if (!have_python_module("meshio")) GTEST_SKIP() << "meshio is not importable by /usr/bin/python3 (apt install python3-meshio)";
  const HexMesh m = objects_grid();
  const fs::path dir = scratch_dir("exodus-meshio");
  const std::string path = (dir / "grid.e").string();  // the short extension too
  write_hex_mesh(path, m);
  const nlohmann::json d = describe(dir, path, "meshio");
  ASSERT_TRUE(d.contains("cells"));
  ASSERT_EQ(d["points"].size(), m.vertices.size());
  for (size_t i = 0; i < m.vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) ASSERT_TRUE(same_bits(d["points"][i][k].get<double>(), m.vertices[i][k])) << i;
  ASSERT_EQ(d["cells"].size(), 3u);  // blocks in region order, hexes ascending inside each
  for (int r = 0; r < 3; ++r) {
    EXPECT_EQ(d["cells"][r][0], "hexahedron");
    std::vector<std::vector<int>> want;
    std::vector<double> level;
    for (size_t h = 0; h < m.hexes.size(); ++h)
      if (m.region[h] == r) {
        want.push_back(std::vector<int>(m.hexes[h].begin(), m.hexes[h].end()));
        level.push_back(m.level[h]);
      }
    EXPECT_EQ(d["cells"][r][1].get<std::vector<std::vector<int>>>(), want) << "region " << r;
    EXPECT_EQ(d["level"][r].get<std::vector<double>>(), level) << "region " << r;
  }
  for (const NodeSet& s : mesh_sets(m).node_sets)
    EXPECT_EQ(d["point_sets"][s.name].get<std::vector<uint32_t>>(), s.nodes) << s.name;
}

TEST(HexIoExodus, SameMeshSameBytesAndNotReadBack) {
  if (!exodus_built()) GTEST_SKIP() << "built without Exodus II (libexodusii-dev, HEXREF_EXODUS)";
  const fs::path dir = scratch_dir("exodus-bytes");
  const HexMesh m = hanging_pair();
  write_hex_mesh((dir / "a.exo").string(), m);
  write_hex_mesh((dir / "b.exo").string(), m);
  EXPECT_EQ(read_text(dir / "a.exo"), read_text(dir / "b.exo"));
  EXPECT_TRUE(fs::exists(dir / "a.exo.hanging.txt"));  // Exodus has no constraints: the sidecar, as for .vtu
  expect_error(ErrorKind::UnsupportedFormat, [&] { read_hex_mesh((dir / "a.exo").string()); }, "read .exo");
  // A failed write leaves nothing: not the target, not the temporary.
  const fs::path missing = dir / "no-such-folder" / "c.exo";
  expect_error(ErrorKind::WriteFailed, [&] { write_hex_mesh(missing.string(), m); }, "missing folder");
  EXPECT_EQ(folder_entries(dir), (std::vector<std::string>{"a.exo", "a.exo.hanging.txt", "b.exo", "b.exo.hanging.txt"}));
}

TEST(HexIoExodus, RefusedByNameWhenNotBuiltIn) {
  if (exodus_built()) GTEST_SKIP() << "this build writes Exodus II (the refusal is for builds without it)";
  const fs::path dir = scratch_dir("exodus-missing");
  Error e = expect_error(ErrorKind::BadOption, [&] { write_hex_mesh((dir / "a.exo").string(), objects_grid(2)); }, ".exo");
  EXPECT_NE(std::string(e.what()).find("libexodusii-dev"), std::string::npos) << e.what();
  EXPECT_TRUE(folder_entries(dir).empty());
}

}  // namespace
}  // namespace hexref::testing
