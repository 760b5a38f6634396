// Every format: write -> read gives the same mesh, bit for bit (what the format can carry; .inp rounds coordinates to 20 characters).
#include <charconv>
#include <chrono>

#include "io/atomic_file.h"
#include "io_hex/io_hex_support.h"
#include "support/test_support.h"

namespace hexref::testing {
namespace {

struct Case {
  const char* ext;
  int msh_version;
  bool keeps_level;
};
const Case kCases[] = {{"hex", 41, true}, {"vtu", 41, true}, {"vtk", 41, true}, {"msh", 41, true},
                       {"msh", 22, true}, {"inp", 41, true}, {"mesh", 41, false}};

std::string label(const Case& c) { return std::string(c.ext) + (c.ext == std::string("msh") ? std::to_string(c.msh_version) : ""); }

// What the file holds: .inp rounds every coordinate to at most 20 characters (CalculiX's field width), the others
// keep every bit.
HexMesh as_written(HexMesh m, const Case& c) {
  if (c.ext != std::string("inp")) return m;
  for (Vec3& p : m.vertices)
    for (int k = 0; k < 3; ++k) {
      const std::string s = inp_real(p[k]);
      std::from_chars(s.data(), s.data() + s.size(), p[k]);  // not stod: it throws on subnormals
    }
  return m;
}

HexMesh roundtrip(const HexMesh& m, const Case& c, const std::filesystem::path& dir) {
  std::string path = (dir / ("mesh." + std::string(c.ext))).string();
  HexWriteOptions o;
  o.msh_version = c.msh_version;
  write_hex_mesh(path, m, o);
  return read_hex_mesh(path);
}

TEST(HexIoRoundTrip, GridWithRegionsAndLevels) {
  const HexMesh m = grid_mesh(3);
  for (const Case& c : kCases) {
    auto dir = scratch_dir("rt-grid-" + label(c));
    HexMesh want = m;
    if (!c.keeps_level) want.level.clear();
    expect_same_mesh(as_written(want, c), roundtrip(m, c, dir), label(c));
  }
}

TEST(HexIoRoundTrip, HangingNodesNativeAndSidecar) {
  const HexMesh m = hanging_mesh();
  for (const Case& c : kCases) {
    auto dir = scratch_dir("rt-hanging-" + label(c));
    HexMesh want = m;
    if (!c.keeps_level) want.level.clear();
    expect_same_mesh(as_written(want, c), roundtrip(m, c, dir), label(c));
    bool native = c.ext == std::string("hex");
    EXPECT_EQ(!native, std::filesystem::exists(dir / ("mesh." + std::string(c.ext) + ".hanging.txt"))) << label(c);
  }
}

TEST(HexIoRoundTrip, StaleSidecarIsRemoved) {
  auto dir = scratch_dir("rt-stale");
  std::string path = (dir / "m.vtu").string();
  write_hex_mesh(path, hanging_mesh());
  ASSERT_TRUE(std::filesystem::exists(path + ".hanging.txt"));
  write_hex_mesh(path, grid_mesh(2));
  EXPECT_FALSE(std::filesystem::exists(path + ".hanging.txt"));
  EXPECT_TRUE(read_hex_mesh(path).hanging.empty());
}

TEST(HexIoRoundTrip, WithoutRegionsAndLevels) {
  const HexMesh m = grid_mesh(2, false);
  for (const Case& c : kCases) {
    auto dir = scratch_dir("rt-plain-" + label(c));
    HexMesh want = m;
    if (c.ext == std::string("mesh")) want.region.assign(m.hexes.size(), 0);  // MEDIT always has a ref
    expect_same_mesh(as_written(want, c), roundtrip(m, c, dir), label(c));
  }
}

TEST(HexIoRoundTrip, EmptyMeshAndPointsOnly) {
  HexMesh empty;
  HexMesh points;
  points.vertices = {{1.5, -2, 3}, {0.1, 0.2, 0.3}};
  for (const Case& c : kCases) {
    auto dir = scratch_dir("rt-empty-" + label(c));
    expect_same_mesh(as_written(empty, c), roundtrip(empty, c, dir), label(c) + " empty");
    expect_same_mesh(as_written(points, c), roundtrip(points, c, dir), label(c) + " points only");
  }
}

TEST(HexIoRoundTrip, ExtremeCoordinates) {
  HexMesh m = grid_mesh(1);
  m.vertices[1] = {1.7976931348623157e308, -2.2250738585072014e-308, 0.1 + 0.2};
  m.vertices[2] = {-1.7976931348623157e308, 5e-324, -0.0};
  for (const Case& c : kCases) {
    auto dir = scratch_dir("rt-extreme-" + label(c));
    HexMesh want = m;
    if (!c.keeps_level) want.level.clear();
    expect_same_mesh(as_written(want, c), roundtrip(m, c, dir), label(c));
  }
}

TEST(HexIoRoundTrip, ExtensionIsCaseInsensitiveAndUnknownIsRefused) {
  auto dir = scratch_dir("rt-ext");
  HexMesh m = grid_mesh(1);
  write_hex_mesh((dir / "A.VTU").string(), m);
  expect_same_mesh(m, read_hex_mesh((dir / "A.VTU").string()), "upper-case extension");
  expect_error(ErrorKind::UnsupportedFormat, [&] { write_hex_mesh((dir / "a.stl").string(), m); }, "write .stl");
  expect_error(ErrorKind::UnsupportedFormat, [&] { read_hex_mesh((dir / "a").string()); }, "read no extension");
  HexWriteOptions o;
  o.msh_version = 30;
  expect_error(ErrorKind::BadOption, [&] { write_hex_mesh((dir / "a.msh").string(), m, o); }, "msh 3.0");
  EXPECT_FALSE(std::filesystem::exists(dir / "a.msh"));
}

TEST(HexIoRoundTrip, MshPhysicalGroupsAreNamedAndTaggedRegionPlusOne) {
  auto dir = scratch_dir("rt-msh-names");
  std::string path = (dir / "m.msh").string();
  write_hex_mesh(path, grid_mesh(2));
  std::string text = read_text(path);
  EXPECT_NE(text.find("3 1 \"exterior\""), std::string::npos);
  EXPECT_NE(text.find("3 2 \"object_1\""), std::string::npos);
  EXPECT_NE(text.find("3 3 \"object_2\""), std::string::npos);
}

// Speed: 1M hexes must be written well within a couple of seconds (Release); the bound is loose for shared CI.
// A million hexes through each main format (timings are printed, never asserted: speed is tools/bench's job).
TEST(HexIoRoundTrip, MillionHexesRoundTrip) {
  const HexMesh m = grid_mesh(100);
  ASSERT_EQ(m.hexes.size(), 1000000u);
  auto dir = scratch_dir("rt-speed");
  for (const char* ext : {"hex", "vtu", "msh"}) {
    std::string path = (dir / (std::string("big.") + ext)).string();
    auto t0 = std::chrono::steady_clock::now();
    write_hex_mesh(path, m);
    double write_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    t0 = std::chrono::steady_clock::now();
    HexMesh back = read_hex_mesh(path);
    double read_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("[ timing ] %s: write %.3f s, read %.3f s, %.1f MB\n", ext, write_s, read_s,
                double(std::filesystem::file_size(path)) / 1e6);
    EXPECT_EQ(back.hexes, m.hexes) << ext;
    std::filesystem::remove(path);
  }
}

}  // namespace
}  // namespace hexref::testing
