// Readers and writers: round trips, each format's features, each error kind, and fuzzing.
#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <filesystem>
#include <limits>
#include <optional>
#include <random>

#include "core/error.h"
#include "examples/generators.h"
#include "io/surface_readers.h"
#include "io/surface_writers.h"
#include "support/test_support.h"

namespace hexref {
namespace {

namespace fs = std::filesystem;
using hexref::testing::scratch_dir;
using hexref::testing::write_text;

SurfaceMesh read(const fs::path& p, ReadNotes& notes) { return read_surface(p.string(), notes); }

SurfaceMesh read(const fs::path& p) {
  ReadNotes notes;
  return read_surface(p.string(), notes);
}

// The error a read raises, or nullopt when it succeeds. Anything other than hexref::Error escapes.
std::optional<Error> read_error(const fs::path& p) {
  try {
    read(p);
  } catch (const Error& e) {
    return e;
  }
  return std::nullopt;
}

ErrorKind kind_of(const fs::path& p) {
  auto e = read_error(p);
  if (!e) {
    ADD_FAILURE() << p << " was read without error";
    return ErrorKind::InvariantViolated;
  }
  return e->kind();
}

fs::path put(const std::string& dir, const std::string& name, const std::string& bytes) {
  fs::path p = scratch_dir(dir) / name;
  write_text(p, bytes);
  return p;
}

void expect_same(const SurfaceMesh& a, const SurfaceMesh& b) {
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  for (size_t i = 0; i < a.vertices.size(); ++i) {
    EXPECT_EQ(std::bit_cast<uint64_t>(a.vertices[i].x), std::bit_cast<uint64_t>(b.vertices[i].x)) << i;
    EXPECT_EQ(std::bit_cast<uint64_t>(a.vertices[i].y), std::bit_cast<uint64_t>(b.vertices[i].y)) << i;
    EXPECT_EQ(std::bit_cast<uint64_t>(a.vertices[i].z), std::bit_cast<uint64_t>(b.vertices[i].z)) << i;
  }
  for (size_t i = 0; i < a.triangles.size(); ++i) EXPECT_EQ(a.triangles[i], b.triangles[i]) << i;
}

// A mesh with awkward coordinates: values that only round-trip with 17 significant digits.
SurfaceMesh awkward_mesh() {
  SurfaceMesh m = examples::example("torus");
  m.vertices[0] = {0.1, -0.0, 1e-300};
  m.vertices[1] = {5e-324, 1.7976931348623157e308, -2.2250738585072014e-308};
  m.vertices[2] = {1.0 / 3.0, -2.0 / 3.0, 0.30000000000000004};
  return m;
}

// ---------------------------------------------------------------------------------------------
// Binary PLY built by hand, in either byte order.

struct Bytes {
  std::string s;
  bool big = false;
  template <class T>
  void put(T v) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    bool native_big = std::endian::native == std::endian::big;
    if (big != native_big) std::reverse(b, b + sizeof(T));
    s.append(reinterpret_cast<const char*>(b), sizeof(T));
  }
};

// Vertices carry extra scalars and a list; an extra element sits between vertices and faces;
// faces carry an extra property after the index list.
std::string binary_ply(const SurfaceMesh& m, bool big) {
  Bytes b{"", big};
  b.s = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
        " 1.0\ncomment test\nelement vertex " + std::to_string(m.vertices.size()) +
        "\nproperty uchar red\nproperty double x\nproperty list uchar int tags\nproperty double y\n"
        "property float nx\nproperty double z\nelement edge 2\nproperty int vertex1\nproperty list uint16 "
        "float junk\nelement face " +
        std::to_string(m.triangles.size()) +
        "\nproperty list uint8 uint vertex_indices\nproperty short flags\nend_header\n";
  for (size_t i = 0; i < m.vertices.size(); ++i) {
    const Vec3& v = m.vertices[i];
    b.put<uint8_t>(uint8_t(i));
    b.put<double>(v.x);
    b.put<uint8_t>(uint8_t(i % 3));
    for (size_t k = 0; k < i % 3; ++k) b.put<int32_t>(int32_t(k));
    b.put<double>(v.y);
    b.put<float>(0.5f);
    b.put<double>(v.z);
  }
  for (int e = 0; e < 2; ++e) {
    b.put<int32_t>(e);
    b.put<uint16_t>(2);
    b.put<float>(1.0f);
    b.put<float>(2.0f);
  }
  for (const Tri& t : m.triangles) {
    b.put<uint8_t>(3);
    for (uint32_t v : t) b.put<uint32_t>(v);
    b.put<int16_t>(-7);
  }
  return b.s;
}

std::string binary_stl_header(uint32_t n, const char* text = "test") {
  std::string s(80, ' ');
  std::memcpy(s.data(), text, std::strlen(text));
  Bytes b{s, false};
  b.put<uint32_t>(n);
  return b.s;
}

void put_stl_facet(Bytes& b, const float (&c)[9]) {
  for (int i = 0; i < 3; ++i) b.put<float>(0.0f);
  for (float x : c) b.put<float>(x);
  b.put<uint16_t>(0);
}

// ---------------------------------------------------------------------------------------------
// Round trips

TEST(IoSurfaceRoundTrip, TextFormatsAreExact) {
  SurfaceMesh m = awkward_mesh();
  fs::path dir = scratch_dir("roundtrip");
  for (std::string ext : {".off", ".obj", ".ply", ".OFF"}) {
    fs::path p = dir / ("mesh" + ext);
    write_surface(p.string(), m);
    ReadNotes notes;
    SurfaceMesh r = read(p, notes);
    SCOPED_TRACE(ext);
    expect_same(m, r);
    EXPECT_EQ(notes.polygons_triangulated, 0);
    EXPECT_EQ(notes.unreferenced_vertices, 0);
  }
  ReadNotes notes;
  read(dir / "mesh.ply", notes);
  EXPECT_EQ(notes.format, "ply-ascii");
  read(dir / "mesh.obj", notes);
  EXPECT_EQ(notes.format, "obj");
}

TEST(IoSurfaceRoundTrip, BinaryStlWithinFloatAndWelded) {
  SurfaceMesh m = examples::example("icosphere");
  fs::path p = scratch_dir("roundtrip-stl") / "mesh.stl";
  write_surface(p.string(), m);
  EXPECT_EQ(fs::file_size(p), 84 + 50 * m.triangles.size());
  ReadNotes notes;
  SurfaceMesh r = read(p, notes);
  EXPECT_EQ(notes.format, "stl-binary");
  ASSERT_EQ(r.triangles.size(), m.triangles.size());
  EXPECT_EQ(r.vertices.size(), m.vertices.size());
  EXPECT_EQ(notes.vertices_welded, int64_t(3 * m.triangles.size() - m.vertices.size()));
  for (size_t t = 0; t < m.triangles.size(); ++t)
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k)
        EXPECT_EQ(r.vertices[r.triangles[t][c]][k], double(float(m.vertices[m.triangles[t][c]][k])));
}

