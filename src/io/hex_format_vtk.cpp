// VTK legacy ASCII (.vtk) and VTK XML UnstructuredGrid (.vtu). Node order: VTK_HEXAHEDRON (type 12), 0-based,
// identical to hexref's; no permutation.
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <optional>
#include <tuple>

#include "io/hex_io_detail.h"
#include "io/scalar_type.h"
#include "io/vtk_binary.h"
#include "io/xml_scanner.h"

namespace hexref::detail {

static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 is written as raw doubles");
static_assert(std::endian::native == std::endian::little, "VTU binary I/O assumes a little-endian host");

constexpr int kVtkHexahedron = 12;

namespace {

// What both VTK readers collect before the mesh is assembled and checked.
struct VtkCells {
  std::vector<int64_t> connectivity;
  std::vector<int64_t> offsets;  // ncells + 1 entries, offsets[0] == 0
  std::vector<int64_t> types;
};

// Turns VTK cells into hexes: every cell must be type 12 with 8 nodes in range (Garbage naming the cell).
void assemble_hexes(const std::string& path, const VtkCells& c, size_t num_points, HexMesh& m) {
  const size_t ncells = c.types.size();
  if (c.offsets.size() != ncells + 1)
    throw Error(ErrorKind::Garbage, path + ": " + std::to_string(ncells) + " cell types for " +
                                        std::to_string(c.offsets.size() - 1) + " cells", path);
  m.hexes.resize(ncells);
  for (size_t i = 0; i < ncells; ++i) {
    auto cell = [&](const std::string& msg) {
      throw Error(ErrorKind::Garbage, path + ": cell " + std::to_string(i) + " " + msg, path, {int64_t(i)});
    };
    if (c.types[i] != kVtkHexahedron)
      cell("has VTK type " + std::to_string(c.types[i]) + ", not a linear hexahedron (12)");
    int64_t begin = c.offsets[i], end = c.offsets[i + 1];
    if (begin < 0 || end > int64_t(c.connectivity.size()) || end - begin != 8) cell("does not have 8 nodes");
    for (int k = 0; k < 8; ++k) {
      int64_t v = c.connectivity[static_cast<size_t>(begin + k)];
      if (v < 0 || uint64_t(v) >= num_points)
        cell("uses point " + std::to_string(v) + ", out of range 0.." + std::to_string(int64_t(num_points) - 1));
      m.hexes[i][k] = static_cast<uint32_t>(v);
    }
  }
}

// Region/level values as int32 (floating types are accepted when they hold integers).
int32_t to_int32(Cursor& in, double v, const char* name) {
  if (!(v >= INT32_MIN && v <= INT32_MAX) || v != std::floor(v))
    in.fail(ErrorKind::Garbage, std::string(name) + " value is not a 32-bit integer");
  return static_cast<int32_t>(v);
}

// ---- legacy writer ----

void put_vtk_column(OutBuffer& out, const char* name, const std::vector<int32_t>& values) {
  out.put("SCALARS ");
  out.put(name);
  out.put(" int 1\nLOOKUP_TABLE default\n");
  for (int32_t v : values) {
    out.put_int(v);
    out.put('\n');
  }
}

}  // namespace

void write_vtk(OutBuffer& out, const HexMesh& m) {
  out.put("# vtk DataFile Version 3.0\nhexref hexahedral mesh\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS ");
  out.put_int(int64_t(m.vertices.size()));
  out.put(" double\n");
  for (const Vec3& p : m.vertices) {
    out.put_xyz(p);
    out.put('\n');
  }
  out.put("CELLS ");
  out.put_int(int64_t(m.hexes.size()));
  out.put(' ');
  out.put_int(int64_t(m.hexes.size()) * 9);
  out.put('\n');
  for (const Hex& h : m.hexes) {
    out.put('8');
    for (uint32_t v : h) {
      out.put(' ');
      out.put_int(v);
    }
    out.put('\n');
  }
  out.put("CELL_TYPES ");
  out.put_int(int64_t(m.hexes.size()));
  out.put('\n');
  for (size_t i = 0; i < m.hexes.size(); ++i) out.put("12\n");
  if (m.region.empty() && m.level.empty()) return;
  out.put("CELL_DATA ");
  out.put_int(int64_t(m.hexes.size()));
  out.put('\n');
  if (!m.region.empty()) put_vtk_column(out, "region", m.region);
  if (!m.level.empty()) put_vtk_column(out, "level", m.level);
}

// ---- legacy reader ----

namespace {

class VtkLegacyReader {
 public:
  VtkLegacyReader(const std::string& path, std::string_view data) : path_(path), in_(path, data) {}

