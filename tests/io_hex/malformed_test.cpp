// Hand-written files of each format (as other tools write them), and what each kind of damage must give.
#include <chrono>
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
    {"vtu", "compressed", "byte_order=\"LittleEndian\"", "byte_order=\"LittleEndian\" compressor=\"vtkZLibDataCompressor\"",
     ErrorKind::UnsupportedFormat, -1},
    {"vtu", "tetra cell", ">12<", ">10<", ErrorKind::Garbage, 0},
    {"vtu", "appended", "format=\"ascii\">8<", "format=\"appended\" offset=\"0\">8<", ErrorKind::UnsupportedFormat, -1},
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

}  // namespace
}  // namespace hexref::testing