TEST(IoSurfaceRoundTrip, BinaryPlyBothByteOrders) {
  SurfaceMesh m = awkward_mesh();
  for (bool big : {false, true}) {
    fs::path p = put("roundtrip-ply", "mesh.ply", binary_ply(m, big));
    ReadNotes notes;
    SurfaceMesh r = read(p, notes);
    EXPECT_EQ(notes.format, big ? "ply-binary-be" : "ply-binary-le");
    expect_same(m, r);
  }
}

TEST(IoSurfaceWriter, UnknownExtensionAndBadPath) {
  SurfaceMesh m = examples::example("icosphere");
  try {
    write_surface((scratch_dir("writer") / "m.xyz").string(), m);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::UnsupportedFormat);
  }
  try {
    write_surface((scratch_dir("writer") / "no" / "such" / "m.off").string(), m);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::WriteFailed);
  }
}

// ---------------------------------------------------------------------------------------------
// Format features

TEST(IoSurfaceOff, CommentsCountsOnHeaderLineAndPolygons) {
  fs::path p = put("off", "poly.off",
                   "# leading comment\nOFF 6 3 0  # counts on the header line\n\n"
                   "0 0 0\n1 0 0\r\n1 1 0 255 0 0\n0 1 0\n# comment between\n0.5 0.5 1\n9 9 9\n"
                   "4 0 1 2 3\n5 0 1 4 2 3 200 100 50\n3 0 0 1\n");
  ReadNotes notes;
  SurfaceMesh m = read(p, notes);
  EXPECT_EQ(notes.format, "off");
  EXPECT_EQ(m.vertices.size(), 6u);
  EXPECT_EQ(m.triangles.size(), 2u + 3u + 1u);
  EXPECT_EQ(notes.polygons_triangulated, 2);
  EXPECT_EQ(notes.unreferenced_vertices, 1);
  EXPECT_EQ(m.triangles[0], (Tri{0, 1, 2}));
  EXPECT_EQ(m.triangles[1], (Tri{0, 2, 3}));
  EXPECT_EQ(m.triangles[5], (Tri{0, 0, 1}));  // repeated index kept: validation reports it
  EXPECT_EQ(m.vertices[4], (Vec3{0.5, 0.5, 1}));
}