  HexMesh read() {
    std::string_view header = in_.rest_of_line();
    if (header.substr(0, 22) != "# vtk DataFile Version")
      in_.fail(ErrorKind::Garbage, "not a VTK legacy file (first line " + quote_token(header) + ")");
    if (in_.remaining() == 0) in_.fail(ErrorKind::Truncated, "missing title line");
    in_.rest_of_line();  // title
    std::string_view encoding = in_.token("ASCII or BINARY");
    if (encoding == "BINARY") in_.fail(ErrorKind::UnsupportedFormat, "binary legacy VTK is not supported (use ASCII)");
    if (encoding != "ASCII") in_.fail(ErrorKind::Garbage, "expected ASCII, got " + quote_token(encoding));
    while (!in_.at_end()) section(in_.token("section keyword"));
    if (!have_points_) in_.fail(ErrorKind::Truncated, "no POINTS section");
    if (have_cells_ != have_types_) in_.fail(ErrorKind::Truncated, "CELLS and CELL_TYPES must both be present");
    if (!have_cells_) cells_.offsets.assign(1, 0);
    assemble_hexes(path_, cells_, mesh_.vertices.size(), mesh_);
    if (!mesh_.region.empty() && mesh_.region.size() != mesh_.hexes.size())
      in_.fail(ErrorKind::Garbage, "region has " + std::to_string(mesh_.region.size()) + " values for " +
                                       std::to_string(mesh_.hexes.size()) + " cells");
    if (!mesh_.level.empty() && mesh_.level.size() != mesh_.hexes.size())
      in_.fail(ErrorKind::Garbage, "level has the wrong number of values");
    return std::move(mesh_);
  }

 private:
  void section(std::string_view key) {
    if (key == "DATASET") {
      std::string_view kind = in_.token("dataset type");
      if (kind != "UNSTRUCTURED_GRID")
        in_.fail(ErrorKind::UnsupportedFormat, "dataset " + quote_token(kind) + " is not an UNSTRUCTURED_GRID");
    } else if (key == "POINTS") {
      points();
    } else if (key == "CELLS") {
      cells();
    } else if (key == "CELL_TYPES") {
      int64_t n = in_.integer("cell count", 0, UINT32_MAX);
      in_.check_count(n, 2, "cell types");
      cells_.types.resize(static_cast<size_t>(n));
      for (auto& t : cells_.types) t = in_.integer("cell type");
      have_types_ = true;
    } else if (key == "CELL_DATA" || key == "POINT_DATA") {
      attribute_count_ = in_.integer("data count", 0, UINT32_MAX);
      in_.check_count(attribute_count_, 2, "data values");
      in_cell_data_ = key == "CELL_DATA";
    } else if (key == "SCALARS") {
      std::string name(in_.token("array name"));
      in_.token("data type");
      int64_t ncomp = 1;
      int64_t parsed = 0;
      if (parse_int(in_.peek(), parsed)) ncomp = in_.integer("component count", 1, 16);
      if (in_.peek() == "LOOKUP_TABLE") {
        in_.token("LOOKUP_TABLE");
        in_.token("lookup table name");
      }
      values(name, ncomp);
    } else if (key == "FIELD") {
      in_.token("field name");
      int64_t narrays = in_.integer("array count", 0, 1 << 20);
      for (int64_t a = 0; a < narrays; ++a) {
        std::string name(in_.token("array name"));
        if (name == "METADATA") {
          metadata();
          --a;
          continue;
        }
        int64_t ncomp = in_.integer("component count", 1, 1 << 20);
        int64_t ntuples = in_.integer("tuple count", 0, UINT32_MAX);
        in_.token("data type");
        values(name, ncomp, ntuples);
      }
    } else if (key == "VECTORS" || key == "NORMALS" || key == "TENSORS") {
      in_.token("array name");
      in_.token("data type");
      values("", key == "TENSORS" ? 9 : 3);
    } else if (key == "TEXTURE_COORDINATES") {
      in_.token("array name");
      int64_t dim = in_.integer("dimension", 1, 3);
      in_.token("data type");
      values("", dim);
    } else if (key == "COLOR_SCALARS") {
      in_.token("array name");
      values("", in_.integer("component count", 1, 16));
    } else if (key == "LOOKUP_TABLE") {
      in_.token("table name");
      int64_t n = in_.integer("table size", 0, UINT32_MAX);
      in_.check_count(n, 8, "lookup table entries");
      for (int64_t i = 0; i < 4 * n; ++i) in_.token("table entry");
    } else if (key == "METADATA") {
      metadata();
    } else {
      in_.set_pos(in_.pos() - key.size());
      in_.fail(ErrorKind::Garbage, "unknown section " + quote_token(key));
    }
  }

