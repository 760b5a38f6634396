// Interoperability with meshio (Debian python3-meshio at /usr/bin/python3): meshio reads what hexref writes,
// and hexref reads what meshio writes. Skipped when meshio is not installed.
#include <algorithm>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "io_hex/io_hex_support.h"
#include "support/test_support.h"

namespace hexref::testing {
namespace {

bool have_meshio() { return have_python_module("meshio"); }

const char* kDescribe = R"(
import sys, json, warnings
warnings.simplefilter("ignore")
import meshio
m = meshio.read(sys.argv[1])
hexes = [c for c in m.cells if c.type == "hexahedron"]
out = {"hex": sum(len(c.data) for c in hexes), "points": len(m.points), "other": [c.type for c in m.cells if c.type != "hexahedron"]}
out["first"] = [int(x) for x in hexes[0].data[0]] if hexes and len(hexes[0].data) else []
for key in ("region", "level", "gmsh:physical", "medit:ref"):
    if key in m.cell_data:
        vals = []
        for c, d in zip(m.cells, m.cell_data[key]):
            if c.type == "hexahedron":
                vals += [int(v) for v in d]
        out[key] = vals
out["field_data"] = {k: [int(x) for x in v] for k, v in m.field_data.items()}
print("JSON" + json.dumps(out))
)";

nlohmann::json describe(const std::filesystem::path& dir, const std::string& path) {
  std::string out = run_python(dir, kDescribe, {path});
  size_t at = out.rfind("JSON");
  if (at == std::string::npos) {
    ADD_FAILURE() << "meshio could not read " << path << ":\n" << out;
    return nlohmann::json::object();
  }
  return nlohmann::json::parse(out.substr(at + 4));
}

std::vector<int> sorted(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  return v;
}

TEST(HexIoMeshio, MeshioReadsWhatHexrefWrites) {
  if (!have_meshio()) GTEST_SKIP() << "meshio is not importable by /usr/bin/python3 (apt install python3-meshio)";
  const HexMesh m = grid_mesh(3);
  const std::vector<int> region(m.region.begin(), m.region.end()), level(m.level.begin(), m.level.end());
  std::vector<int> region_plus_one;
  for (int r : region) region_plus_one.push_back(r + 1);
  const std::vector<int> first(m.hexes[0].begin(), m.hexes[0].end());
  auto dir = scratch_dir("meshio-read");
  for (const auto& [name, version] : std::vector<std::pair<std::string, int>>{
           {"m.vtu", 41}, {"m41.msh", 41}, {"m22.msh", 22}, {"m.vtk", 41}, {"m.inp", 41}, {"m.mesh", 41}}) {
    std::string path = (dir / name).string();
    HexWriteOptions o;
    o.msh_version = version;
    write_hex_mesh(path, m, o);
    nlohmann::json d = describe(dir, path);
    SCOPED_TRACE(name);
    ASSERT_TRUE(d.contains("hex"));
    EXPECT_EQ(d["hex"].get<int>(), 27);
    EXPECT_EQ(d["points"].get<int>(), 64);
    EXPECT_TRUE(d["other"].empty()) << d["other"];
    const std::string ext = hex_mesh_format(name);
    if (ext == "vtu" || ext == "vtk") {
      EXPECT_EQ(d["first"].get<std::vector<int>>(), first);
      EXPECT_EQ(d["region"].get<std::vector<int>>(), region);
      EXPECT_EQ(d["level"].get<std::vector<int>>(), level);
    }
    if (ext == "msh") {
      EXPECT_EQ(sorted(d["gmsh:physical"].get<std::vector<int>>()), sorted(region_plus_one));
      EXPECT_EQ(d["field_data"]["exterior"].get<std::vector<int>>(), (std::vector<int>{1, 3}));
      EXPECT_EQ(d["field_data"]["object_1"].get<std::vector<int>>(), (std::vector<int>{2, 3}));
      EXPECT_EQ(d["field_data"]["object_2"].get<std::vector<int>>(), (std::vector<int>{3, 3}));
    }
    if (ext == "mesh") {
      EXPECT_EQ(d["first"].get<std::vector<int>>(), first);
      EXPECT_EQ(sorted(d["medit:ref"].get<std::vector<int>>()), sorted(region));
    }
    if (ext == "inp") EXPECT_EQ(d["first"].get<std::vector<int>>(), first);
  }
}

const char* kConvert = R"(
import sys, warnings
warnings.simplefilter("ignore")
import meshio
m = meshio.read(sys.argv[1])
fmt = sys.argv[3]
if fmt == "vtu-ascii":
    meshio.write(sys.argv[2], m, file_format="vtu", binary=False)
elif fmt == "vtu-binary":
    meshio.write(sys.argv[2], m, file_format="vtu", binary=True, compression=None)
elif fmt == "vtu-zlib":
    meshio.write(sys.argv[2], m, file_format="vtu", binary=True, compression="zlib")
elif fmt == "vtu-default":
    meshio.write(sys.argv[2], m)  # binary, zlib, UInt32 headers (meshio's defaults)
elif fmt == "vtu-zlib64":
    meshio.write(sys.argv[2], m, file_format="vtu", binary=True, compression="zlib", header_type="UInt64")
elif fmt == "vtu-lzma":
    meshio.write(sys.argv[2], m, file_format="vtu", binary=True, compression="lzma")
elif fmt == "vtu-binary32":
    meshio.write(sys.argv[2], m, file_format="vtu", binary=True, compression=None, header_type="UInt32")
elif fmt in ("abaqus", "medit"):
    meshio.write(sys.argv[2], m, file_format=fmt)
else:
    meshio.write(sys.argv[2], m, file_format=fmt, binary=False)
)";

