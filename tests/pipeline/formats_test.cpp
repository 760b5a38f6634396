// What `hexref mesh` writes is readable by others: every mesh format through meshio (when installed), and the
// cross-section picture as a well-formed PNG.
#include <cstdlib>
#include <cstdio>
#include <map>

#include "pipeline/pipeline_support.h"

namespace hexref::testing {
namespace {

namespace fs = std::filesystem;

constexpr const char* kPython = "/usr/bin/python3";

bool have_meshio() {
  static const bool ok = std::system((std::string(kPython) + " -c 'import meshio' >/dev/null 2>&1").c_str()) == 0;
  return ok;
}

// Hexahedra and a histogram of the region data meshio sees ("region"; Gmsh's physical tag is region + 1).
const char* kDescribe = R"(
import sys, json, warnings
warnings.simplefilter("ignore")
import meshio
m = meshio.read(sys.argv[1])
out = {"hex": 0, "regions": {}}
for i, c in enumerate(m.cells):
    if c.type != "hexahedron":
        continue
    out["hex"] += len(c.data)
    for key, shift in (("region", 0), ("gmsh:physical", -1)):
        if key in m.cell_data:
            out["key"] = key
            for v in m.cell_data[key][i]:
                k = str(int(v) + shift)
                out["regions"][k] = out["regions"].get(k, 0) + 1
            break
print("JSON" + json.dumps(out))
)";

nlohmann::json describe(const fs::path& dir, const fs::path& mesh) {
  const fs::path script = dir / "describe.py";
  write_text(script, kDescribe);
  const std::string cmd = std::string(kPython) + " '" + script.string() + "' '" + mesh.string() + "' 2>&1";
  std::string out;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return {};
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
  EXPECT_EQ(::pclose(pipe), 0) << out;
  const size_t at = out.rfind("JSON");
  if (at == std::string::npos) {
    ADD_FAILURE() << "meshio could not read " << mesh << ":\n" << out;
    return {};
  }
  return nlohmann::json::parse(out.substr(at + 4));
}

TEST(PipelineFormats, EveryOutputFormatLoadsWithMeshio) {
  if (!have_meshio()) GTEST_SKIP() << "meshio is not importable by /usr/bin/python3 (apt install python3-meshio)";
  const fs::path dir = scratch_dir("formats");
  const fs::path in = example_file(dir, "icosphere");
  struct Format {
    std::string file;
    std::vector<std::string> extra;
    bool regions;  // meshio exposes the region as cell data
  };
  const std::vector<Format> formats = {
      {"m.vtu", {}, true},  {"m.vtk", {}, true},  {"m.msh", {}, true}, {"m22.msh", {"--msh-version", "2.2"}, true},
      {"m.inp", {}, false}, {"m.mesh", {}, false}, {"m.hex", {}, false},
  };
  for (const Format& f : formats) {
    SCOPED_TRACE(f.file);
    std::vector<std::string> extra = {"--levels", "4"};
    extra.insert(extra.end(), f.extra.begin(), f.extra.end());
    const MeshRun run = mesh_run({in.string()}, dir / f.file, extra);
    ASSERT_EQ(run.result.exit_code, 0) << run.result.output;
    if (f.file == "m.hex") {  // meshio has no reader for hexref's native format; check what is written instead
      const std::string text = read_text(dir / f.file);
      EXPECT_EQ(text.rfind("hexref-hex 1\n", 0), 0u);
      EXPECT_NE(text.find("\nhexes " + std::to_string(run.report["mesh"]["hexes"].get<int64_t>()) + "\n"),
                std::string::npos);
      continue;
    }
    const nlohmann::json d = describe(dir, dir / f.file);
    EXPECT_EQ(d.value("hex", -1), run.report["mesh"]["hexes"].get<int64_t>());
    if (f.regions) EXPECT_EQ(d["regions"], run.report["mesh"]["regions"]) << d.dump();
  }
}

uint32_t be32(const std::string& s, size_t at) {
  return (uint32_t(uint8_t(s[at])) << 24) | (uint32_t(uint8_t(s[at + 1])) << 16) | (uint32_t(uint8_t(s[at + 2])) << 8) |
         uint32_t(uint8_t(s[at + 3]));
}

uint32_t crc32(const std::string& s, size_t at, size_t n) {  // the PNG chunk CRC (ISO 3309)
  uint32_t c = 0xffffffffu;
  for (size_t i = at; i < at + n; ++i) {
    c ^= uint8_t(s[i]);
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return c ^ 0xffffffffu;
}

TEST(PipelineFormats, PictureIsAPngOfWidth900) {
  const fs::path dir = scratch_dir("picture");
  const fs::path in = example_file(dir, "torus");
  const fs::path png = dir / "cut.png";
  const CommandResult r = run_hexref({"mesh", in.string(), "-o", (dir / "m.vtu").string(), "--levels", "5",
                                      "--picture", png.string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string s = read_text(png);
  ASSERT_GT(s.size(), 8u + 25u + 12u);
  EXPECT_EQ(s.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  // Walk the chunks: IHDR first (13 bytes), every CRC right, IDAT present, IEND last.
  size_t at = 8;
  std::vector<std::string> types;
  while (at + 12 <= s.size()) {
    const uint32_t len = be32(s, at);
    ASSERT_LE(at + 12 + len, s.size()) << "chunk runs past the end";
    const std::string type = s.substr(at + 4, 4);
    EXPECT_EQ(be32(s, at + 8 + len), crc32(s, at + 4, 4 + len)) << type;
    if (type == "IHDR") {
      ASSERT_EQ(len, 13u);
      EXPECT_EQ(be32(s, at + 8), 900u);         // width
      EXPECT_GT(be32(s, at + 12), 0u);          // height
      EXPECT_EQ(uint8_t(s[at + 16]), 8);        // bit depth
    }
    types.push_back(type);
    at += 12 + len;
  }
  EXPECT_EQ(at, s.size());
  ASSERT_FALSE(types.empty());
  EXPECT_EQ(types.front(), "IHDR");
  EXPECT_EQ(types.back(), "IEND");
  EXPECT_NE(std::find(types.begin(), types.end(), "IDAT"), types.end());
}

}  // namespace
}  // namespace hexref::testing