  // VTK 9 writes METADATA blocks (information keys) ended by a blank line; they carry nothing we need.
  void metadata() {
    in_.rest_of_line();
    while (in_.remaining() > 0) {
      std::string_view line = in_.rest_of_line();
      if (line.find_first_not_of(" \t") == std::string_view::npos) break;
    }
  }

  void points() {
    int64_t n = in_.integer("point count", 0, UINT32_MAX);
    in_.token("data type");
    in_.check_count(n, 6, "points");
    mesh_.vertices.resize(static_cast<size_t>(n));
    for (int64_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) mesh_.vertices[size_t(i)][k] = in_.real("coordinate of point", i);
    have_points_ = true;
  }

  void cells() {
    int64_t a = in_.integer("cell count", 0, UINT32_MAX);
    int64_t b = in_.integer("cell list size", 0, INT64_MAX / 2);
    if (in_.peek() == "OFFSETS") {  // version 5: OFFSETS (a values) then CONNECTIVITY (b values)
      in_.token("OFFSETS");
      in_.token("offset type");
      in_.check_count(a + b, 2, "cell entries");
      cells_.offsets.resize(static_cast<size_t>(a));
      for (auto& o : cells_.offsets) o = in_.integer("offset", 0, b);
      in_.expect("CONNECTIVITY");
      in_.token("connectivity type");
      cells_.connectivity.resize(static_cast<size_t>(b));
      for (auto& v : cells_.connectivity) v = in_.integer("point index");
      if (cells_.offsets.empty()) cells_.offsets.push_back(0);
      if (cells_.offsets.front() != 0 || cells_.offsets.back() != b)
        in_.fail(ErrorKind::Garbage, "cell offsets do not span the connectivity");
    } else {  // version 3: a lines "n i1 ... in", b numbers in total
      in_.check_count(b, 2, "cell entries");
      cells_.offsets.assign(1, 0);
      cells_.offsets.reserve(static_cast<size_t>(a) + 1);
      cells_.connectivity.reserve(static_cast<size_t>(b));
      int64_t used = 0;
      for (int64_t i = 0; i < a; ++i) {
        int64_t n = in_.integer("cell size", 0, b - used - 1);
        used += n + 1;
        for (int64_t k = 0; k < n; ++k) cells_.connectivity.push_back(in_.integer("point index"));
        cells_.offsets.push_back(int64_t(cells_.connectivity.size()));
      }
      if (used != b) in_.fail(ErrorKind::Garbage, "CELLS size " + std::to_string(b) + " does not match the cells");
    }
    have_cells_ = true;
  }

  // Reads (or skips) ncomp*ntuples values; keeps "region"/"level" of the cell data.
  void values(const std::string& name, int64_t ncomp, int64_t ntuples = -1) {
    if (ntuples < 0) ntuples = attribute_count_;
    in_.check_count(ncomp * ntuples, 2, "values");
    std::vector<int32_t>* target = nullptr;
    if (in_cell_data_ && ncomp == 1 && name == "region") target = &mesh_.region;
    if (in_cell_data_ && ncomp == 1 && name == "level") target = &mesh_.level;
    if (!target) {
      for (int64_t i = 0; i < ncomp * ntuples; ++i) in_.token("value");
      return;
    }
    target->resize(static_cast<size_t>(ntuples));
    for (auto& v : *target) {
      int64_t iv = 0;
      double dv = 0;
      std::string_view t = in_.peek();
      if (parse_int(t, iv) && iv >= INT32_MIN && iv <= INT32_MAX) {
        in_.token("value");
        v = static_cast<int32_t>(iv);
      } else {
        dv = in_.real(name);
        v = to_int32(in_, dv, name.c_str());
      }
    }
  }

