// Hand-written files of each format (as other tools write them), and what each kind of damage must give.
#include <zlib.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <random>

#include "io_hex/io_hex_support.h"
#include "support/test_support.h"

namespace hexref::testing {
namespace {

struct Sample {
  const char* name;
  const char* ext;
  const char* text;
  int32_t region;  // expected region of the one hex (-1: none), level -1 when absent
  int32_t level;
};

const Sample kSamples[] = {
    {"hex", "hex",
     "hexref-hex 1\nvertices 8\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\nhexes 1\n"
     "1 2 3 4 5 6 7 8 2 3\n",
     2, 3},
    {"vtk3", "vtk",
     "# vtk DataFile Version 3.0\ncube\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 float\n"
     "0 0 0 1 0 0 1 1 0 0 1 0\n0 0 1 1 0 1 1 1 1 0 1 1\nCELLS 1 9\n8 0 1 2 3 4 5 6 7\nCELL_TYPES 1\n12\n"
     "CELL_DATA 1\nSCALARS region int 1\nLOOKUP_TABLE default\n2\nFIELD FieldData 1\nlevel 1 1 int\n3\n",
     2, 3},
    {"vtk5", "vtk",
     "# vtk DataFile Version 5.1\ncube\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 double\n"
     "0 0 0 1 0 0 1 1 0\n0 1 0 0 0 1 1 0 1\n1 1 1 0 1 1\nMETADATA\nINFORMATION 0\n\n"
     "CELLS 2 8\nOFFSETS vtktypeint64\n0 8\nCONNECTIVITY vtktypeint64\n0 1 2 3 4 5 6 7\nCELL_TYPES 1\n12\n",
     -1, -1},
    {"vtu", "vtu",
     "<?xml version=\"1.0\"?>\n<!-- written by hand -->\n"
     "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
     "  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"8\" NumberOfCells=\"1\">\n      <PointData/>\n"
     "      <Points>\n        <DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">\n"
     "          0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1\n        </DataArray>\n      </Points>\n"
     "      <Cells>\n        <DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1 2 3 4 5 6 7</DataArray>\n"
     "        <DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">8</DataArray>\n"
     "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">12</DataArray>\n      </Cells>\n"
     "      <CellData>\n        <DataArray type=\"Int32\" Name=\"region\" format=\"ascii\">2</DataArray>\n"
     "        <DataArray type=\"Float64\" Name=\"quality\" format=\"ascii\">0.5</DataArray>\n      </CellData>\n"
     "    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n",
     2, -1},
    {"msh41", "msh",
     "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n2\n2 7 \"wall\"\n3 5 \"steel part\"\n$EndPhysicalNames\n"
     "$Entities\n0 0 1 1\n3 0 0 0 1 1 0 1 7 0\n2 0 0 0 1 1 1 1 5 1 3\n$EndEntities\n"
     "$Nodes\n1 8 10 17\n3 2 0 8\n10\n11\n12\n13\n14\n15\n16\n17\n"
     "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n$EndNodes\n"
     "$Elements\n2 2 1 2\n2 3 3 1\n1 10 11 12 13\n3 2 5 1\n2 10 11 12 13 14 15 16 17\n$EndElements\n"
     "$ElementData\n1\n\"level\"\n1\n0.0\n3\n0\n1\n1\n2 3\n$EndElementData\n",
     5, 3},
    {"msh22", "msh",
     "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Comments\nanything $Nodes\n$EndComments\n$Nodes\n8\n1 0 0 0\n2 1 0 0\n"
     "3 1 1 0\n4 0 1 0\n5 0 0 1\n6 1 0 1\n7 1 1 1\n8 0 1 1\n$EndNodes\n"
     "$Elements\n3\n1 15 2 0 1 1\n2 3 2 9 3 1 2 3 4\n3 5 2 4 1 1 2 3 4 5 6 7 8\n$EndElements\n",
     4, -1},
    {"inp", "inp",
     "** written by hand\n*Heading\n cube\n*Node, NSET=ALL\n 101, 0., 0., 0.\n 102, 1., 0., 0.\n 103, 1., 1., 0.\n"
     " 104, 0., 1., 0.\n 105, 0., 0., 1.\n 106, 1., 0., 1.\n 107, 1., 1., 1.\n 108, 0., 1., 1.\n"
     "*Element, type=S4R, elset=SKIN\n 7, 101, 102, 103, 104\n"
     "*Element, type=C3D8R, ELSET=REGION_3\n 42, 101, 102, 103, 104,\n 105, 106, 107, 108\n"
     "*Elset, elset=LEVEL_2, generate\n 40, 44, 2\n*Step\n*End Step\n",
     3, 2},
    {"medit", "mesh",
     "MeshVersionFormatted 1\n# a comment\nDimension\n3\nVertices\n8\n0 0 0 1\n1 0 0 1\n1 1 0 1\n0 1 0 1\n"
     "0 0 1 1\n1 0 1 1\n1 1 1 1\n0 1 1 1\nTriangles\n1\n1 2 3 7\nHexahedra\n1\n1 2 3 4 5 6 7 8 6\nEnd\n",
     6, -1},
};

const Sample& sample(const std::string& name) {
  for (const Sample& s : kSamples)
    if (name == s.name) return s;
  throw std::logic_error("no sample " + name);
}

std::string write_sample(const std::string& dir_name, const std::string& ext, const std::string& text) {
  auto dir = scratch_dir(dir_name);
  std::string path = (dir / ("in." + ext)).string();
  write_text(path, text);
  return path;
}

TEST(HexReadSamples, HandWrittenFilesRead) {
  for (const Sample& s : kSamples) {
    HexMesh m = read_hex_mesh(write_sample(std::string("sample-") + s.name, s.ext, s.text));
    ASSERT_EQ(m.vertices.size(), 8u) << s.name;
    ASSERT_EQ(m.hexes.size(), 1u) << s.name;
    EXPECT_EQ(m.hexes[0], (Hex{0, 1, 2, 3, 4, 5, 6, 7})) << s.name;
    EXPECT_EQ(m.vertices[6], (Vec3{1, 1, 1})) << s.name;
    EXPECT_EQ(m.region, s.region < 0 ? std::vector<int32_t>{} : std::vector<int32_t>{s.region}) << s.name;
    EXPECT_EQ(m.level, s.level < 0 ? std::vector<int32_t>{} : std::vector<int32_t>{s.level}) << s.name;
  }
}

struct Damage {
  const char* sample;
  const char* what;
  const char* find;
  const char* replace;  // nullptr: cut the file right after `find`
  ErrorKind kind;
  int64_t element;      // expected Error::elements() = {element}; -1: not checked
};

const Damage kDamage[] = {
    // .hex
    {"hex", "truncated", "1 2 3 4 5", nullptr, ErrorKind::Truncated, -1},
    {"hex", "garbage number", "\n1 1 0\n", "\n1 1e0x 0\n", ErrorKind::Garbage, -1},
    {"hex", "index out of range", "6 7 8 2 3", "6 7 9 2 3", ErrorKind::Garbage, 1},
    {"hex", "nan coordinate", "\n0 1 1\n", "\n0 nan 1\n", ErrorKind::NonFinite, 8},
    {"hex", "huge count", "vertices 8", "vertices 99999999999", ErrorKind::Garbage, -1},
    {"hex", "count beyond file", "vertices 8", "vertices 80000", ErrorKind::Truncated, -1},
    {"hex", "bad hanging kind", "2 3\n", "2 3\nhanging 1\n1 3 1 2 3\n", ErrorKind::Garbage, 1},
    {"hex", "wrong magic", "hexref-hex 1", "hexref-hex 2", ErrorKind::UnsupportedFormat, -1},
    // legacy VTK
    {"vtk3", "truncated", "8 0 1 2", nullptr, ErrorKind::Truncated, -1},
    {"vtk3", "garbage number", "1 1 0 0 1 0", "1 1 0 0 one 0", ErrorKind::Garbage, -1},
    {"vtk3", "index out of range", "5 6 7\n", "5 6 8\n", ErrorKind::Garbage, 0},
    {"vtk3", "nan coordinate", "0 0 1 1 0 1", "0 0 1 1 nan 1", ErrorKind::NonFinite, 5},
    {"vtk3", "not a hex", "CELL_TYPES 1\n12", "CELL_TYPES 1\n11", ErrorKind::Garbage, 0},
    {"vtk3", "binary", "ASCII", "BINARY", ErrorKind::UnsupportedFormat, -1},
    {"vtk3", "polydata", "UNSTRUCTURED_GRID", "POLYDATA", ErrorKind::UnsupportedFormat, -1},
    {"vtk5", "offsets", "0 8\nCONN", "0 7\nCONN", ErrorKind::Garbage, -1},
    // VTU
    {"vtu", "truncated", "format=\"ascii\">0 1 2", nullptr, ErrorKind::Truncated, -1},
    {"vtu", "garbage number", "1 1 1 0 1 1", "1 1 1 0 1 x", ErrorKind::Garbage, -1},
    {"vtu", "index out of range", "5 6 7</", "5 6 8</", ErrorKind::Garbage, 0},
    {"vtu", "nan coordinate", "0 0 1 1 0 1", "0 0 1 1 nan 1", ErrorKind::NonFinite, 5},
    {"vtu", "lz4", "byte_order=\"LittleEndian\"", "byte_order=\"LittleEndian\" compressor=\"vtkLZ4DataCompressor\"",
     ErrorKind::UnsupportedFormat, -1},
    {"vtu", "lzma", "byte_order=\"LittleEndian\"", "byte_order=\"LittleEndian\" compressor=\"vtkLZMADataCompressor\"",
     ErrorKind::UnsupportedFormat, -1},
    {"vtu", "tetra cell", ">12<", ">10<", ErrorKind::Garbage, 0},
    {"vtu", "appended without AppendedData", "format=\"ascii\">8<", "format=\"appended\" offset=\"0\">8<", ErrorKind::Garbage, -1},
    {"vtu", "wrong count", "NumberOfPoints=\"8\"", "NumberOfPoints=\"9\"", ErrorKind::Truncated, -1},
    // Gmsh 4.1
    {"msh41", "truncated", "$Nodes\n1 8 10 17\n3 2 0 8\n10\n11\n", nullptr, ErrorKind::Truncated, -1},
    {"msh41", "garbage number", "\n1 1 0\n", "\n1 1 zz\n", ErrorKind::Garbage, -1},
    {"msh41", "index out of range", "16 17\n$EndElements", "16 18\n$EndElements", ErrorKind::Garbage, 2},
    {"msh41", "nan coordinate", "\n1 0 0\n", "\n1 nan 0\n", ErrorKind::NonFinite, 11},
    {"msh41", "tetra", "3 2 5 1\n2 10 11 12 13 14 15 16 17", "3 2 4 1\n2 10 11 12 13", ErrorKind::Garbage, 2},
    {"msh41", "binary", "4.1 0 8", "4.1 1 8", ErrorKind::UnsupportedFormat, -1},
    {"msh41", "version 4.0", "4.1 0 8", "4.0 0 8", ErrorKind::UnsupportedFormat, -1},
    {"msh41", "duplicate node tag", "\n11\n12\n", "\n11\n11\n", ErrorKind::Garbage, 11},
    // Gmsh 2.2
    {"msh22", "truncated", "$Elements\n3\n1 15 2 0 1 1\n", nullptr, ErrorKind::Truncated, -1},
    {"msh22", "garbage number", "\n3 1 1 0\n", "\n3 1 1 0x\n", ErrorKind::Garbage, -1},
    {"msh22", "index out of range", "5 6 7 8\n$End", "5 6 7 9\n$End", ErrorKind::Garbage, 3},
    {"msh22", "nan coordinate", "\n2 1 0 0\n", "\n2 nan 0 0\n", ErrorKind::NonFinite, 2},
    {"msh22", "tetra", "3 5 2 4 1 1 2 3 4 5 6 7 8", "3 4 2 4 1 1 2 3 4", ErrorKind::Garbage, 3},
    {"msh22", "prism", "3 5 2 4 1 1 2 3 4 5 6 7 8", "3 6 2 4 1 1 2 3 4 5 6", ErrorKind::Garbage, 3},
    // Abaqus
    {"inp", "truncated", " 42, 101, 102, 103, 104,\n", nullptr, ErrorKind::Truncated, -1},
    {"inp", "garbage number", "103, 1., 1., 0.", "103, 1., abc, 0.", ErrorKind::Garbage, -1},
    {"inp", "index out of range", "105, 106, 107, 108", "105, 106, 107, 109", ErrorKind::Garbage, 42},
    {"inp", "nan coordinate", " 102, 1., 0., 0.", " 102, nan, 0., 0.", ErrorKind::NonFinite, 102},
    {"inp", "tetra", "type=C3D8R, ELSET=REGION_3\n 42, 101, 102, 103, 104,\n 105, 106, 107, 108",
     "type=C3D4\n 42, 101, 102, 103, 104", ErrorKind::Garbage, 42},
    {"inp", "include", "*Step", "*INCLUDE, INPUT=other.inp", ErrorKind::UnsupportedFormat, -1},
    // MEDIT
    {"medit", "truncated", "Hexahedra\n1\n1 2 3", nullptr, ErrorKind::Truncated, -1},
    {"medit", "garbage number", "\n1 1 0 1\n", "\n1 1 o 1\n", ErrorKind::Garbage, -1},
    {"medit", "index out of range", "5 6 7 8 6", "5 6 7 9 6", ErrorKind::Garbage, 1},
    {"medit", "nan coordinate", "\n1 0 0 1\n", "\n1 inf 0 1\n", ErrorKind::NonFinite, 2},
    {"medit", "tetra", "Hexahedra\n1\n1 2 3 4 5 6 7 8 6", "Tetrahedra\n1\n1 2 3 4 6", ErrorKind::Garbage, 1},
    {"medit", "2D", "Dimension\n3", "Dimension\n2", ErrorKind::UnsupportedFormat, -1},
};

TEST(HexReadSamples, DamageGivesTheNamedError) {
  int i = 0;
  for (const Damage& d : kDamage) {
    const Sample& s = sample(d.sample);
    std::string text = s.text;
    size_t at = text.find(d.find);
    ASSERT_NE(at, std::string::npos) << d.sample << " " << d.what;
    if (d.replace) text.replace(at, std::strlen(d.find), d.replace);
    else text.resize(at + std::strlen(d.find));
    std::string path = write_sample("damage-" + std::to_string(i++), s.ext, text);
    std::string label = std::string(d.sample) + " " + d.what;
    Error e = expect_error(d.kind, [&] { read_hex_mesh(path); }, label);
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << label << ": message does not name the file: " << e.what();
    if (d.element >= 0) EXPECT_EQ(e.elements(), std::vector<int64_t>{d.element}) << label << ": " << e.what();
  }
}

TEST(HexReadSamples, BoundaryElementsAreIgnored) {
  // msh41 has a quad block, msh22 a point and a quad, inp an S4R shell, MEDIT a triangle: all skipped above.
  HexMesh m = read_hex_mesh(write_sample("boundary", "msh", sample("msh22").text));
  EXPECT_EQ(m.hexes.size(), 1u);
}

TEST(HexReadSamples, UnreadableAndEmpty) {
  auto dir = scratch_dir("unreadable");
  expect_error(ErrorKind::Unreadable, [&] { read_hex_mesh((dir / "missing.vtu").string()); }, "missing file");
  std::filesystem::create_directory(dir / "folder.msh");
  expect_error(ErrorKind::Unreadable, [&] { read_hex_mesh((dir / "folder.msh").string()); }, "folder");
  write_text(dir / "empty.hex", "");
  expect_error(ErrorKind::Truncated, [&] { read_hex_mesh((dir / "empty.hex").string()); }, "empty file");
}

TEST(HexReadSamples, WrittenFilesCutInTheMiddleAreTruncated) {
  HexMesh m = grid_mesh(3);
  for (const char* ext : {"hex", "vtu", "vtk", "msh", "mesh"}) {
    auto dir = scratch_dir(std::string("cut-") + ext);
    std::string path = (dir / (std::string("m.") + ext)).string();
    write_hex_mesh(path, m);
    std::string text = read_text(path);
    text.resize(text.rfind('\n', text.size() / 3) + 1);
    write_text(path, text);
    expect_error(ErrorKind::Truncated, [&] { read_hex_mesh(path); }, ext);
  }
}

TEST(HexReadSamples, SidecarErrorsNameTheSidecar) {
  auto dir = scratch_dir("sidecar-bad");
  std::string path = (dir / "m.vtk").string();
  write_hex_mesh(path, hanging_mesh());
  write_text(path + ".hanging.txt", "hanging 1\n1 2 1 999\n");
  Error e = expect_error(ErrorKind::Garbage, [&] { read_hex_mesh(path); }, "sidecar index");
  EXPECT_EQ(e.file(), path + ".hanging.txt");
}

// ---- never crash, never hang: random truncations, byte damage and noise must return or throw hexref::Error ----

void read_must_not_crash(const std::string& path, const std::string& label, int& errors) {
  try {
    read_hex_mesh(path);
  } catch (const Error&) {
    ++errors;
  } catch (const std::exception& e) {
    ADD_FAILURE() << label << ": " << e.what();
  }
}

void fuzz(const std::string& name, const std::string& ext, const std::string& valid) {
  std::mt19937_64 rng(12345);
  auto dir = scratch_dir("fuzz-" + name);
  const std::string path = (dir / ("f." + ext)).string();
  int errors = 0;
  const char palette[] = "0123456789-+.eE \n\t<>/=\"$*,#abcnaif\x00\xff";
  for (int iter = 0; iter < 300; ++iter) {  // truncations
    write_text(path, valid.substr(0, rng() % valid.size()));
    read_must_not_crash(path, name + " truncation", errors);
  }
  for (int iter = 0; iter < 300; ++iter) {  // a few damaged bytes
    std::string text = valid;
    int n = 1 + int(rng() % 6);
    for (int k = 0; k < n; ++k) {
      size_t at = rng() % text.size();
      switch (rng() % 3) {
        case 0: text[at] = palette[rng() % (sizeof palette - 1)]; break;
        case 1: text.insert(at, 1, palette[rng() % (sizeof palette - 1)]); break;
        default: text.erase(at, 1 + rng() % 8); break;
      }
      if (text.empty()) text = "x";
    }
    write_text(path, text);
    read_must_not_crash(path, name + " damage", errors);
  }
  for (int iter = 0; iter < 200; ++iter) {  // noise, sometimes after a valid first line
    std::string text = iter % 2 ? valid.substr(0, valid.find('\n') + 1) : std::string();
    size_t n = rng() % 300;
    for (size_t k = 0; k < n; ++k) text += char(rng() % 2 ? rng() % 256 : palette[rng() % (sizeof palette - 1)]);
    write_text(path, text);
    read_must_not_crash(path, name + " noise", errors);
  }
  EXPECT_GT(errors, 250) << name;  // many damaged files must be refused (.inp has no counts, so fewer)
}

TEST(HexReadFuzz, WrittenFiles) {
  const HexMesh m = hanging_mesh();
  for (const auto& [ext, version] : std::vector<std::pair<std::string, int>>{
           {"hex", 41}, {"vtu", 41}, {"vtk", 41}, {"msh", 41}, {"msh", 22}, {"inp", 41}, {"mesh", 41}}) {
    auto dir = scratch_dir("fuzz-src");
    std::string path = (dir / ("m." + ext)).string();
    HexWriteOptions o;
    o.msh_version = version;
    HexMesh plain = m;
    if (ext != "hex") plain.hanging.clear();
    write_hex_mesh(path, plain, o);
    auto t0 = std::chrono::steady_clock::now();
    fuzz(ext + std::to_string(version), ext, read_text(path));
    std::printf("[ fuzz ] %s%d: %.2f s\n", ext.c_str(), version, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
}

TEST(HexReadFuzz, HandWrittenFiles) {
  for (const Sample& s : kSamples) fuzz(std::string("sample-") + s.name, s.ext, s.text);
}

// ---- zlib-compressed VTU (vtkZLibDataCompressor), built here block by block as VTK writes it ----

std::string base64(const std::string& bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    uint32_t b = uint32_t(uint8_t(bytes[i])) << 16;
    if (i + 1 < bytes.size()) b |= uint32_t(uint8_t(bytes[i + 1])) << 8;
    if (i + 2 < bytes.size()) b |= uint8_t(bytes[i + 2]);
    out += kAlphabet[b >> 18 & 63];
    out += kAlphabet[b >> 12 & 63];
    out += i + 1 < bytes.size() ? kAlphabet[b >> 6 & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[b & 63] : '=';
  }
  return out;
}

template <class T>
std::string bytes_of(const std::vector<T>& v) {
  return std::string(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

// One array as vtkZLibDataCompressor lays it out: header [blocks, block size, last size, csize...] and the blocks.
struct ZArray {
  std::vector<uint64_t> header;
  std::vector<std::string> blocks;
  std::string header_bytes(int width) const {
    std::string out;
    for (uint64_t h : header) out.append(reinterpret_cast<const char*>(&h), size_t(width));  // little-endian host
    return out;
  }
  std::string block_bytes() const {
    std::string out;
    for (const auto& b : blocks) out += b;
    return out;
  }
};

// `full_last_as_zero`: VTK writes 0 as the last block size when the last block is full; meshio writes its size.
ZArray zlib_array(const std::string& data, size_t block, bool full_last_as_zero = true) {
  ZArray a;
  const size_t n = (data.size() + block - 1) / block;
  const size_t last = data.size() - (n ? (n - 1) * block : 0);
  a.header = {n, block, full_last_as_zero && last == block ? 0 : last};
  for (size_t b = 0; b < n; ++b) {
    const std::string in = data.substr(b * block, block);
    uLongf size = compressBound(uLong(in.size()));
    std::string out(size, '\0');
    compress2(reinterpret_cast<Bytef*>(out.data()), &size, reinterpret_cast<const Bytef*>(in.data()), uLong(in.size()), 6);
    out.resize(size);
    a.header.push_back(out.size());
    a.blocks.push_back(out);
  }
  return a;
}

enum class ZMode { Inline, Appended, AppendedBase64 };

// The unit cube hex with region 2; `damage` may edit the points array (192 bytes in 64-byte blocks: 3 blocks).
std::string compressed_vtu(ZMode mode, int width, const std::function<void(ZArray&)>& damage = {},
                           bool full_last_as_zero = true) {
  const std::vector<double> points = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
  struct Named { const char* parent; const char* name; const char* type; int ncomp; ZArray z; };
  std::vector<Named> arrays = {
      {"Points", "Points", "Float64", 3, zlib_array(bytes_of(points), 64, full_last_as_zero)},
      {"Cells", "connectivity", "Int64", 1, zlib_array(bytes_of(std::vector<int64_t>{0, 1, 2, 3, 4, 5, 6, 7}), 32768)},
      {"Cells", "offsets", "Int64", 1, zlib_array(bytes_of(std::vector<int64_t>{8}), 32768)},
      {"Cells", "types", "UInt8", 1, zlib_array(std::string(1, char(12)), 32768)},
      {"CellData", "region", "Int32", 1, zlib_array(bytes_of(std::vector<int32_t>{2}), 32768)}};
  if (damage) damage(arrays[0].z);
  std::string xml = "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
                    "header_type=\"" + std::string(width == 8 ? "UInt64" : "UInt32") +
                    "\" compressor=\"vtkZLibDataCompressor\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\"8\" NumberOfCells=\"1\">\n";
  std::string appended;
  const char* open = "";
  for (const Named& a : arrays) {
    if (std::string(open) != a.parent) {
      if (*open) xml += "</" + std::string(open) + ">\n";
      open = a.parent;
      xml += "<" + std::string(open) + ">\n";
    }
    xml += "<DataArray type=\"" + std::string(a.type) + "\" Name=\"" + a.name + "\" NumberOfComponents=\"" +
           std::to_string(a.ncomp) + "\" format=\"";
    if (mode == ZMode::Inline) {
      xml += "binary\">\n" + base64(a.z.header_bytes(width)) + base64(a.z.block_bytes()) + "\n</DataArray>\n";
    } else {
      xml += "appended\" offset=\"" + std::to_string(appended.size()) + "\"/>\n";
      appended += mode == ZMode::Appended ? a.z.header_bytes(width) + a.z.block_bytes()
                                          : base64(a.z.header_bytes(width)) + base64(a.z.block_bytes());
    }
  }
  xml += "</" + std::string(open) + ">\n</Piece>\n</UnstructuredGrid>\n";
  if (mode != ZMode::Inline)
    xml += "<AppendedData encoding=\"" + std::string(mode == ZMode::Appended ? "raw" : "base64") + "\">\n_" + appended +
           "\n</AppendedData>\n";
  return xml + "</VTKFile>\n";
}

const std::pair<ZMode, const char*> kZModes[] = {
    {ZMode::Inline, "inline"}, {ZMode::Appended, "appended raw"}, {ZMode::AppendedBase64, "appended base64"}};

TEST(HexReadCompressed, HandBuiltFilesRead) {
  int i = 0;
  for (const auto& [mode, label] : kZModes)
    for (int width : {4, 8})
      for (bool zero_last : {true, false}) {
        const std::string what = std::string(label) + " UInt" + std::to_string(8 * width) + (zero_last ? " last=0" : "");
        HexMesh m = read_hex_mesh(write_sample("zlib-" + std::to_string(i++), "vtu", compressed_vtu(mode, width, {}, zero_last)));
        ASSERT_EQ(m.hexes.size(), 1u) << what;
        EXPECT_EQ(m.hexes[0], (Hex{0, 1, 2, 3, 4, 5, 6, 7})) << what;
        EXPECT_EQ(m.vertices[6], (Vec3{1, 1, 1})) << what;
        EXPECT_EQ(m.vertices[7], (Vec3{0, 1, 1})) << what;
        EXPECT_EQ(m.region, std::vector<int32_t>{2}) << what;
      }
}

struct ZDamage {
  const char* what;
  std::function<void(ZArray&)> edit;
  ErrorKind kind;
};

const ZDamage kZDamage[] = {
    {"last block cut short", [](ZArray& z) { z.blocks[2].resize(z.blocks[2].size() - 3); }, ErrorKind::Truncated},
    {"compressed size says more than there is", [](ZArray& z) { z.header[3 + 2] += 1000; }, ErrorKind::Truncated},
    {"compressed size cuts the stream", [](ZArray& z) { z.header[3 + 1] -= 3; }, ErrorKind::Truncated},
    {"bytes after a block's stream", [](ZArray& z) { z.blocks[0] += "xy"; z.header[3] += 2; }, ErrorKind::Garbage},
    {"block size too small", [](ZArray& z) { z.header[1] = 60; }, ErrorKind::Garbage},
    {"block size too large", [](ZArray& z) { z.header[1] = 70; }, ErrorKind::Garbage},
    {"last block larger than a block", [](ZArray& z) { z.header[2] = 65; }, ErrorKind::Garbage},
    {"block size zero", [](ZArray& z) { z.header[1] = 0; }, ErrorKind::Garbage},
    {"block count beyond the file", [](ZArray& z) { z.header[0] = 0xffffffffu; }, ErrorKind::Truncated},
    {"no blocks", [](ZArray& z) { z.header = {0, 64, 0}; z.blocks.clear(); }, ErrorKind::Garbage},
    {"block claims 2 GiB", [](ZArray& z) { z.header[1] = uint64_t(1) << 31; z.header[2] = 0; }, ErrorKind::Garbage},
    {"bad zlib stream", [](ZArray& z) { for (size_t k = 2; k < z.blocks[1].size(); ++k) z.blocks[1][k] ^= char(0x5a); },
     ErrorKind::Garbage},
    {"bad zlib header", [](ZArray& z) { z.blocks[0][0] = 0x00; }, ErrorKind::Garbage},
    {"bad checksum", [](ZArray& z) { z.blocks[2].back() ^= char(1); }, ErrorKind::Garbage},
};

TEST(HexReadCompressed, DamageGivesTheNamedError) {
  int i = 0;
  for (const auto& [mode, label] : kZModes)
    for (int width : {4, 8})
      for (const ZDamage& d : kZDamage) {
        const std::string what = std::string(label) + " UInt" + std::to_string(8 * width) + ": " + d.what;
        const std::string path = write_sample("zlib-damage-" + std::to_string(i++), "vtu", compressed_vtu(mode, width, d.edit));
        Error e = expect_error(d.kind, [&] { read_hex_mesh(path); }, what);
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << what << ": message does not name the file: " << e.what();
        EXPECT_NE(std::string(e.what()).find("Points"), std::string::npos) << what << ": message does not name the array: " << e.what();
      }
}

TEST(HexReadCompressed, CutFilesAreTruncated) {
  for (const auto& [mode, label] : kZModes) {
    const std::string text = compressed_vtu(mode, 8);
    for (size_t keep : {text.size() / 2, text.size() * 3 / 4, text.size() - 30}) {
      const std::string path = write_sample("zlib-cut", "vtu", text.substr(0, keep));
      expect_error(ErrorKind::Truncated, [&] { read_hex_mesh(path); }, std::string(label) + " cut at " + std::to_string(keep));
    }
  }
}

TEST(HexReadFuzz, CompressedFiles) {
  for (const auto& [mode, label] : kZModes)
    for (int width : {4, 8}) {
      std::string name = std::string("zlib-") + label + "-" + std::to_string(width);
      std::replace(name.begin(), name.end(), ' ', '-');
      fuzz(name, "vtu", compressed_vtu(mode, width));
    }
}

}  // namespace
}  // namespace hexref::testing
