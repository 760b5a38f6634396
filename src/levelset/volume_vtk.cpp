// VTK readers: legacy STRUCTURED_POINTS (.vtk, ASCII or BINARY big-endian) and XML ImageData (.vti) with
// ascii, inline base64 binary and appended (raw or base64) arrays, uncompressed or vtkZLibDataCompressor blocks.
#include <algorithm>
#include <cctype>
#include <map>
#include <optional>

#include "core/error.h"
#include "io/vtk_binary.h"
#include "io/xml_scanner.h"
#include "levelset/volume_reader_detail.h"

namespace hexref {

using namespace volume_detail;

namespace {

ScalarType vtk_legacy_type(const std::string& t, const std::string& file) {
  static const std::map<std::string, ScalarType> kTypes = {
      {"char", ScalarType::Int8},    {"unsigned_char", ScalarType::UInt8}, {"short", ScalarType::Int16},
      {"unsigned_short", ScalarType::UInt16}, {"int", ScalarType::Int32}, {"unsigned_int", ScalarType::UInt32},
      {"float", ScalarType::Float32}, {"double", ScalarType::Float64},  {"vtktypeint8", ScalarType::Int8},
      {"vtktypeuint8", ScalarType::UInt8}, {"vtktypeint16", ScalarType::Int16}, {"vtktypeuint16", ScalarType::UInt16},
      {"vtktypeint32", ScalarType::Int32}, {"vtktypeuint32", ScalarType::UInt32}, {"vtktypefloat32", ScalarType::Float32},
      {"vtktypefloat64", ScalarType::Float64}};
  auto it = kTypes.find(lower(t));
  if (it == kTypes.end()) fail(ErrorKind::UnsupportedFormat, file, "data type '" + t + "' is not read");
  return it->second;
}

// VTK XML's names (io/scalar_type.h) and the old "Char"; 64-bit integers are not samples hexref reads (a double
// does not hold them all).
ScalarType vtk_xml_type(const std::string& t, const std::string& file) {
  const std::optional<ScalarType> type = t == "Char" ? ScalarType::Int8 : scalar_from_vtk_name(t);
  if (!type || scalar_is_64bit_integer(*type)) fail(ErrorKind::UnsupportedFormat, file, "DataArray type '" + t + "' is not read");
  return *type;
}

// Reads the next line (without its end of line) from pos.
bool get_line(const std::string& text, size_t& pos, std::string& line) {
  if (pos >= text.size()) return false;
  size_t end = text.find('\n', pos);
  if (end == std::string::npos) end = text.size();
  line = text.substr(pos, end - pos);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  pos = end < text.size() ? end + 1 : end;
  return true;
}

}  // namespace

ScalarVolume read_vtk_structured_points(const std::string& path) {
  const std::string text = read_whole_file(path);
  size_t pos = 0;
  std::string line;
  if (!get_line(text, pos, line) || line.rfind("# vtk DataFile", 0) != 0)
    fail(ErrorKind::Garbage, path, "does not start with '# vtk DataFile Version'");
  if (!get_line(text, pos, line)) fail(ErrorKind::Truncated, path, "ends after the first line");  // title
  if (!get_line(text, pos, line)) fail(ErrorKind::Truncated, path, "ends before ASCII/BINARY");
  const std::string mode = trim(line);
  if (mode != "ASCII" && mode != "BINARY") fail(ErrorKind::Garbage, path, "third line must be ASCII or BINARY");
  ScalarVolume v;
  bool have_dims = false, have_dataset = false;
  int64_t point_data = -1;
  ScalarType type = ScalarType::Float32;
  bool have_scalars = false;
  while (get_line(text, pos, line)) {
    const std::vector<std::string> w = split_words(line);
    if (w.empty()) continue;
    const std::string key = w[0];
    if (key == "DATASET") {
      if (w.size() < 2 || w[1] != "STRUCTURED_POINTS")
        fail(ErrorKind::UnsupportedFormat, path, "only DATASET STRUCTURED_POINTS is read");
      have_dataset = true;
    } else if (key == "DIMENSIONS" || key == "SPACING" || key == "ASPECT_RATIO" || key == "ORIGIN") {
      if (w.size() != 4) fail(ErrorKind::Garbage, path, key + " needs 3 numbers");
      if (key == "DIMENSIONS") {
        for (int a = 0; a < 3; ++a) v.dims[a] = parse_count(w[1 + a], path, key);
        have_dims = true;
      } else {
        Vec3 p{parse_double(w[1], path, key), parse_double(w[2], path, key), parse_double(w[3], path, key)};
        (key == "ORIGIN" ? v.origin : v.spacing) = p;
      }
    } else if (key == "POINT_DATA") {
      if (w.size() != 2) fail(ErrorKind::Garbage, path, "POINT_DATA needs a count");
      point_data = parse_count(w[1], path, key);
    } else if (key == "CELL_DATA") {
      fail(ErrorKind::UnsupportedFormat, path, "CELL_DATA before the point scalars is not read");
    } else if (key == "SCALARS") {
      if (w.size() < 3) fail(ErrorKind::Garbage, path, "SCALARS needs a name and a type");
      type = vtk_legacy_type(w[2], path);
      if (w.size() >= 4 && parse_count(w[3], path, "SCALARS components") != 1)
        fail(ErrorKind::UnsupportedFormat, path, "several components per sample are not read");
      have_scalars = true;
      // LOOKUP_TABLE is optional in version 5 but always written; the data follow it.
      size_t save = pos;
      std::string next;
      if (get_line(text, pos, next) && split_words(next).size() && split_words(next)[0] == "LOOKUP_TABLE") break;
      pos = save;
      break;
    } else if (key == "FIELD" || key == "VECTORS" || key == "TENSORS" || key == "NORMALS") {
      fail(ErrorKind::UnsupportedFormat, path, key + " before the point scalars is not read");
    } else {
      fail(ErrorKind::Garbage, path, "unexpected keyword '" + key + "'");
    }
  }
  if (!have_dataset) fail(ErrorKind::Garbage, path, "no DATASET line");
  if (!have_dims) fail(ErrorKind::Garbage, path, "no DIMENSIONS line");
  if (!have_scalars) fail(ErrorKind::Garbage, path, "no SCALARS section");
  if (point_data != v.count())
    fail(ErrorKind::Garbage, path, "POINT_DATA " + std::to_string(point_data) + " does not match DIMENSIONS (" +
                                       std::to_string(v.count()) + " points)");
  if (mode == "ASCII") {
    v.values = parse_ascii_values(text, pos, text.size(), v.count(), path, true);  // later sections may follow
    v.format = "vtk-ascii";
  } else {
    v.values = decode_samples(text, pos, type, true, v.count(), path);
    v.format = "vtk-binary";
  }
  v.source = path;
  finish_volume(v, path);
  return v;
}

namespace {

// An attribute's value, "" when absent (the reader treats both alike).
std::string attr(const XmlTag& t, std::string_view key) { return std::string(t.attr(key).value_or("")); }
bool has(const XmlTag& t, std::string_view key) { return t.attr(key).has_value(); }

std::vector<int64_t> extent6(const std::string& s, const std::string& file, const std::string& field) {
  const std::vector<std::string> w = split_words(s);
  if (w.size() != 6) fail(ErrorKind::Garbage, file, field + " needs 6 integers");
  std::vector<int64_t> e;
  for (const auto& x : w) {
    const double d = parse_double(x, file, field);
    if (d != static_cast<double>(static_cast<int64_t>(d))) fail(ErrorKind::Garbage, file, field + " needs integers");
    e.push_back(static_cast<int64_t>(d));
  }
  for (int a = 0; a < 3; ++a)
    if (e[2 * a + 1] < e[2 * a]) fail(ErrorKind::Garbage, file, field + " is empty along axis " + std::to_string(a));
  return e;
}

using vtk_xml::BinaryLayout;

// Data of one binary array (after base64 decoding where it applies), starting at `at`; the grid needs `expected` bytes.
std::string array_payload(std::string_view bytes, size_t at, const BinaryLayout& l, int64_t expected,
                          const std::string& file) {
  const std::string data = vtk_xml::array_data(bytes.substr(std::min(at, bytes.size())), l, {file, file});
  if (static_cast<int64_t>(data.size()) != expected)
    fail(ErrorKind::Garbage, file, "array holds " + std::to_string(data.size()) + " bytes, the grid needs " + std::to_string(expected));
  return data;
}

// An appended base64 array: VTK encodes its header and its data as two streams, each padded; decodes just these
// (the text goes on with the other arrays).
std::string appended_base64_array(std::string_view encoded, const BinaryLayout& l, const std::string& file) {
  const vtk_xml::Where at{file, file};
  auto chars = [](uint64_t bytes) { return (bytes + 2) / 3 * 4; };
  auto part = [&](uint64_t from, uint64_t n) {  // clamped: a short text gives a short array, reported as Truncated
    from = std::min<uint64_t>(from, encoded.size());
    return encoded.substr(size_t(from), size_t(std::min<uint64_t>(n, encoded.size() - from)));
  };
  const uint64_t hb = uint64_t(l.header_bytes);
  uint64_t header_chars = chars(hb), data_bytes = 0;
  std::string head = vtk_xml::decode_base64(part(0, chars((l.zlib ? 3 : 1) * hb)), at);
  if (l.zlib) {
    const uint64_t blocks = vtk_xml::header_int(head, 0, l, at);
    if (blocks > encoded.size()) fail(ErrorKind::Truncated, file, "appended array header ends early");
    header_chars = chars((3 + blocks) * hb);
    head = vtk_xml::decode_base64(part(0, header_chars), at);
    for (uint64_t b = 0; b < blocks; ++b) data_bytes += std::min<uint64_t>(vtk_xml::header_int(head, 3 + b, l, at), encoded.size());
  } else {
    data_bytes = std::min<uint64_t>(vtk_xml::header_int(head, 0, l, at), encoded.size());
  }
  return head + vtk_xml::decode_base64(part(header_chars, chars(data_bytes)), at);
}

}  // namespace

ScalarVolume read_vti(const std::string& path) {
  const std::string text = read_whole_file(path);
  XmlScanner xml(path, text);
  XmlTag tag;
  auto next_start_tag = [&] {  // end tags only close what the reader does not track
    while (xml.next(tag))
      if (!tag.closing) return true;
    return false;
  };
  if (!next_start_tag() || tag.name != "VTKFile") fail(ErrorKind::Garbage, path, "no <VTKFile> element");
  if (attr(tag, "type") != "ImageData")
    fail(ErrorKind::UnsupportedFormat, path, "VTKFile type '" + attr(tag, "type") + "' is not ImageData");
  BinaryLayout layout;
  layout.big_endian = has(tag, "byte_order") && attr(tag, "byte_order") == "BigEndian";
  if (has(tag, "header_type")) {
    const std::string h = attr(tag, "header_type");
    if (h == "UInt64") layout.header_bytes = 8;
    else if (h != "UInt32") fail(ErrorKind::UnsupportedFormat, path, "header_type '" + h + "' is not read");
  }
  if (has(tag, "compressor") && !attr(tag, "compressor").empty()) {
    if (attr(tag, "compressor") != "vtkZLibDataCompressor")
      fail(ErrorKind::UnsupportedFormat, path, "compressor '" + attr(tag, "compressor") + "' is not read");
    layout.zlib = true;
  }
  ScalarVolume v;
  std::vector<int64_t> whole;
  XmlTag array;
  bool in_point_data = false, have_array = false;
  std::string scalars_name;
  size_t array_text_end = 0;
  while (next_start_tag()) {
    if (tag.name == "ImageData") {
      whole = extent6(attr(tag, "WholeExtent"), path, "WholeExtent");
      if (has(tag, "Origin")) {
        const auto o = parse_three(attr(tag, "Origin"), path, "Origin");
        v.origin = {o[0], o[1], o[2]};
      }
      if (has(tag, "Spacing")) {
        const auto s = parse_three(attr(tag, "Spacing"), path, "Spacing");
        v.spacing = {s[0], s[1], s[2]};
      }
      if (has(tag, "Direction")) {
        std::vector<double> m;
        for (const auto& w : split_words(attr(tag, "Direction"))) m.push_back(parse_double(w, path, "Direction"));
        if (m.size() != 9) fail(ErrorKind::Garbage, path, "Direction needs 9 numbers");
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c)
            if (m[3 * r + c] != (r == c ? 1 : 0)) fail(ErrorKind::UnsupportedFormat, path, "a rotated or flipped grid (Direction) is not read");
      }
    } else if (tag.name == "Piece") {
      if (whole.empty()) fail(ErrorKind::Garbage, path, "<Piece> before <ImageData>");
      if (extent6(attr(tag, "Extent"), path, "Extent") != whole)
        fail(ErrorKind::UnsupportedFormat, path, "a piece smaller than WholeExtent (several pieces) is not read");
    } else if (tag.name == "PointData") {
      in_point_data = true;
      scalars_name = has(tag, "Scalars") ? attr(tag, "Scalars") : "";
    } else if (tag.name == "CellData") {
      in_point_data = false;
    } else if (tag.name == "DataArray" && in_point_data && !have_array) {
      if (scalars_name.empty() || attr(tag, "Name") == scalars_name) {
        array = tag;
        have_array = true;
        array_text_end = text.find("</DataArray>", tag.end);
        if (!tag.self_closing && array_text_end == std::string::npos) fail(ErrorKind::Truncated, path, "<DataArray> not closed");
      }
    } else if (tag.name == "AppendedData") {
      break;  // tag.end is where its text starts
    }
  }
  if (whole.empty()) fail(ErrorKind::Garbage, path, "no <ImageData> element");
  if (!have_array) fail(ErrorKind::Garbage, path, "no point-data DataArray" + (scalars_name.empty() ? std::string() : " named '" + scalars_name + "'"));
  for (int a = 0; a < 3; ++a) v.dims[a] = whole[2 * a + 1] - whole[2 * a] + 1;
  // The extent's first index shifts the origin (a point's position is origin + index * spacing).
  v.origin = v.origin + Vec3{whole[0] * v.spacing.x, whole[2] * v.spacing.y, whole[4] * v.spacing.z};
  if (has(array, "NumberOfComponents") && parse_count(attr(array, "NumberOfComponents"), path, "NumberOfComponents") != 1)
    fail(ErrorKind::UnsupportedFormat, path, "several components per sample are not read");
  const ScalarType type = vtk_xml_type(attr(array, "type"), path);
  const std::string format = has(array, "format") ? attr(array, "format") : "ascii";
  const int64_t bytes = v.count() * scalar_size(type);
  if (format == "ascii") {
    v.values = parse_ascii_values(text, array.end, array_text_end, v.count(), path, false);
    v.format = "vti-ascii";
  } else if (format == "binary") {
    const std::string decoded =
        vtk_xml::decode_base64(std::string_view(text).substr(array.end, array_text_end - array.end), {path, path});
    v.values = decode_samples(array_payload(decoded, 0, layout, bytes, path), 0, type, layout.big_endian, v.count(), path);
    v.format = layout.zlib ? "vti-binary-zlib" : "vti-binary";
  } else if (format == "appended") {
    if (tag.name != "AppendedData") fail(ErrorKind::Garbage, path, "format=\"appended\" but no <AppendedData>");
    const std::string encoding = has(tag, "encoding") ? attr(tag, "encoding") : "raw";
    const size_t underscore = text.find('_', tag.end);
    if (underscore == std::string::npos) fail(ErrorKind::Garbage, path, "<AppendedData> has no '_' marker");
    const std::string off = attr(array, "offset");
    const int64_t offset = off == "0" ? 0 : parse_count(off, path, "offset");
    const size_t start = underscore + 1 + static_cast<size_t>(offset);
    if (start > text.size()) fail(ErrorKind::Truncated, path, "appended data end before the array's offset");
    if (encoding == "raw") {
      v.values = decode_samples(array_payload(text, start, layout, bytes, path), 0, type, layout.big_endian, v.count(), path);
      v.format = layout.zlib ? "vti-appended-raw-zlib" : "vti-appended-raw";
    } else if (encoding == "base64") {
      size_t end = text.find('<', start);  // base64 text ends at </AppendedData>
      if (end == std::string::npos) end = text.size();
      const std::string array = appended_base64_array(std::string_view(text).substr(start, end - start), layout, path);
      v.values = decode_samples(array_payload(array, 0, layout, bytes, path), 0, type, layout.big_endian, v.count(), path);
      v.format = "vti-appended-base64";
    } else {
      fail(ErrorKind::UnsupportedFormat, path, "AppendedData encoding '" + encoding + "' is not read");
    }
  } else {
    fail(ErrorKind::UnsupportedFormat, path, "DataArray format '" + format + "' is not read");
  }
  v.source = path;
  finish_volume(v, path);
  return v;
}

namespace {
std::string extension(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  const size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  return lower(path.substr(dot));
}
}  // namespace

bool is_volume_file(const std::string& path) {
  const std::string e = extension(path);
  return e == ".mhd" || e == ".mha" || e == ".nrrd" || e == ".nhdr" || e == ".vtk" || e == ".vti";
}

ScalarVolume read_volume(const std::string& path) {
  const std::string e = extension(path);
  if (e == ".mhd" || e == ".mha") return read_metaimage(path);
  if (e == ".nrrd" || e == ".nhdr") return read_nrrd(path);
  if (e == ".vtk") return read_vtk_structured_points(path);
  if (e == ".vti") return read_vti(path);
  fail(ErrorKind::UnsupportedFormat, path, "not a volume file (.mhd .mha .nrrd .nhdr .vtk .vti)");
}

}  // namespace hexref
