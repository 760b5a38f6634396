// MetaImage (.mhd/.mha) and NRRD (.nrrd/.nhdr) readers: "key = value" / "key: value" headers and a raw,
// compressed or (NRRD) ascii payload, attached or in a separate file.
#include <cmath>
#include <map>

#include "core/error.h"
#include "levelset/volume_reader_detail.h"

namespace hexref {

using namespace volume_detail;

namespace {

// Header lines up to (not including) the first line for which stop(line) is true; returns the offset after it.
struct HeaderLine {
  std::string key, value;
  int line = 0;
};

size_t next_line(const std::string& text, size_t pos, std::string& line) {
  size_t end = text.find('\n', pos);
  if (end == std::string::npos) end = text.size();
  line = text.substr(pos, end - pos);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return end < text.size() ? end + 1 : end;
}

bool boolean_field(const std::string& value, const std::string& file, const std::string& key) {
  const std::string v = lower(trim(value));
  if (v == "true" || v == "1") return true;
  if (v == "false" || v == "0") return false;
  fail(ErrorKind::Garbage, file, key + " must be True or False, not '" + trim(value) + "'");
}

void check_diagonal(const std::vector<double>& m, const std::string& file, const std::string& field) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (r != c && m[3 * r + c] != 0)
        fail(ErrorKind::UnsupportedFormat, file, field + " is not diagonal: only axis-aligned grids are read");
}

ScalarType metaimage_type(const std::string& t, const std::string& file) {
  static const std::map<std::string, ScalarType> kTypes = {
      {"MET_CHAR", ScalarType::Int8},     {"MET_UCHAR", ScalarType::UInt8},   {"MET_SHORT", ScalarType::Int16},
      {"MET_USHORT", ScalarType::UInt16}, {"MET_INT", ScalarType::Int32},     {"MET_UINT", ScalarType::UInt32},
      {"MET_LONG", ScalarType::Int32},    {"MET_ULONG", ScalarType::UInt32},  {"MET_FLOAT", ScalarType::Float32},
      {"MET_DOUBLE", ScalarType::Float64}};
  auto it = kTypes.find(trim(t));
  if (it == kTypes.end()) fail(ErrorKind::UnsupportedFormat, file, "ElementType '" + trim(t) + "' is not read");
  return it->second;
}

}  // namespace