TEST(IoSurfaceOff, CountsOnNextLine) {
  fs::path p = put("off2", "t.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2");
  EXPECT_EQ(read(p).triangles.size(), 1u);
}

TEST(IoSurfaceObj, QuadsNegativeIndicesAndIgnoredStatements) {
  fs::path p = put("obj", "q.obj",
                   "# cube-ish\nmtllib x.mtl\no thing\ng group\ns 1\nusemtl red\n"
                   "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvn 0 0 1\n"
                   "f 1 2 3 4\n"
                   "v 0 0 1\nv 1 0 1\n"
                   "f -2/1 -1/2/1 2//1\n"
                   "f 1/1/1 2/2/1 -1//1\n"
                   "l 1 2\n"
                   "f 7 1 2\n"            // forward reference, defined below
                   "v +2 -3 4.5e-1\n");
  ReadNotes notes;
  SurfaceMesh m = read(p, notes);
  EXPECT_EQ(notes.format, "obj");
  ASSERT_EQ(m.vertices.size(), 7u);
  ASSERT_EQ(m.triangles.size(), 5u);
  EXPECT_EQ(notes.polygons_triangulated, 1);
  EXPECT_EQ(m.triangles[0], (Tri{0, 1, 2}));
  EXPECT_EQ(m.triangles[1], (Tri{0, 2, 3}));
  EXPECT_EQ(m.triangles[2], (Tri{4, 5, 1}));
  EXPECT_EQ(m.triangles[3], (Tri{0, 1, 5}));
  EXPECT_EQ(m.triangles[4], (Tri{6, 0, 1}));
  EXPECT_EQ(m.vertices[6], (Vec3{2, -3, 0.45}));
  EXPECT_EQ(notes.unreferenced_vertices, 0);
}

TEST(IoSurfacePly, BigEndianExtraPropertiesAndElement) {
  SurfaceMesh m = examples::icosphere({0.1, 0.2, 0.3}, 0.7, 1);
  fs::path p = put("ply-be", "be.ply", binary_ply(m, true));
  ReadNotes notes;
  SurfaceMesh r = read(p, notes);
  EXPECT_EQ(notes.format, "ply-binary-be");
  expect_same(m, r);
}

TEST(IoSurfacePly, AsciiVertexIndexAndQuad) {
  fs::path p = put("ply-a", "a.ply",
                   "ply\r\nformat ascii 1.0\r\nelement vertex 4\r\nproperty float x\r\nproperty float y\r\n"
                   "property float z\r\nproperty list uchar int extra\r\nelement material 1\r\nproperty int a\r\n"
                   "element face 1\r\nproperty list uchar int vertex_index\r\nend_header\r\n"
                   "0 0 0 0\r\n1 0 0 2 5 6\r\n1 1 0 0\r\n0 1 0 1 7\r\n42\r\n4 0 1 2 3\r\n");
  ReadNotes notes;
  SurfaceMesh r = read(p, notes);
  EXPECT_EQ(notes.format, "ply-ascii");
  EXPECT_EQ(r.vertices.size(), 4u);
  EXPECT_EQ(r.triangles.size(), 2u);
  EXPECT_EQ(notes.polygons_triangulated, 1);
  EXPECT_EQ(r.vertices[2], (Vec3{1, 1, 0}));
}