TEST(HexIoMeshio, HexrefReadsWhatMeshioWrites) {
  if (!have_meshio()) GTEST_SKIP() << "meshio is not importable by /usr/bin/python3 (apt install python3-meshio)";
  const HexMesh m = grid_mesh(3);
  auto dir = scratch_dir("meshio-write");
  const std::string vtu = (dir / "src.vtu").string(), msh = (dir / "src.msh").string();
  write_hex_mesh(vtu, m);
  HexWriteOptions o22;
  o22.msh_version = 22;
  write_hex_mesh(msh, m, o22);
  struct Conv {
    const char* source;
    const char* out;
    const char* fmt;
  };
  for (const Conv& c : {Conv{"vtu", "a.vtu", "vtu-ascii"}, Conv{"vtu", "b.vtu", "vtu-binary"},
                        Conv{"vtu", "c.vtu", "vtu-binary32"}, Conv{"vtu", "d.vtu", "vtu-default"},
                        Conv{"vtu", "z.vtu", "vtu-zlib"}, Conv{"vtu", "z64.vtu", "vtu-zlib64"}, Conv{"vtu", "l.vtk", "vtk"}, Conv{"vtu", "a.inp", "abaqus"},
                        Conv{"vtu", "a.mesh", "medit"}, Conv{"msh", "g22.msh", "gmsh22"}, Conv{"msh", "g41.msh", "gmsh"}}) {
    SCOPED_TRACE(c.out);
    std::string out = (dir / c.out).string();
    run_python(dir, kConvert, {c.source == std::string("vtu") ? vtu : msh, out, c.fmt});
    HexMesh got;
    try {
      got = read_hex_mesh(out);
    } catch (const Error& e) {
      ADD_FAILURE() << e.what();
      continue;
    }
    ASSERT_EQ(got.vertices.size(), m.vertices.size());
    ASSERT_EQ(got.hexes.size(), m.hexes.size());
    const bool same_order = c.source == std::string("vtu");  // meshio regroups msh elements by block
    for (size_t i = 0; i < m.vertices.size(); ++i)
      for (int k = 0; k < 3; ++k)
        ASSERT_NEAR(got.vertices[i][k], m.vertices[i][k], 1e-9 * (1 + std::fabs(m.vertices[i][k]))) << i;  // meshio ascii rounds
    if (same_order) EXPECT_EQ(got.hexes, m.hexes);
    if (std::string(c.out).find(".vtu") != std::string::npos) {
      EXPECT_EQ(got.region, m.region);
      EXPECT_EQ(got.level, m.level);
    }
    if (c.fmt == std::string("gmsh")) {
      // meshio 5 writes MSH 4.1 without $Entities, so the physical groups are lost: no region is the right answer.
      EXPECT_TRUE(got.region.empty());
    } else if (c.source == std::string("msh")) {
      std::vector<int32_t> a = got.region, b = m.region;
      std::sort(a.begin(), a.end());
      std::sort(b.begin(), b.end());
      EXPECT_EQ(a, b) << "regions from physical groups";
    }
  }
  // LZMA (meshio's other compressor) is refused by name, not misread.
  std::string lzma = (dir / "lzma.vtu").string();
  run_python(dir, kConvert, {vtu, lzma, "vtu-lzma"});
  Error e = expect_error(ErrorKind::UnsupportedFormat, [&] { read_hex_mesh(lzma); }, "lzma vtu");
  EXPECT_NE(std::string(e.what()).find("vtkLZMADataCompressor"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace hexref::testing