  const std::string& path_;
  Cursor in_;
  HexMesh mesh_;
  VtkCells cells_;
  bool have_points_ = false, have_cells_ = false, have_types_ = false, in_cell_data_ = false;
  int64_t attribute_count_ = 0;
};

}  // namespace

HexMesh read_vtk(const std::string& path, std::string_view data) { return VtkLegacyReader(path, data).read(); }

// ---- VTU writer ----

namespace {

// One inline binary DataArray: base64(UInt64 byte count) then base64(data), as VTK itself writes them.
template <class Fill>
void put_vtu_array(OutBuffer& out, const char* type, const char* name, int ncomp, uint64_t nbytes, Fill fill) {
  out.put("<DataArray type=\"");
  out.put(type);
  out.put("\" Name=\"");
  out.put(name);
  out.put("\"");
  if (ncomp != 1) {
    out.put(" NumberOfComponents=\"");
    out.put_int(ncomp);
    out.put("\"");
  }
  out.put(" format=\"binary\">\n");
  Base64Writer header(out);
  header.write(&nbytes, sizeof nbytes);
  header.finish();
  Base64Writer body(out);
  fill(body);
  body.finish();
  out.put("\n</DataArray>\n");
}

// Converts in chunks so that 1M hexes do not need a 64 MB Int64 copy.
template <class T, class Get>
void write_converted(Base64Writer& b, size_t n, Get get) {
  T chunk[3 * 1024];  // a multiple of 3 elements keeps base64 groups aligned (not required, but cheap)
  size_t k = 0;
  for (size_t i = 0; i < n; ++i) {
    chunk[k++] = get(i);
    if (k == sizeof chunk / sizeof chunk[0]) {
      b.write(chunk, sizeof chunk);
      k = 0;
    }
  }
  b.write(chunk, k * sizeof(T));
}

}  // namespace

void write_vtu(OutBuffer& out, const HexMesh& m) {
  const size_t nv = m.vertices.size(), nh = m.hexes.size();
  out.put("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
          "header_type=\"UInt64\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\"");
  out.put_int(int64_t(nv));
  out.put("\" NumberOfCells=\"");
  out.put_int(int64_t(nh));
  out.put("\">\n<Points>\n");
  put_vtu_array(out, "Float64", "Points", 3, nv * sizeof(Vec3),
                [&](Base64Writer& b) { b.write(m.vertices.data(), nv * sizeof(Vec3)); });
  out.put("</Points>\n<Cells>\n");
  put_vtu_array(out, "Int64", "connectivity", 1, nh * 8 * sizeof(int64_t), [&](Base64Writer& b) {
    write_converted<int64_t>(b, nh * 8, [&](size_t i) { return int64_t(m.hexes[i / 8][i % 8]); });
  });
  put_vtu_array(out, "Int64", "offsets", 1, nh * sizeof(int64_t), [&](Base64Writer& b) {
    write_converted<int64_t>(b, nh, [&](size_t i) { return int64_t(8 * (i + 1)); });
  });
  put_vtu_array(out, "UInt8", "types", 1, nh, [&](Base64Writer& b) {
    write_converted<uint8_t>(b, nh, [&](size_t) { return uint8_t(kVtkHexahedron); });
  });
  out.put("</Cells>\n");
  if (!m.region.empty() || !m.level.empty()) {
    out.put("<CellData>\n");
    if (!m.region.empty())
      put_vtu_array(out, "Int32", "region", 1, nh * 4, [&](Base64Writer& b) { b.write(m.region.data(), nh * 4); });
    if (!m.level.empty())
      put_vtu_array(out, "Int32", "level", 1, nh * 4, [&](Base64Writer& b) { b.write(m.level.data(), nh * 4); });
    out.put("</CellData>\n");
  }
  out.put("</Piece>\n</UnstructuredGrid>\n</VTKFile>\n");
}

// ---- VTU reader ----

namespace {

// One DataArray as the file declares it; `begin, end` is its inline text (ascii or base64).
struct ArraySpec {
  std::string_view parent, name, format;
  ScalarType type = ScalarType::Float64;
  int64_t ncomp = 1;
  size_t begin = 0, end = 0;
  uint64_t offset = 0;  // appended: from just past the '_' of <AppendedData>
  size_t line = 0;
};

class VtuReader {
 public:
  VtuReader(const std::string& path, std::string_view data) : path_(path), data_(data), xml_(path, data) {}