TEST(IoSurfaceStl, AsciiWeldingIsBitExact) {
  fs::path p = put("stl-a", "w.stl",
                   "solid test\n"
                   " facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 1 1 0\n"
                   "  endloop\n endfacet\n"
                   " facet normal nan nan nan\n  outer loop\n   vertex 0 0 0\n   vertex 1 1 0\n   vertex 0 1 0\n"
                   "  endloop\n endfacet\n"
                   " facet normal 0 0 1\n  outer loop\n   vertex -0 0 0\n   vertex 1 0 0\n   vertex 1.0 1e0 0.0\n"
                   "  endloop\n endfacet\n"
                   "endsolid test\n");
  ReadNotes notes;
  SurfaceMesh m = read(p, notes);
  EXPECT_EQ(notes.format, "stl-ascii");
  ASSERT_EQ(m.triangles.size(), 3u);
  // 9 corners, distinct bit patterns: (0,0,0) (1,0,0) (1,1,0) (0,1,0) (-0,0,0).
  EXPECT_EQ(m.vertices.size(), 5u);
  EXPECT_EQ(notes.vertices_welded, 4);
  EXPECT_EQ(m.triangles[0], (Tri{0, 1, 2}));
  EXPECT_EQ(m.triangles[1], (Tri{0, 2, 3}));
  EXPECT_EQ(m.triangles[2], (Tri{4, 1, 2}));
}

TEST(IoSurfaceStl, BinaryStartingWithSolidIsBinary) {
  Bytes b{binary_stl_header(2, "solid but binary"), false};
  put_stl_facet(b, {0, 0, 0, 1, 0, 0, 0, 1, 0});
  put_stl_facet(b, {0, 0, 0, 0, 1, 0, 0, 0, 1});
  fs::path p = put("stl-b", "b.STL", b.s);
  ReadNotes notes;
  SurfaceMesh m = read(p, notes);
  EXPECT_EQ(notes.format, "stl-binary");
  EXPECT_EQ(m.triangles.size(), 2u);
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(notes.vertices_welded, 2);
}

// ---------------------------------------------------------------------------------------------
// Errors

TEST(IoSurfaceErrors, Unreadable) {
  fs::path dir = scratch_dir("err-unreadable");
  EXPECT_EQ(kind_of(dir / "missing.off"), ErrorKind::Unreadable);
  fs::create_directories(dir / "folder.obj");
  EXPECT_EQ(kind_of(dir / "folder.obj"), ErrorKind::Unreadable);
}

TEST(IoSurfaceErrors, UnsupportedFormat) {
  EXPECT_EQ(kind_of(put("err-fmt", "mesh.xyz", "whatever")), ErrorKind::UnsupportedFormat);
  EXPECT_EQ(kind_of(put("err-fmt2", "noext", "OFF\n")), ErrorKind::UnsupportedFormat);
  EXPECT_EQ(kind_of(put("err-fmt3", "m.ply",
                        "ply\nformat binary_middle_endian 1.0\nelement vertex 0\nend_header\n")),
            ErrorKind::UnsupportedFormat);
}

