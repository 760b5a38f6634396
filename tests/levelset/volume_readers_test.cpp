// Volume readers (S4): every format and encoding, every sample type in both byte orders, geometry honoured,
// and a named error for each kind of bad file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>

#include "core/error.h"
#include "levelset/volume_files.h"
#include "support/test_support.h"

namespace hexref::testing {
namespace {

namespace fs = std::filesystem;

void expect_same(const ScalarVolume& got, const ScalarVolume& want) {
  EXPECT_EQ(got.dims, want.dims);
  EXPECT_EQ(got.spacing, want.spacing);
  EXPECT_EQ(got.origin, want.origin);
  EXPECT_EQ(got.values, want.values);
}

ErrorKind kind_of(const fs::path& p) {
  try {
    read_volume(p.string());
  } catch (const Error& e) {
    return e.kind();
  }
  ADD_FAILURE() << p << " was read without error";
  return ErrorKind::InvariantViolated;
}

const ScalarType kTypes[] = {ScalarType::Int8,   ScalarType::UInt8, ScalarType::Int16,   ScalarType::UInt16,
                             ScalarType::Int32,  ScalarType::UInt32, ScalarType::Float32, ScalarType::Float64};

TEST(VolumeReaders, MetaImageEveryTypeAndByteOrder) {
  const fs::path dir = scratch_dir("vol-mhd");
  ScalarVolume v = test_volume();
  for (ScalarType t : kTypes)
    for (bool big : {false, true}) {
      ScalarVolume w = v;
      // Values that need the full width (and a sign) where the type has them, so a wrong order is visible.
      for (double& x : w.values) {
        if (t == ScalarType::Int16) x = x * 300 - 15000;
        if (t == ScalarType::UInt16) x = x * 600;
        if (t == ScalarType::Int32) x = x * 2e7 - 1e9;
        if (t == ScalarType::UInt32) x = x * 4e7;
        if (t == ScalarType::Float32) x = x * 0.25 - 3;
        if (t == ScalarType::Float64) x = x * 1e-3 - 1.0 / 3;
        if (t == ScalarType::Int8) x -= 50;
      }
      const std::string name = std::string(metaimage_type(t)) + (big ? "-be" : "-le");
      const ScalarVolume got = read_volume(write_mhd(dir, name, w, t, big).string());
      expect_same(got, w);
      EXPECT_EQ(got.format, "mhd") << name;
    }
}

TEST(VolumeReaders, MetaImageCompressedAndAttached) {
  const fs::path dir = scratch_dir("vol-mha");
  const ScalarVolume v = test_volume();
  const std::string raw = encode(v.values, ScalarType::UInt16, true);
  write_bytes(dir / "z.zraw", gzip(raw, false));
  write_bytes(dir / "z.mhd", metaimage_header(v, ScalarType::UInt16, true, "z.zraw", true));
  expect_same(read_volume((dir / "z.mhd").string()), v);
  write_bytes(dir / "a.mha", metaimage_header(v, ScalarType::UInt16, true, "LOCAL") + raw);
  expect_same(read_volume((dir / "a.mha").string()), v);
}

std::string nrrd_header(const ScalarVolume& v, const std::string& type, const std::string& endian,
                        const std::string& encoding, const std::string& data_file) {
  std::ostringstream h;
  h << "NRRD0004\n# a comment\ntype: " << type << "\ndimension: 3\nsizes: " << dims_text(v) << "\nspacings: "
    << v.spacing.x << " " << v.spacing.y << " " << v.spacing.z << "\naxis mins: " << v.origin.x << " " << v.origin.y
    << " " << v.origin.z << "\nendian: " << endian << "\nencoding: " << encoding << "\n";
  if (!data_file.empty()) h << "data file: " << data_file << "\n";
  return h.str();
}

TEST(VolumeReaders, NrrdRawGzipAsciiAndSpaceDirections) {
  const fs::path dir = scratch_dir("vol-nrrd");
  const ScalarVolume v = test_volume();
  write_bytes(dir / "d.raw", encode(v.values, ScalarType::Int16, true));
  write_bytes(dir / "d.nhdr", nrrd_header(v, "short", "big", "raw", "d.raw"));
  ScalarVolume got = read_volume((dir / "d.nhdr").string());
  expect_same(got, v);
  EXPECT_EQ(got.format, "nrrd-raw");
  write_bytes(dir / "g.nrrd", nrrd_header(v, "float", "little", "gzip", "") + "\n" +
                                  gzip(encode(v.values, ScalarType::Float32, false)));
  got = read_volume((dir / "g.nrrd").string());
  expect_same(got, v);
  EXPECT_EQ(got.format, "nrrd-gzip");
  std::string ascii;
  for (double x : v.values) ascii += std::to_string(static_cast<int>(x)) + "\n";
  write_bytes(dir / "t.nrrd", nrrd_header(v, "int", "little", "ascii", "") + "\n" + ascii);
  expect_same(read_volume((dir / "t.nrrd").string()), v);
  // Geometry as space directions and a space origin instead of spacings and axis mins.
  std::ostringstream h;
  h << "NRRD0005\ntype: uint8\ndimension: 3\nsizes: " << dims_text(v) << "\nspace: right-anterior-superior\n"
    << "space directions: (0.5,0,0) (0,1.25,0) (0,0,2)\nspace origin: (-1,2.5,10)\nencoding: raw\n\n";
  write_bytes(dir / "s.nrrd", h.str() + encode(v.values, ScalarType::UInt8, false));
  expect_same(read_volume((dir / "s.nrrd").string()), v);
}

std::string legacy_vtk(const ScalarVolume& v, bool binary, const std::string& type) {
  std::ostringstream h;
  h << "# vtk DataFile Version 3.0\ntest volume\n" << (binary ? "BINARY" : "ASCII") << "\nDATASET STRUCTURED_POINTS\n"
    << "DIMENSIONS " << dims_text(v) << "\nSPACING " << v.spacing.x << " " << v.spacing.y << " " << v.spacing.z
    << "\nORIGIN " << v.origin.x << " " << v.origin.y << " " << v.origin.z << "\nPOINT_DATA " << v.count()
    << "\nSCALARS density " << type << " 1\nLOOKUP_TABLE default\n";
  return h.str();
}

TEST(VolumeReaders, LegacyVtkAsciiAndBinary) {
  const fs::path dir = scratch_dir("vol-vtk");
  const ScalarVolume v = test_volume();
  std::string ascii;
  for (double x : v.values) ascii += std::to_string(x) + (ascii.size() % 7 ? " " : "\n");
  write_bytes(dir / "a.vtk", legacy_vtk(v, false, "float") + ascii + "\n");
  ScalarVolume got = read_volume((dir / "a.vtk").string());
  expect_same(got, v);
  EXPECT_EQ(got.format, "vtk-ascii");
  write_bytes(dir / "b.vtk", legacy_vtk(v, true, "unsigned_short") + encode(v.values, ScalarType::UInt16, true) + "\n");
  got = read_volume((dir / "b.vtk").string());
  expect_same(got, v);
  EXPECT_EQ(got.format, "vtk-binary");
}

std::string vti(const ScalarVolume& v, const std::string& attrs, const std::string& type, const std::string& array_attrs,
                const std::string& body, const std::string& appended = "") {
  std::ostringstream s;
  const std::string extent = "0 " + std::to_string(v.dims[0] - 1) + " 0 " + std::to_string(v.dims[1] - 1) + " 0 " +
                             std::to_string(v.dims[2] - 1);
  s << "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\" " << attrs << ">\n"
    << "  <ImageData WholeExtent=\"" << extent << "\" Origin=\"" << v.origin.x << " " << v.origin.y << " " << v.origin.z
    << "\" Spacing=\"" << v.spacing.x << " " << v.spacing.y << " " << v.spacing.z << "\">\n"
    << "  <Piece Extent=\"" << extent << "\">\n    <PointData Scalars=\"s\">\n"
    << "      <DataArray type=\"Float32\" Name=\"other\" format=\"ascii\">1 2 3</DataArray>\n"
    << "      <DataArray type=\"" << type << "\" Name=\"s\" " << array_attrs << ">" << body << "</DataArray>\n"
    << "    </PointData>\n    <CellData>\n    </CellData>\n  </Piece>\n  </ImageData>\n"
    << appended << "</VTKFile>\n";
  return s.str();
}

TEST(VolumeReaders, VtiAsciiBinaryAppendedCompressed) {
  const fs::path dir = scratch_dir("vol-vti");
  const ScalarVolume v = test_volume();
  const std::string raw = encode(v.values, ScalarType::Int32, false);
  std::string ascii;
  for (double x : v.values) ascii += " " + std::to_string(static_cast<int>(x));
  struct Case { std::string name, file, format; };
  std::vector<Case> cases;
  auto add = [&](const std::string& name, const std::string& text, const std::string& format) {
    write_bytes(dir / (name + ".vti"), text);
    cases.push_back({name, (dir / (name + ".vti")).string(), format});
  };
  const std::string le = "byte_order=\"LittleEndian\" header_type=\"UInt32\"";
  add("ascii", vti(v, le, "Int32", "format=\"ascii\"", ascii), "vti-ascii");
  // VTK encodes the header and the data as two base64 blocks.
  add("binary", vti(v, le, "Int32", "format=\"binary\"", base64(uint32_le(raw.size())) + base64(raw)), "vti-binary");
  add("appended-raw", vti(v, le, "Int32", "format=\"appended\" offset=\"0\"", "",
                          "  <AppendedData encoding=\"raw\">\n   _" + uint32_le(raw.size()) + raw + "\n  </AppendedData>\n"),
      "vti-appended-raw");
  add("appended-b64", vti(v, le, "Int32", "format=\"appended\" offset=\"0\"", "",
                          "  <AppendedData encoding=\"base64\">\n   _" + base64(uint32_le(raw.size())) + base64(raw) +
                              "\n  </AppendedData>\n"),
      "vti-appended-base64");
  // vtkZLibDataCompressor: one block; header [1, block size, last size, compressed size].
  const std::string z = gzip(raw, false);
  const std::string zhead = uint32_le(1) + uint32_le(raw.size()) + uint32_le(raw.size()) + uint32_le(z.size());
  add("zlib", vti(v, le + " compressor=\"vtkZLibDataCompressor\"", "Int32", "format=\"binary\"", base64(zhead) + base64(z)),
      "vti-binary-zlib");
  // Big-endian with 64-bit headers, appended raw.
  const std::string be_raw = encode(v.values, ScalarType::Float64, true);
  add("be64", vti(v, "byte_order=\"BigEndian\" header_type=\"UInt64\"", "Float64", "format=\"appended\" offset=\"0\"", "",
                  "<AppendedData encoding=\"raw\">_" + std::string(7, '\0') + std::string(1, char(be_raw.size())) + be_raw +
                      "</AppendedData>\n"),
      "vti-appended-raw");
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const ScalarVolume got = read_volume(c.file);
    expect_same(got, v);
    EXPECT_EQ(got.format, c.format);
  }
}

TEST(VolumeReaders, BadFilesGiveNamedErrors) {
  const fs::path dir = scratch_dir("vol-bad");
  const ScalarVolume v = test_volume();
  const std::string raw = encode(v.values, ScalarType::Int16, false);
  auto mhd = [&](const std::string& name, const std::string& header, const std::string& data) {
    write_bytes(dir / (name + ".raw"), data);
    write_bytes(dir / (name + ".mhd"), header);
    return dir / (name + ".mhd");
  };
  const std::string good = metaimage_header(v, ScalarType::Int16, false, "short.raw");
  EXPECT_EQ(kind_of(mhd("short", good, raw.substr(0, raw.size() - 1))), ErrorKind::Truncated);
  EXPECT_EQ(kind_of(mhd("long", metaimage_header(v, ScalarType::Int16, false, "long.raw"), raw + "xx")), ErrorKind::Garbage);
  std::string no_dims = metaimage_header(v, ScalarType::Int16, false, "nodims.raw");
  no_dims.erase(no_dims.find("DimSize"), no_dims.find('\n', no_dims.find("DimSize")) - no_dims.find("DimSize") + 1);
  EXPECT_EQ(kind_of(mhd("nodims", no_dims, raw)), ErrorKind::Garbage);
  std::string bad_type = metaimage_header(v, ScalarType::Int16, false, "type.raw");
  bad_type.replace(bad_type.find("MET_SHORT"), 9, "MET_LONG_LONG");
  EXPECT_EQ(kind_of(mhd("type", bad_type, raw)), ErrorKind::UnsupportedFormat);
  std::string zero = metaimage_header(v, ScalarType::Int16, false, "zero.raw");
  zero.replace(zero.find("DimSize = 4"), 11, "DimSize = 0");
  EXPECT_EQ(kind_of(mhd("zero", zero, raw)), ErrorKind::Garbage);
  std::string bad_spacing = metaimage_header(v, ScalarType::Int16, false, "sp.raw");
  bad_spacing.replace(bad_spacing.find("ElementSpacing = 0.5"), 20, "ElementSpacing = -.5");
  EXPECT_EQ(kind_of(mhd("sp", bad_spacing, raw)), ErrorKind::Garbage);
  std::vector<double> nan_values = v.values;
  nan_values[5] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(kind_of(mhd("nan", metaimage_header(v, ScalarType::Float32, false, "nan.raw"),
                        encode(nan_values, ScalarType::Float32, false))),
            ErrorKind::NonFinite);
  EXPECT_EQ(kind_of(mhd("missing", metaimage_header(v, ScalarType::Int16, false, "absent.raw"), raw)), ErrorKind::Unreadable);
  EXPECT_EQ(kind_of(dir / "nothing.mhd"), ErrorKind::Unreadable);

  write_bytes(dir / "magic.nrrd", "NRRX0004\ntype: short\n");
  EXPECT_EQ(kind_of(dir / "magic.nrrd"), ErrorKind::Garbage);
  write_bytes(dir / "gz.nrrd", nrrd_header(v, "short", "little", "gzip", "") + "\n" + std::string("\x1f\x8b\x08garbage", 10));
  EXPECT_EQ(kind_of(dir / "gz.nrrd"), ErrorKind::Garbage);
  const std::string gz = gzip(raw);
  write_bytes(dir / "gzshort.nrrd", nrrd_header(v, "short", "little", "gzip", "") + "\n" + gz.substr(0, gz.size() / 2));
  EXPECT_EQ(kind_of(dir / "gzshort.nrrd"), ErrorKind::Truncated);
  write_bytes(dir / "nosizes.nrrd", "NRRD0004\ntype: short\ndimension: 3\nencoding: raw\n\n" + raw);
  EXPECT_EQ(kind_of(dir / "nosizes.nrrd"), ErrorKind::Garbage);

  std::string pd = legacy_vtk(v, false, "float");
  pd.replace(pd.find("POINT_DATA 24"), 13, "POINT_DATA 25");
  write_bytes(dir / "pd.vtk", pd + "1 2 3\n");
  EXPECT_EQ(kind_of(dir / "pd.vtk"), ErrorKind::Garbage);
  write_bytes(dir / "few.vtk", legacy_vtk(v, false, "float") + "1 2 3\n");
  EXPECT_EQ(kind_of(dir / "few.vtk"), ErrorKind::Truncated);
  write_bytes(dir / "grid.vtk", "# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\n");
  EXPECT_EQ(kind_of(dir / "grid.vtk"), ErrorKind::UnsupportedFormat);

  const std::string le = "byte_order=\"LittleEndian\" header_type=\"UInt32\"";
  const std::string r32 = encode(v.values, ScalarType::Int32, false);
  write_bytes(dir / "cut.vti", vti(v, le, "Int32", "format=\"binary\"", base64(uint32_le(r32.size())) + base64(r32).substr(0, 40)));
  EXPECT_EQ(kind_of(dir / "cut.vti"), ErrorKind::Truncated);
  write_bytes(dir / "size.vti", vti(v, le, "Int32", "format=\"binary\"", base64(uint32_le(r32.size() - 4)) + base64(r32)));
  EXPECT_EQ(kind_of(dir / "size.vti"), ErrorKind::Garbage);
  std::string rotated = vti(v, le, "Int32", "format=\"binary\"", base64(uint32_le(r32.size())) + base64(r32));
  rotated.insert(rotated.find("Spacing="), "Direction=\"0 1 0 1 0 0 0 0 1\" ");
  write_bytes(dir / "rot.vti", rotated);
  EXPECT_EQ(kind_of(dir / "rot.vti"), ErrorKind::UnsupportedFormat);
  write_bytes(dir / "poly.vti", "<VTKFile type=\"PolyData\"></VTKFile>");
  EXPECT_EQ(kind_of(dir / "poly.vti"), ErrorKind::UnsupportedFormat);
  write_bytes(dir / "x.img", "");
  EXPECT_EQ(kind_of(dir / "x.img"), ErrorKind::UnsupportedFormat);
}

TEST(VolumeReaders, SharedHeadsBothHeadersAgree) {
  const fs::path vols = source_dir().parent_path() / "shared" / "data" / "volumes";
  if (!fs::is_directory(vols)) GTEST_SKIP() << "no shared volumes";
  for (const char* name : {"headsq/headsq", "cthead/CThead"}) {
    const ScalarVolume a = read_volume((vols / (std::string(name) + ".mhd")).string());
    const ScalarVolume b = read_volume((vols / (std::string(name) + ".nhdr")).string());
    expect_same(a, b);
  }
  const ScalarVolume ct = read_volume((vols / "cthead/CThead.mhd").string());
  EXPECT_EQ(ct.dims, (std::array<int64_t, 3>{256, 256, 113}));
  EXPECT_EQ(ct.spacing, (Vec3{1, 1, 2}));
  // Big-endian read right: a clean CT has no negative values (little-endian gives noise down to -32768).
  EXPECT_GE(*std::min_element(ct.values.begin(), ct.values.end()), 0);
}

}  // namespace
}  // namespace hexref::testing

namespace hexref::testing {
namespace {

// The readers against files that VTK 9 itself writes (XML ImageData in every data mode, with and without zlib,
// legacy structured points, MetaImage). Skips where VTK's Python bindings are not installed.
TEST(VolumeReaders, FilesWrittenByVtk) {
  if (std::system("/usr/bin/python3 -c 'import vtk' >/dev/null 2>&1") != 0) GTEST_SKIP() << "no python3-vtk9";
  const fs::path dir = scratch_dir("vol-vtk-written");
  const std::string cmd = "/usr/bin/python3 '" + (source_dir() / "tests/levelset/vtk_write_volumes.py").string() + "' '" +
                          dir.string() + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  ScalarVolume want;
  want.dims = {5, 4, 3};
  want.spacing = {0.5, 1.25, 2};
  want.origin = {-1, 2.5, 10};
  for (int i = 0; i < 60; ++i) want.values.push_back((i * 37) % 101 * 300 - 15000);
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!is_volume_file(entry.path().string())) continue;
    SCOPED_TRACE(entry.path().filename().string());
    expect_same(read_volume(entry.path().string()), want);
    ++files;
  }
  EXPECT_EQ(files, 10);
}

}  // namespace
}  // namespace hexref::testing