  HexMesh read() {
    XmlTag tag;
    std::vector<std::string_view> stack;
    bool seen_root = false;
    while (xml_.next(tag)) {
      if (tag.closing) {
        if (stack.empty() || stack.back() != tag.name)
          xml_.fail(ErrorKind::Garbage, "unbalanced closing tag " + quote_token(tag.name));
        stack.pop_back();
        continue;
      }
      if (!seen_root) {
        root(tag);
        seen_root = true;
      }
      if (tag.name == "Piece") piece(tag);
      if (tag.name == "DataArray") {
        data_array(tag, stack.empty() ? std::string_view() : stack.back());
        continue;  // data_array consumed the closing tag
      }
      if (tag.name == "AppendedData" && !tag.self_closing) appended_data(tag);  // leaves the scanner at its end tag
      if (!tag.self_closing) {
        if (stack.size() > 64) xml_.fail(ErrorKind::Garbage, "XML nested too deeply");
        stack.push_back(tag.name);
      }
    }
    if (!seen_root) xml_.fail(ErrorKind::Garbage, "not a VTK XML file");
    if (!stack.empty()) xml_.fail(ErrorKind::Truncated, "unclosed XML element " + quote_token(stack.back()));
    if (pieces_ != 1) xml_.fail(ErrorKind::Garbage, "no Piece");
    if (!pending_.empty())
      xml_.fail(ErrorKind::Garbage, "DataArray " + quote_token(pending_.front().name) + " is appended, but there is no AppendedData");
    return finish();
  }

 private:
  void root(const XmlTag& t) {
    if (t.name != "VTKFile") xml_.fail(ErrorKind::Garbage, "not a VTK XML file (root " + quote_token(t.name) + ")");
    if (t.attr("type").value_or("") != "UnstructuredGrid")
      xml_.fail(ErrorKind::UnsupportedFormat, "VTK XML file is not an UnstructuredGrid");
    // VTK also offers LZ4 and LZMA; zlib is what VTK, ParaView and meshio write by default.
    const std::string_view compressor = t.attr("compressor").value_or("");
    if (compressor == "vtkZLibDataCompressor") layout_.zlib = true;
    else if (!compressor.empty())
      xml_.fail(ErrorKind::UnsupportedFormat, "compressor " + quote_token(compressor) +
                                                  " is not supported (only vtkZLibDataCompressor or none)");
    if (t.attr("byte_order").value_or("LittleEndian") != "LittleEndian")
      xml_.fail(ErrorKind::UnsupportedFormat, "big-endian VTU is not supported");
    std::string_view header = t.attr("header_type").value_or("UInt32");
    if (header == "UInt64") layout_.header_bytes = 8;
    else if (header == "UInt32") layout_.header_bytes = 4;
    else xml_.fail(ErrorKind::UnsupportedFormat, "header_type " + quote_token(header) + " is not supported");
  }

  int64_t count_attr(const XmlTag& t, const char* key) {
    auto v = t.attr(key);
    int64_t n = 0;
    if (!v || !parse_int(*v, n) || n < 0 || n > int64_t(UINT32_MAX))
      xml_.fail(ErrorKind::Garbage, std::string("bad or missing ") + key);
    return n;
  }

  void piece(const XmlTag& t) {
    if (++pieces_ > 1) xml_.fail(ErrorKind::UnsupportedFormat, "VTU files with several pieces are not supported");
    num_points_ = count_attr(t, "NumberOfPoints");
    num_cells_ = count_attr(t, "NumberOfCells");
  }

  struct Array {
    ScalarType type;
    bool ascii;
    size_t begin, end;  // ascii: the text
    std::string bytes;  // binary: the data
    size_t count;       // binary: number of values
  };