TEST(IoSurfaceErrors, EmptyInput) {
  EXPECT_EQ(kind_of(put("err-empty1", "e.obj", "")), ErrorKind::EmptyInput);
  EXPECT_EQ(kind_of(put("err-empty2", "e.off", "  \n\n")), ErrorKind::EmptyInput);
  EXPECT_EQ(kind_of(put("err-empty3", "e.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n")), ErrorKind::EmptyInput);
  EXPECT_EQ(kind_of(put("err-empty4", "e.obj", "v 0 0 0\nv 1 0 0\n")), ErrorKind::EmptyInput);
  EXPECT_EQ(kind_of(put("err-empty5", "e.stl", binary_stl_header(0))), ErrorKind::EmptyInput);
  EXPECT_EQ(kind_of(put("err-empty6", "e.stl", "solid x\nendsolid x\n")), ErrorKind::EmptyInput);
  EXPECT_EQ(kind_of(put("err-empty7", "e.ply",
                        "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                        "property float z\nend_header\n0 0 0\n")),
            ErrorKind::EmptyInput);
}

TEST(IoSurfaceErrors, TruncatedHugeCountsDoNotAllocate) {
  std::string off = "OFF\n1000000000000 1000000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  EXPECT_EQ(kind_of(put("err-trunc1", "big.off", off)), ErrorKind::Truncated);
  std::string ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1000000000000\nproperty list uchar int vertex_indices\nend_header\n";
  EXPECT_EQ(kind_of(put("err-trunc2", "big.ply", ply + "0123456789")), ErrorKind::Truncated);
  std::string ply_ascii = ply;
  ply_ascii.replace(ply_ascii.find("binary_little_endian"), 20, "ascii");
  EXPECT_EQ(kind_of(put("err-trunc3", "big.ply", ply_ascii + "0 0 0\n")), ErrorKind::Truncated);
  // Binary STL declaring 2^32-1 triangles.
  EXPECT_EQ(kind_of(put("err-trunc4", "big.stl", binary_stl_header(0xffffffffu) + std::string(100, 'x'))),
            ErrorKind::Truncated);
}

TEST(IoSurfaceErrors, TruncatedBeforeDeclaredCounts) {
  EXPECT_EQ(kind_of(put("err-t1", "t.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n")),
            ErrorKind::Truncated);
  Bytes b{binary_stl_header(2), false};
  put_stl_facet(b, {0, 0, 0, 1, 0, 0, 0, 1, 0});
  EXPECT_EQ(kind_of(put("err-t2", "t.stl", b.s)), ErrorKind::Truncated);
  EXPECT_EQ(kind_of(put("err-t3", "t.stl", std::string(50, '\x01'))), ErrorKind::Truncated);
  SurfaceMesh m = examples::icosphere({0, 0, 0}, 1, 1);
  std::string ply = binary_ply(m, false);
  EXPECT_EQ(kind_of(put("err-t4", "t.ply", ply.substr(0, ply.size() - 3))), ErrorKind::Truncated);
  EXPECT_EQ(kind_of(put("err-t5", "t.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n")),
            ErrorKind::Truncated);
  EXPECT_EQ(kind_of(put("err-t6", "t.ply", "ply\nformat ascii 1.0\nelement vertex 3\n")), ErrorKind::Truncated);
}

TEST(IoSurfaceErrors, GarbageWithLineNumbers) {
  fs::path p = put("err-g1", "g.off", "OFF\n3 1 0\n0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n");
  auto e = read_error(p);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->kind(), ErrorKind::Garbage);
  EXPECT_NE(std::string(e->what()).find(p.string() + ":4:"), std::string::npos) << e->what();
  EXPECT_EQ(e->file(), p.string());

  EXPECT_EQ(kind_of(put("err-g2", "g.off", "NOT_OFF\n")), ErrorKind::Garbage);
  EXPECT_EQ(kind_of(put("err-g3", "g.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nfrobnicate 1\nf 1 2 3\n")),
            ErrorKind::Garbage);
  EXPECT_EQ(kind_of(put("err-g4", "g.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n")), ErrorKind::Garbage);
  EXPECT_EQ(kind_of(put("err-g5", "g.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n")), ErrorKind::Garbage);
  EXPECT_EQ(kind_of(put("err-g6", "g.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty flt x\nend_header\n")),
            ErrorKind::Garbage);
  EXPECT_EQ(kind_of(put("err-g7", "g.ply", "plyx\nformat ascii 1.0\nend_header\n")), ErrorKind::Garbage);
  EXPECT_EQ(kind_of(put("err-g8", "g.stl", "solid x\nfacet normal 0 0 1\nouter lop\n")), ErrorKind::Garbage);
  EXPECT_EQ(kind_of(put("err-g9", "g.ply",
                        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                        "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0\n1 0\n0 1\n3 0 1 2\n")),
            ErrorKind::Garbage);  // no z
}

TEST(IoSurfaceErrors, FaceIndexOutOfRangeNamesFaceAndIndex) {
  fs::path p = put("err-idx1", "i.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 3\n");
  auto e = read_error(p);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->kind(), ErrorKind::Garbage);
  EXPECT_EQ(e->elements(), (std::vector<int64_t>{1, 3}));
  EXPECT_NE(std::string(e->what()).find("face 1"), std::string::npos) << e->what();
  EXPECT_NE(std::string(e->what()).find("vertex index 3"), std::string::npos) << e->what();

  EXPECT_EQ(kind_of(put("err-idx2", "i.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n")), ErrorKind::Garbage);
  EXPECT_EQ(kind_of(put("err-idx3", "i.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n")), ErrorKind::Garbage);
  EXPECT_EQ(kind_of(put("err-idx4", "i.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n")), ErrorKind::Garbage);
  EXPECT_EQ(kind_of(put("err-idx5", "i.ply",
                        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                        "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                        "0 0 0\n1 0 0\n0 1 0\n3 0 1 -1\n")),
            ErrorKind::Garbage);
}

TEST(IoSurfaceErrors, NonFiniteGivesVertexIndex) {
  fs::path p = put("err-nf1", "n.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 nan 0\n3 0 1 2\n");
  auto e = read_error(p);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->kind(), ErrorKind::NonFinite);
  EXPECT_EQ(e->elements(), (std::vector<int64_t>{2}));
  EXPECT_NE(std::string(e->what()).find("vertex 2"), std::string::npos) << e->what();

  EXPECT_EQ(kind_of(put("err-nf2", "n.obj", "v 0 0 0\nv inf 0 0\nv 0 1 0\nf 1 2 3\n")), ErrorKind::NonFinite);
  EXPECT_EQ(kind_of(put("err-nf3", "n.obj", "v 0 0 0\nv 1e999 0 0\nv 0 1 0\nf 1 2 3\n")), ErrorKind::NonFinite);
  Bytes b{binary_stl_header(1), false};
  put_stl_facet(b, {0, 0, 0, 1, 0, 0, 0, std::numeric_limits<float>::quiet_NaN(), 0});
  EXPECT_EQ(kind_of(put("err-nf4", "n.stl", b.s)), ErrorKind::NonFinite);
  SurfaceMesh m = examples::icosphere({0, 0, 0}, 1, 0);
  m.vertices[5].z = -std::numeric_limits<double>::infinity();
  auto e2 = read_error(put("err-nf5", "n.ply", binary_ply(m, true)));
  ASSERT_TRUE(e2);
  EXPECT_EQ(e2->kind(), ErrorKind::NonFinite);
  EXPECT_EQ(e2->elements(), (std::vector<int64_t>{5}));
  // Underflow is not an error: it reads as 0 or a subnormal.
  EXPECT_NO_THROW(read(put("err-nf6", "u.obj", "v 1e-400 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")));
}

// ---------------------------------------------------------------------------------------------
// Fuzzing: any byte sequence either reads or throws hexref::Error.

void expect_return_or_error(std::string_view bytes, const std::string& name) {
  ReadNotes notes;
  try {
    SurfaceMesh m = read_surface_from_bytes(bytes, name, notes);
    EXPECT_FALSE(m.triangles.empty());
    for (const Tri& t : m.triangles)
      for (uint32_t v : t) ASSERT_LT(v, m.vertices.size());
  } catch (const Error&) {
  } catch (const std::exception& e) {
    ADD_FAILURE() << name << ": non-hexref exception " << e.what();
  } catch (...) {
    ADD_FAILURE() << name << ": unknown exception";
  }
}

std::vector<std::pair<std::string, std::string>> valid_files() {
  SurfaceMesh m = examples::icosphere({0.013, 0.021, 0.007}, 1, 1);
  fs::path dir = scratch_dir("fuzz-valid");
  std::vector<std::pair<std::string, std::string>> files;
  for (std::string name : {"m.off", "m.obj", "m.stl", "m.ply"}) {
    write_surface((dir / name).string(), m);
    files.push_back({name, hexref::testing::read_text(dir / name)});
  }
  files.push_back({"le.ply", binary_ply(m, false)});
  files.push_back({"be.ply", binary_ply(m, true)});
  std::string stl = "solid s\n";
  for (const Tri& t : m.triangles) {
    stl += "facet normal 0 0 0\nouter loop\n";
    for (uint32_t v : t) {
      char buf[128];
      std::snprintf(buf, sizeof buf, "vertex %.9g %.9g %.9g\n", m.vertices[v].x, m.vertices[v].y, m.vertices[v].z);
      stl += buf;
    }
    stl += "endloop\nendfacet\n";
  }
  files.push_back({"a.stl", stl + "endsolid s\n"});
  return files;
}

TEST(IoSurfaceFuzz, ValidFilesRead) {
  for (const auto& [name, bytes] : valid_files()) {
    ReadNotes notes;
    EXPECT_EQ(read_surface_from_bytes(bytes, name, notes).triangles.size(), 80u) << name;
  }
}

TEST(IoSurfaceFuzz, RandomBytes) {
  std::mt19937_64 rng(12345);
  const std::string names[] = {"r.off", "r.obj", "r.stl", "r.ply"};
  // Token soup reaches deeper into the parsers than uniform bytes.
  const std::vector<std::string> soup = {
      "OFF", "ply\n", "format ascii 1.0\n", "format binary_little_endian 1.0\n", "element vertex 3\n",
      "element face 1\n", "property float x\n", "property float y\n", "property float z\n",
      "property list uchar int vertex_indices\n", "end_header\n", "solid", "facet", "normal", "outer", "loop",
      "vertex", "endloop", "endfacet", "endsolid", "v", "f", "vt", "#", "\n", " ", "\r\n", "0", "1", "2", "3",
      "-1", "4294967295", "99999999999999999999", "1e999", "nan", "-inf", "1/2/3", "//", "/", std::string(1, '\0'), "\xff"};
  for (int i = 0; i < 4000; ++i) {
    std::string s;
    size_t len = rng() % 400;
    if (i % 2 == 0) {
      for (size_t k = 0; k < len; ++k) s.push_back(char(rng() & 0xff));
    } else {
      for (size_t k = 0; k < len / 4; ++k) s += soup[rng() % soup.size()] + (rng() % 3 ? " " : "\n");
    }
    expect_return_or_error(s, names[i % 4]);
  }
}

TEST(IoSurfaceFuzz, TruncationsAndMutationsOfValidFiles) {
  std::mt19937_64 rng(777);
  for (const auto& [name, bytes] : valid_files()) {
    for (int i = 0; i < 300; ++i) expect_return_or_error(std::string_view(bytes).substr(0, rng() % bytes.size()), name);
    for (int i = 0; i < 300; ++i) {
      std::string s = bytes;
      int flips = 1 + int(rng() % 4);
      for (int k = 0; k < flips; ++k) s[rng() % s.size()] = char(rng() & 0xff);
      expect_return_or_error(s, name);
    }
  }
}

TEST(IoSurfaceFuzz, ThroughFiles) {
  std::mt19937_64 rng(99);
  fs::path dir = scratch_dir("fuzz-files");
  int i = 0;
  for (const auto& [name, bytes] : valid_files()) {
    for (int k = 0; k < 40; ++k, ++i) {
      fs::path p = dir / (std::to_string(i) + "-" + name);
      write_text(p, bytes.substr(0, rng() % bytes.size()));
      try {
        read(p);
      } catch (const Error&) {
      }
    }
  }
}

}  // namespace
}  // namespace hexref