ScalarVolume read_metaimage(const std::string& path) {
  const std::string text = read_whole_file(path);
  std::map<std::string, std::string> field;
  size_t pos = 0, data_offset = std::string::npos;
  int line_no = 0;
  while (pos < text.size()) {
    std::string line;
    pos = next_line(text, pos, line);
    ++line_no;
    if (trim(line).empty()) continue;
    const size_t eq = line.find('=');
    if (eq == std::string::npos)
      fail(ErrorKind::Garbage, path, "line " + std::to_string(line_no) + " is not 'Key = Value'");
    const std::string key = trim(line.substr(0, eq));
    field[key] = trim(line.substr(eq + 1));
    if (key == "ElementDataFile") {  // always the last field
      data_offset = pos;
      break;
    }
  }
  auto need = [&](const char* key) -> const std::string& {
    auto it = field.find(key);
    if (it == field.end()) fail(ErrorKind::Garbage, path, std::string("header has no ") + key);
    return it->second;
  };
  if (field.count("ObjectType") && lower(field["ObjectType"]) != "image")
    fail(ErrorKind::UnsupportedFormat, path, "ObjectType '" + field["ObjectType"] + "' is not Image");
  if (parse_count(need("NDims"), path, "NDims") != 3) fail(ErrorKind::UnsupportedFormat, path, "NDims must be 3");
  if (field.count("ElementNumberOfChannels") && parse_count(field["ElementNumberOfChannels"], path, "ElementNumberOfChannels") != 1)
    fail(ErrorKind::UnsupportedFormat, path, "several channels per sample are not read");
  ScalarVolume v;
  const std::vector<std::string> sizes = split_words(need("DimSize"));
  if (sizes.size() != 3) fail(ErrorKind::Garbage, path, "DimSize needs 3 sizes");
  for (int a = 0; a < 3; ++a) v.dims[a] = parse_count(sizes[a], path, "DimSize");
  for (const char* key : {"ElementSpacing", "ElementSize"})
    if (field.count(key)) {
      const auto s = parse_three(field[key], path, key);
      v.spacing = {s[0], s[1], s[2]};
      break;
    }
  for (const char* key : {"Offset", "Origin", "Position"})
    if (field.count(key)) {
      const auto o = parse_three(field[key], path, key);
      v.origin = {o[0], o[1], o[2]};
      break;
    }
  for (const char* key : {"TransformMatrix", "Rotation", "Orientation"})
    if (field.count(key)) {
      std::vector<double> m;
      for (const auto& w : split_words(field[key])) m.push_back(parse_double(w, path, key));
      if (m.size() != 9) fail(ErrorKind::Garbage, path, std::string(key) + " needs 9 numbers");
      check_diagonal(m, path, key);
      for (int a = 0; a < 3; ++a)
        if (m[4 * a] != 1) fail(ErrorKind::UnsupportedFormat, path, std::string(key) + " flips or scales an axis");
    }
  const ScalarType type = metaimage_type(need("ElementType"), path);
  bool big = false;
  for (const char* key : {"ElementByteOrderMSB", "BinaryDataByteOrderMSB"})
    if (field.count(key)) big = boolean_field(field[key], path, key);
  if (field.count("BinaryData") && !boolean_field(field["BinaryData"], path, "BinaryData"))
    fail(ErrorKind::UnsupportedFormat, path, "BinaryData = False (ascii MetaImage) is not read");
  const bool compressed = field.count("CompressedData") && boolean_field(field["CompressedData"], path, "CompressedData");
  const std::string data_name = need("ElementDataFile");
  const int64_t bytes = v.count() * scalar_size(type);
  std::string data;
  if (data_name == "LOCAL") {
    data = text.substr(data_offset);
  } else {
    if (data_name == "LIST" || data_name.find('%') != std::string::npos)
      fail(ErrorKind::UnsupportedFormat, path, "ElementDataFile lists of slice files are not read");
    data = read_whole_file(sibling_path(path, data_name));
  }
  const std::string& data_file = data_name == "LOCAL" ? path : sibling_path(path, data_name);
  if (compressed) data = inflate_bytes(data, bytes, data_file);
  int64_t skip = 0;
  if (field.count("HeaderSize")) {
    const std::string h = trim(field["HeaderSize"]);
    if (h == "-1") skip = static_cast<int64_t>(data.size()) - bytes;  // the data are the last bytes
    else skip = h == "0" ? 0 : parse_count(h, path, "HeaderSize");
    if (skip < 0) skip = 0;
  }
  if (static_cast<int64_t>(data.size()) - skip > bytes)
    fail(ErrorKind::Garbage, data_file, "has " + std::to_string(data.size() - skip) + " data bytes, the grid (" +
                                            sizes[0] + "x" + sizes[1] + "x" + sizes[2] + ") needs " + std::to_string(bytes));
  v.values = decode_samples(data, static_cast<size_t>(skip), type, big, v.count(), data_file);
  v.format = compressed ? "mhd-zlib" : "mhd";
  v.source = path;
  finish_volume(v, path);
  return v;
}