  // The data text of a DataArray: its first non-blank text. VTK 9 puts <InformationKey> elements after the data
  // (and, for appended arrays, alone): they are skipped. Consumes the closing tag.
  std::pair<size_t, size_t> array_text(const XmlTag& t) {
    std::pair<size_t, size_t> text{t.end, t.end};
    if (t.self_closing) return text;
    bool found = false;
    int depth = 0;
    for (XmlTag child;;) {
      const size_t from = xml_.pos(), lt = data_.find('<', from);
      if (lt == std::string_view::npos || !xml_.next(child)) xml_.fail(ErrorKind::Truncated, "unterminated DataArray");
      if (!found && depth == 0) {
        std::string_view s = data_.substr(from, lt - from);
        const size_t first = s.find_first_not_of(" \t\r\n");
        if (first != std::string_view::npos) text = {from + first, lt}, found = true;
      }
      if (child.closing && depth == 0) {
        if (child.name != "DataArray") xml_.fail(ErrorKind::Garbage, "unbalanced closing tag " + quote_token(child.name));
        return text;
      }
      if (child.name == "DataArray" && !child.closing) xml_.fail(ErrorKind::Garbage, "DataArray inside a DataArray");
      if (depth > 64) xml_.fail(ErrorKind::Garbage, "XML nested too deeply");
      if (child.closing) --depth;
      else if (!child.self_closing) ++depth;
    }
  }

  bool wanted(const ArraySpec& s) const {
    return (s.parent == "Points" && !points_) ||
           (s.parent == "Cells" && (s.name == "connectivity" || s.name == "offsets" || s.name == "types")) ||
           (s.parent == "CellData" && (s.name == "region" || s.name == "level"));
  }

  void data_array(const XmlTag& t, std::string_view parent) {
    ArraySpec s;
    s.parent = parent;
    s.name = t.attr("Name").value_or("");
    s.format = t.attr("format").value_or("");
    s.line = line_at(xml_.pos());
    if (s.format == "appended") {
      int64_t offset = 0;
      if (!parse_int(t.attr("offset").value_or(""), offset) || offset < 0)
        xml_.fail(ErrorKind::Garbage, "appended DataArray " + quote_token(s.name) + " has no valid offset");
      s.offset = uint64_t(offset);
      appended_offsets_.push_back(s.offset);
    }
    std::tie(s.begin, s.end) = array_text(t);
    if (!wanted(s)) return;
    auto type = scalar_from_vtk_name(t.attr("type").value_or(""));
    if (!type) xml_.fail(ErrorKind::UnsupportedFormat, "DataArray type " + quote_token(t.attr("type").value_or("")) + " is not supported");
    s.type = *type;
    if (auto c = t.attr("NumberOfComponents"); c && (!parse_int(*c, s.ncomp) || s.ncomp < 1 || s.ncomp > 64))
      xml_.fail(ErrorKind::Garbage, "bad NumberOfComponents");
    if (s.parent == "Points") points_ = true;  // the first array of <Points> is the points
    if (s.format == "appended") {
      pending_.push_back(s);
      return;
    }
    if (s.format != "ascii" && s.format != "binary") xml_.fail(ErrorKind::Garbage, "DataArray format " + quote_token(s.format));
    Array a{s.type, s.format == "ascii", s.begin, s.end, {}, 0};
    if (!a.ascii) {
      const vtk_xml::Where at = where(s);
      set_binary(a, vtk_xml::array_data(vtk_xml::decode_base64(data_.substr(s.begin, s.end - s.begin), at), layout_, at), s);
    }
    use(s, a);
  }

  // Line numbers for the arrays' messages, counted on from the previous array (arrays come in file order).
  size_t line_at(size_t pos) {
    if (pos < counted_to_) counted_to_ = 0, line_ = 1;
    line_ += size_t(std::count(data_.begin() + std::ptrdiff_t(counted_to_), data_.begin() + std::ptrdiff_t(pos), '\n'));
    counted_to_ = pos;
    return line_;
  }

  vtk_xml::Where where(const ArraySpec& s) const {
    return {path_, path_ + ":" + std::to_string(s.line) + ": DataArray " + quote_token(s.name)};
  }