namespace {

ScalarType nrrd_type(const std::string& t, const std::string& file) {
  static const std::map<std::string, ScalarType> kTypes = {
      {"signed char", ScalarType::Int8},   {"int8", ScalarType::Int8},       {"int8_t", ScalarType::Int8},
      {"uchar", ScalarType::UInt8},        {"unsigned char", ScalarType::UInt8}, {"uint8", ScalarType::UInt8},
      {"uint8_t", ScalarType::UInt8},      {"short", ScalarType::Int16},     {"short int", ScalarType::Int16},
      {"signed short", ScalarType::Int16}, {"signed short int", ScalarType::Int16}, {"int16", ScalarType::Int16},
      {"int16_t", ScalarType::Int16},      {"ushort", ScalarType::UInt16},   {"unsigned short", ScalarType::UInt16},
      {"unsigned short int", ScalarType::UInt16}, {"uint16", ScalarType::UInt16}, {"uint16_t", ScalarType::UInt16},
      {"int", ScalarType::Int32},          {"signed int", ScalarType::Int32}, {"int32", ScalarType::Int32},
      {"int32_t", ScalarType::Int32},      {"uint", ScalarType::UInt32},     {"unsigned int", ScalarType::UInt32},
      {"uint32", ScalarType::UInt32},      {"uint32_t", ScalarType::UInt32}, {"float", ScalarType::Float32},
      {"double", ScalarType::Float64}};
  auto it = kTypes.find(lower(trim(t)));
  if (it == kTypes.end()) fail(ErrorKind::UnsupportedFormat, file, "type '" + trim(t) + "' is not read");
  return it->second;
}

// "(a,b,c) (d,e,f) (g,h,i)" -> 9 numbers.
std::vector<double> nrrd_vectors(const std::string& value, const std::string& file, const std::string& field) {
  std::vector<double> out;
  std::string v = value;
  for (char& c : v)
    if (c == ',' || c == '(' || c == ')') c = ' ';
  for (const auto& w : split_words(v)) {
    if (w == "none") fail(ErrorKind::UnsupportedFormat, file, field + ": non-spatial axes are not read");
    out.push_back(parse_double(w, file, field));
  }
  return out;
}

}  // namespace