  // <AppendedData encoding="raw|base64"> _<arrays>: each array's bytes run from its offset to the next array's
  // offset (or the end of the section); base64 offsets count characters. Raw bytes may contain '<', so the end is
  // the last </AppendedData> of the file, and the scanner resumes there.
  void appended_data(const XmlTag& t) {
    const std::string_view encoding = t.attr("encoding").value_or("raw");
    if (encoding != "raw" && encoding != "base64")
      xml_.fail(ErrorKind::UnsupportedFormat, "AppendedData encoding " + quote_token(encoding) + " is not supported");
    const size_t underscore = data_.find_first_not_of(" \t\r\n", t.end);
    if (underscore == std::string_view::npos || data_[underscore] != '_')
      xml_.fail(ErrorKind::Garbage, "AppendedData does not start with '_'");
    const size_t close = data_.rfind("</AppendedData");
    if (close == std::string_view::npos || close <= underscore) xml_.fail(ErrorKind::Truncated, "AppendedData is not closed");
    const std::string_view section = data_.substr(underscore + 1, close - underscore - 1);
    std::sort(appended_offsets_.begin(), appended_offsets_.end());
    for (const ArraySpec& s : pending_) {
      const vtk_xml::Where at = where(s);
      if (s.offset > section.size())
        throw Error(ErrorKind::Truncated, at.where + ": offset " + std::to_string(s.offset) + " is past the end of AppendedData (" +
                                              std::to_string(section.size()) + " bytes)", path_);
      auto next = std::upper_bound(appended_offsets_.begin(), appended_offsets_.end(), s.offset);
      const uint64_t end = next == appended_offsets_.end() ? section.size() : std::min<uint64_t>(*next, section.size());
      const std::string_view slice = section.substr(size_t(s.offset), size_t(end - s.offset));
      Array a{s.type, false, 0, 0, {}, 0};
      set_binary(a, encoding == "raw" ? vtk_xml::array_data(slice, layout_, at)
                                      : vtk_xml::array_data(vtk_xml::decode_base64(slice, at), layout_, at), s);
      use(s, a);
    }
    pending_.clear();
    xml_.set_pos(close);
  }

  void set_binary(Array& a, std::string bytes, const ArraySpec& s) {
    const size_t size = scalar_size(a.type);
    if (bytes.size() % size != 0)
      throw Error(ErrorKind::Garbage, where(s).where + ": " + std::to_string(bytes.size()) +
                                          " bytes are not a whole number of " + std::string(scalar_vtk_name(a.type)), path_);
    a.count = bytes.size() / size;
    a.bytes = std::move(bytes);
  }

  void use(const ArraySpec& s, Array& a) {
    if (s.parent == "Points") {
      if (s.ncomp != 3) xml_.fail(ErrorKind::Garbage, "Points must have 3 components");
      read_points(a);
    } else if (s.name == "connectivity") {
      cells_.connectivity = read_ints(a, -1, "connectivity");
    } else if (s.name == "offsets") {
      cells_.offsets = read_ints(a, num_cells_, "offsets");
    } else if (s.name == "types") {
      cells_.types = read_ints(a, num_cells_, "types");
    } else {
      const std::string name(s.name);
      if (s.ncomp != 1) xml_.fail(ErrorKind::Garbage, name + " must have 1 component");
      std::vector<int64_t> v = read_ints(a, num_cells_, name.c_str(), true);
      auto& target = name == "region" ? mesh_.region : mesh_.level;
      target.resize(v.size());
      for (size_t i = 0; i < v.size(); ++i) {
        if (v[i] < INT32_MIN || v[i] > INT32_MAX) xml_.fail(ErrorKind::Garbage, name + " value out of range");
        target[i] = static_cast<int32_t>(v[i]);
      }
    }
  }

  void expect_count(const Array& a, size_t count, const char* what) {
    if (a.count != count)
      xml_.fail(ErrorKind::Garbage, std::string(what) + " has " + std::to_string(a.count) + " values, expected " +
                                        std::to_string(count));
  }

  void read_points(Array& a) {
    const size_t n = static_cast<size_t>(num_points_);
    if (a.ascii) {
      Cursor in(path_, data_, a.begin, a.end);
      in.check_count(int64_t(3 * n), 2, "coordinates");
      mesh_.vertices.resize(n);
      for (size_t i = 0; i < n; ++i)
        for (int k = 0; k < 3; ++k) mesh_.vertices[i][k] = in.real("coordinate of point", int64_t(i));
      if (!in.at_end()) in.fail(ErrorKind::Garbage, "Points has more than " + std::to_string(3 * n) + " values");
      return;
    }
    expect_count(a, 3 * n, "Points");
    mesh_.vertices.resize(n);
    const size_t size = scalar_size(a.type);
    for (size_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) {
        double v = load_scalar(a.type, a.bytes.data() + (3 * i + size_t(k)) * size, false);
        if (!std::isfinite(v))
          throw Error(ErrorKind::NonFinite, path_ + ": point " + std::to_string(i) + " is not finite", path_, {int64_t(i)});
        mesh_.vertices[i][k] = v;
      }
  }