ScalarVolume read_nrrd(const std::string& path) {
  const std::string text = read_whole_file(path);
  if (text.compare(0, 4, "NRRD") != 0) fail(ErrorKind::Garbage, path, "does not start with the NRRD magic");
  std::string line;
  size_t pos = next_line(text, 0, line);
  std::map<std::string, std::string> field;
  int line_no = 1;
  while (pos < text.size()) {
    pos = next_line(text, pos, line);
    ++line_no;
    if (line.empty()) break;  // the blank line before attached data
    if (line[0] == '#') continue;
    if (line.find(":=") != std::string::npos) continue;  // key/value pairs carry no geometry
    const size_t colon = line.find(": ");
    if (colon == std::string::npos)
      fail(ErrorKind::Garbage, path, "line " + std::to_string(line_no) + " is not 'field: value'");
    std::string key = lower(trim(line.substr(0, colon)));
    if (key == "datafile") key = "data file";
    if (key == "byteskip") key = "byte skip";
    if (key == "lineskip") key = "line skip";
    field[key] = trim(line.substr(colon + 2));
  }
  auto need = [&](const char* key) -> const std::string& {
    auto it = field.find(key);
    if (it == field.end()) fail(ErrorKind::Garbage, path, std::string("header has no '") + key + "' field");
    return it->second;
  };
  ScalarVolume v;
  const ScalarType type = nrrd_type(need("type"), path);
  const int64_t dimension = parse_count(need("dimension"), path, "dimension");
  std::vector<std::string> sizes = split_words(need("sizes"));
  if (static_cast<int64_t>(sizes.size()) != dimension) fail(ErrorKind::Garbage, path, "'sizes' does not match 'dimension'");
  int first = 0;  // a leading axis of size 1 (a scalar "component" axis) is allowed
  if (dimension == 4 && parse_count(sizes[0], path, "sizes") == 1) first = 1;
  else if (dimension != 3) fail(ErrorKind::UnsupportedFormat, path, "only 3D scalar volumes are read");
  for (int a = 0; a < 3; ++a) v.dims[a] = parse_count(sizes[first + a], path, "sizes");
  if (field.count("spacings")) {
    const std::vector<std::string> s = split_words(field["spacings"]);
    if (static_cast<int64_t>(s.size()) != dimension) fail(ErrorKind::Garbage, path, "'spacings' does not match 'dimension'");
    for (int a = 0; a < 3; ++a) v.spacing[a] = parse_double(s[first + a], path, "spacings");
  }
  if (field.count("space directions")) {
    if (field.count("spacings")) fail(ErrorKind::Garbage, path, "'spacings' and 'space directions' together");
    std::string dirs = field["space directions"];
    if (first == 1) {
      const size_t none = dirs.find("none");
      if (none == std::string::npos) fail(ErrorKind::Garbage, path, "'space directions' needs 'none' for axis 0");
      dirs.erase(none, 4);
    }
    const std::vector<double> m = nrrd_vectors(dirs, path, "space directions");
    if (m.size() != 9) fail(ErrorKind::Garbage, path, "'space directions' needs 3 vectors of 3");
    check_diagonal(m, path, "space directions");
    for (int a = 0; a < 3; ++a) v.spacing[a] = m[4 * a];
    if (!(v.spacing.x > 0 && v.spacing.y > 0 && v.spacing.z > 0))
      fail(ErrorKind::UnsupportedFormat, path, "'space directions' flips an axis");
  }
  if (field.count("space origin")) {
    const auto o = parse_three(field["space origin"], path, "space origin");
    v.origin = {o[0], o[1], o[2]};
  } else if (field.count("axis mins")) {
    const std::vector<std::string> m = split_words(field["axis mins"]);
    if (static_cast<int64_t>(m.size()) != dimension) fail(ErrorKind::Garbage, path, "'axis mins' does not match 'dimension'");
    for (int a = 0; a < 3; ++a) v.origin[a] = parse_double(m[first + a], path, "axis mins");
  }
  const std::string encoding = lower(need("encoding"));
  bool big = false;
  if (scalar_size(type) > 1 && encoding != "ascii" && encoding != "text" && encoding != "txt") {
    const std::string e = lower(need("endian"));
    if (e != "big" && e != "little") fail(ErrorKind::Garbage, path, "endian must be big or little, not '" + e + "'");
    big = e == "big";
  }
  std::string data, data_file = path;
  if (field.count("data file")) {
    const std::string name = field["data file"];
    if (name.rfind("LIST", 0) == 0 || name.find('%') != std::string::npos || split_words(name).size() != 1)
      fail(ErrorKind::UnsupportedFormat, path, "'data file' lists of slice files are not read");
    data_file = sibling_path(path, name);
    data = read_whole_file(data_file);
  } else {
    data = text.substr(pos);
  }
  if (field.count("line skip")) {
    const std::string s = trim(field["line skip"]);
    const int64_t lines = s == "0" ? 0 : parse_count(s, path, "line skip");
    size_t p = 0;
    for (int64_t i = 0; i < lines; ++i) {
      p = data.find('\n', p);
      if (p == std::string::npos) fail(ErrorKind::Truncated, data_file, "ends before the lines to skip");
      ++p;
    }
    data.erase(0, p);
  }
  const int64_t bytes = v.count() * scalar_size(type);
  if (encoding == "gzip" || encoding == "gz") {
    data = inflate_bytes(data, -1, data_file);
    v.format = "nrrd-gzip";
  } else if (encoding == "raw") {
    v.format = "nrrd-raw";
  } else if (encoding == "ascii" || encoding == "text" || encoding == "txt") {
    v.values = parse_ascii_values(data, 0, data.size(), v.count(), data_file, false);
    v.format = "nrrd-ascii";
  } else {
    fail(ErrorKind::UnsupportedFormat, path, "encoding '" + encoding + "' is not read");
  }
  if (v.values.empty()) {
    int64_t skip = 0;
    if (field.count("byte skip")) {
      const std::string s = trim(field["byte skip"]);
      skip = s == "-1" ? static_cast<int64_t>(data.size()) - bytes : (s == "0" ? 0 : parse_count(s, path, "byte skip"));
      if (skip < 0) skip = 0;
    }
    if (static_cast<int64_t>(data.size()) - skip > bytes)
      fail(ErrorKind::Garbage, data_file, "has " + std::to_string(data.size() - skip) + " data bytes, the grid needs " +
                                              std::to_string(bytes));
    v.values = decode_samples(data, static_cast<size_t>(skip), type, big, v.count(), data_file);
  }
  v.source = path;
  finish_volume(v, path);
  return v;
}

}  // namespace hexref