  // Integer arrays; `expected` < 0: any length. Floating types only where `allow_float` (and integral).
  std::vector<int64_t> read_ints(Array& a, int64_t expected, const char* what, bool allow_float = false) {
    if (scalar_is_float(a.type) && !allow_float) xml_.fail(ErrorKind::Garbage, std::string(what) + " must have an integer type");
    std::vector<int64_t> out;
    if (a.ascii) {
      Cursor in(path_, data_, a.begin, a.end);
      if (expected >= 0) in.check_count(expected, 2, what);
      out.reserve(expected >= 0 ? size_t(expected) : in.remaining() / 2);
      while (!in.at_end() && (expected < 0 || int64_t(out.size()) < expected)) {
        if (scalar_is_float(a.type)) {
          double v = in.real(what);
          if (v != std::floor(v) || std::fabs(v) > 9e15) in.fail(ErrorKind::Garbage, std::string(what) + " is not an integer");
          out.push_back(int64_t(v));
        } else {
          out.push_back(in.integer(what));
        }
      }
      if (expected >= 0 && (int64_t(out.size()) != expected || !in.at_end()))
        in.fail(ErrorKind::Garbage, std::string(what) + " does not have " + std::to_string(expected) + " values");
      return out;
    }
    if (expected >= 0) expect_count(a, size_t(expected), what);
    out.resize(a.count);
    const size_t size = scalar_size(a.type);
    for (size_t i = 0; i < a.count; ++i) {
      const char* p = a.bytes.data() + i * size;
      if (scalar_is_float(a.type)) {
        double v = load_scalar(a.type, p, false);
        if (v != std::floor(v) || std::fabs(v) > 9e15) xml_.fail(ErrorKind::Garbage, std::string(what) + " is not an integer");
        out[i] = int64_t(v);
      } else if (!load_integer(a.type, p, false, out[i])) {
        xml_.fail(ErrorKind::Garbage, std::string(what) + " value out of range");
      }
    }
    return out;
  }

  HexMesh finish() {
    if (!points_) {
      if (num_points_ != 0) xml_.fail(ErrorKind::Garbage, "no Points array");
    }
    const bool any = !cells_.connectivity.empty() || !cells_.offsets.empty() || !cells_.types.empty();
    if (num_cells_ > 0 || any) {
      if (cells_.offsets.size() != size_t(num_cells_) || cells_.types.size() != size_t(num_cells_))
        xml_.fail(ErrorKind::Garbage, "Cells needs connectivity, offsets and types for " + std::to_string(num_cells_) + " cells");
    }
    cells_.offsets.insert(cells_.offsets.begin(), 0);  // VTU stores end offsets only
    for (size_t i = 1; i < cells_.offsets.size(); ++i)
      if (cells_.offsets[i] < cells_.offsets[i - 1])
        throw Error(ErrorKind::Garbage, path_ + ": cell " + std::to_string(i - 1) + " has a decreasing offset", path_,
                    {int64_t(i - 1)});
    assemble_hexes(path_, cells_, mesh_.vertices.size(), mesh_);
    return std::move(mesh_);
  }

  const std::string& path_;
  std::string_view data_;
  XmlScanner xml_;
  vtk_xml::BinaryLayout layout_;
  std::vector<ArraySpec> pending_;         // appended arrays, read at <AppendedData>
  std::vector<uint64_t> appended_offsets_;  // of every appended array: where each one ends
  size_t counted_to_ = 0, line_ = 1;
  int pieces_ = 0;
  int64_t num_points_ = 0, num_cells_ = 0;
  bool points_ = false;
  VtkCells cells_;
  HexMesh mesh_;
};

}  // namespace

HexMesh read_vtu(const std::string& path, std::string_view data) { return VtuReader(path, data).read(); }

}  // namespace hexref::detail
