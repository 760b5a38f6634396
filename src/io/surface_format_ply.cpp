// PLY surfaces: ascii, binary little and big endian; the vertex element's x y z and the face element's
// vertex_indices (or vertex_index) list; every other element and property is read past.
#include "io/surface_reader_detail.h"

#include "io/scalar_type.h"

namespace hexref::surface_detail {

namespace {

bool ply_type_from_name(std::string_view s, ScalarType& t) {
  static constexpr std::pair<std::string_view, ScalarType> kNames[] = {
      {"char", ScalarType::Int8},     {"int8", ScalarType::Int8},       {"uchar", ScalarType::UInt8},
      {"uint8", ScalarType::UInt8},   {"short", ScalarType::Int16},     {"int16", ScalarType::Int16},
      {"ushort", ScalarType::UInt16}, {"uint16", ScalarType::UInt16},   {"int", ScalarType::Int32},
      {"int32", ScalarType::Int32},   {"uint", ScalarType::UInt32},     {"uint32", ScalarType::UInt32},
      {"float", ScalarType::Float32}, {"float32", ScalarType::Float32}, {"double", ScalarType::Float64},
      {"float64", ScalarType::Float64}};
  for (const auto& [name, type] : kNames)
    if (s == name) { t = type; return true; }
  return false;
}

struct PlyProperty {
  std::string name;
  bool is_list = false;
  ScalarType count_type = ScalarType::UInt8;
  ScalarType type = ScalarType::Float32;
};

struct PlyElement {
  std::string name;
  int64_t count = 0;
  std::vector<PlyProperty> props;
};

enum class PlyEncoding { Ascii, BinaryLE, BinaryBE };

struct PlyHeader {
  PlyEncoding encoding = PlyEncoding::Ascii;
  std::vector<PlyElement> elements;
  size_t body = 0;          // offset of the first byte after end_header
  int64_t body_line = 1;    // line number of the body start (ascii)
};

PlyHeader parse_ply_header(std::string_view data, const std::string& file) {
  PlyHeader h;
  LineReader lines{data};
  std::string_view line, tok;
  LineTokens first;
  if (!lines.next(line) || !(first = LineTokens{line}).next(tok) || tok != "ply" || first.next(tok))
    fail(ErrorKind::Garbage, file, "first line is not 'ply'");
  bool have_format = false;
  for (;;) {
    if (!lines.next(line)) fail(ErrorKind::Truncated, file, "file ends inside the PLY header");
    LineTokens t{line};
    if (!t.next(tok)) continue;
    const int64_t ln = lines.line;
    if (tok == "comment" || tok == "obj_info") continue;
    if (tok == "end_header") break;
    if (tok == "format") {
      if (!t.next(tok)) fail_at(ErrorKind::Garbage, file, ln, "format line without a format");
      if (tok == "ascii") h.encoding = PlyEncoding::Ascii;
      else if (tok == "binary_little_endian") h.encoding = PlyEncoding::BinaryLE;
      else if (tok == "binary_big_endian") h.encoding = PlyEncoding::BinaryBE;
      else fail_at(ErrorKind::UnsupportedFormat, file, ln, "unknown PLY format " + quote_token(tok));
      have_format = true;
    } else if (tok == "element") {
      PlyElement e;
      std::string_view name, count;
      if (!t.next(name) || !t.next(count) || !parse_int(count, e.count) || e.count < 0)
        fail_at(ErrorKind::Garbage, file, ln, "bad element line");
      e.name = std::string(name);
      h.elements.push_back(std::move(e));
    } else if (tok == "property") {
      if (h.elements.empty()) fail_at(ErrorKind::Garbage, file, ln, "property before any element");
      PlyProperty p;
      std::string_view a, b, name;
      if (!t.next(a)) fail_at(ErrorKind::Garbage, file, ln, "bad property line");
      if (a == "list") {
        p.is_list = true;
        if (!t.next(a) || !t.next(b) || !t.next(name) || !ply_type_from_name(a, p.count_type) ||
            !ply_type_from_name(b, p.type))
          fail_at(ErrorKind::Garbage, file, ln, "bad list property line");
        if (scalar_is_float(p.count_type)) fail_at(ErrorKind::Garbage, file, ln, "list count type must be an integer type");
      } else if (!ply_type_from_name(a, p.type) || !t.next(name)) {
        fail_at(ErrorKind::Garbage, file, ln, "bad property line");
      }
      p.name = std::string(name);
      h.elements.back().props.push_back(std::move(p));
    } else {
      fail_at(ErrorKind::Garbage, file, ln, "unknown PLY header line " + quote_token(tok));
    }
  }
  if (!have_format) fail(ErrorKind::Garbage, file, "PLY header has no format line");
  h.body = lines.pos;
  h.body_line = lines.line + 1;
  return h;
}

// Where the properties the mesher needs sit inside their elements.
struct PlyLayout {
  int vertex_element = -1, face_element = -1;
  int xyz[3] = {-1, -1, -1};
  int indices = -1;
};

PlyLayout locate_ply_properties(const PlyHeader& h, const std::string& file) {
  PlyLayout L;
  for (size_t e = 0; e < h.elements.size(); ++e) {
    if (h.elements[e].name == "vertex" && L.vertex_element < 0) L.vertex_element = int(e);
    if (h.elements[e].name == "face" && L.face_element < 0) L.face_element = int(e);
  }
  if (L.face_element < 0 || h.elements[L.face_element].count == 0) fail(ErrorKind::EmptyInput, file, "no faces");
  if (L.vertex_element < 0) fail(ErrorKind::Garbage, file, "PLY has faces but no vertex element");
  const auto& vprops = h.elements[L.vertex_element].props;
  for (size_t i = 0; i < vprops.size(); ++i)
    for (int k = 0; k < 3; ++k)
      if (vprops[i].name == std::string_view("xyz" + k, 1) && L.xyz[k] < 0) {
        if (vprops[i].is_list) fail(ErrorKind::Garbage, file, "vertex coordinate " + vprops[i].name + " is a list");
        L.xyz[k] = int(i);
      }
  for (int k = 0; k < 3; ++k)
    if (L.xyz[k] < 0) fail(ErrorKind::Garbage, file, std::string("vertex element has no property ") + "xyz"[k]);
  const auto& fprops = h.elements[L.face_element].props;
  for (size_t i = 0; i < fprops.size(); ++i)
    if ((fprops[i].name == "vertex_indices" || fprops[i].name == "vertex_index") && L.indices < 0) {
      if (!fprops[i].is_list || scalar_is_float(fprops[i].type))
        fail(ErrorKind::Garbage, file, "face property " + fprops[i].name + " must be a list of integers");
      L.indices = int(i);
    }
  if (L.indices < 0) fail(ErrorKind::Garbage, file, "face element has no vertex_indices list");
  return L;
}

// Rejects headers whose counts cannot fit in the bytes that follow, before anything is allocated.
// Binary: each element takes at least its scalars plus its list counts. Ascii: each property is at
// least one character and one separator.
void guard_ply_counts(const PlyHeader& h, size_t left, const std::string& file) {
  unsigned __int128 need = 0;
  for (const PlyElement& e : h.elements) {
    uint64_t min_bytes = 0;
    for (const PlyProperty& p : e.props)
      min_bytes += h.encoding == PlyEncoding::Ascii ? 2 : scalar_size(p.is_list ? p.count_type : p.type);
    need += (unsigned __int128)min_bytes * uint64_t(e.count);
  }
  if (h.encoding == PlyEncoding::Ascii && need > 0) need -= 1;  // the last token needs no separator
  if (need > left)
    fail(ErrorKind::Truncated, file,
         "PLY header declares more data than the " + std::to_string(left) + " bytes after it");
}

// Pulls scalar values out of the body, ascii or binary, reporting where it is.
class PlySource {
 public:
  PlySource(std::string_view body, PlyEncoding enc, int64_t first_line, const std::string& file)
      : body_(body), enc_(enc), tokens_{body, 0, first_line}, file_(file) {}
  void locate(const std::string& element, int64_t index) { element_ = &element; index_ = index; }

  double real(ScalarType t) {
    if (enc_ == PlyEncoding::Ascii) {
      double v = 0;
      std::string_view tok = token();
      if (!parse_double(tok, v)) garbage("bad number " + quote_token(tok));
      return v;
    }
    return binary_real(t);
  }
  int64_t integer(ScalarType t) {
    if (enc_ == PlyEncoding::Ascii) {
      int64_t v = 0;
      std::string_view tok = token();
      if (!parse_int(tok, v)) garbage("bad integer " + quote_token(tok));
      return v;
    }
    return int64_t(binary_real(t));  // every integer type up to 32 bits is exact in a double
  }
  void skip(ScalarType t, uint64_t n) {
    if (enc_ == PlyEncoding::Ascii) {
      for (uint64_t i = 0; i < n; ++i) real(t);  // each value consumes a token: bounded by the file
      return;
    }
    if (n > (body_.size() - pos_) / scalar_size(t)) truncated();
    pos_ += n * scalar_size(t);
  }
  int64_t line() const { return enc_ == PlyEncoding::Ascii ? tokens_.line : 0; }
  [[noreturn]] void garbage(const std::string& what) { fail_here(ErrorKind::Garbage, what); }
  [[noreturn]] void truncated() { fail_here(ErrorKind::Truncated, "file ends inside this element"); }

 private:
  std::string_view token() {
    std::string_view tok;
    if (!tokens_.next(tok)) truncated();
    return tok;
  }
  double binary_real(ScalarType t) {
    const size_t n = scalar_size(t);
    if (body_.size() - pos_ < n) truncated();
    const double v = load_scalar(t, body_.data() + pos_, enc_ == PlyEncoding::BinaryBE);
    pos_ += n;
    return v;
  }
  [[noreturn]] void fail_here(ErrorKind kind, const std::string& what) {
    std::string where = "element '" + (element_ ? *element_ : std::string()) + "' " + std::to_string(index_) + ": ";
    if (line() > 0) fail_at(kind, file_, line(), where + what, {index_});
    fail(kind, file_, where + what, {index_});
  }

  std::string_view body_;
  PlyEncoding enc_;
  TokenReader tokens_;
  const std::string& file_;
  size_t pos_ = 0;
  const std::string* element_ = nullptr;
  int64_t index_ = 0;
};

}  // namespace

SurfaceMesh read_ply(std::string_view data, const std::string& file, ReadNotes& notes) {
  PlyHeader h = parse_ply_header(data, file);
  notes.format = h.encoding == PlyEncoding::Ascii ? "ply-ascii"
                 : h.encoding == PlyEncoding::BinaryLE ? "ply-binary-le" : "ply-binary-be";
  PlyLayout L = locate_ply_properties(h, file);
  guard_ply_counts(h, data.size() - h.body, file);
  const int64_t nv = h.elements[L.vertex_element].count;
  check_vertex_capacity(uint64_t(nv), file);

  SurfaceMesh mesh;
  mesh.vertices.reserve(size_t(nv));
  mesh.triangles.reserve(size_t(h.elements[L.face_element].count));
  PlySource src(data.substr(h.body), h.encoding, h.body_line, file);
  std::vector<uint32_t> corners;
  for (int e = 0; e < int(h.elements.size()); ++e) {
    const PlyElement& el = h.elements[e];
    if (el.props.empty()) continue;  // nothing to read, whatever the count
    for (int64_t i = 0; i < el.count; ++i) {
      src.locate(el.name, i);
      Vec3 v;
      for (int p = 0; p < int(el.props.size()); ++p) {
        const PlyProperty& prop = el.props[p];
        if (!prop.is_list) {
          double x = src.real(prop.type);
          if (e == L.vertex_element)
            for (int k = 0; k < 3; ++k)
              if (p == L.xyz[k]) v[k] = x;
          continue;
        }
        int64_t n = src.integer(prop.count_type);
        if (n < 0) src.garbage("negative list length");
        if (e != L.face_element || p != L.indices) {
          src.skip(prop.type, uint64_t(n));
          continue;
        }
        if (n < 3) fail_few_corners(file, src.line(), i, n);
        corners.clear();
        for (int64_t k = 0; k < n; ++k) {  // each index consumes input: bounded by the file
          int64_t idx = src.integer(prop.type);
          if (idx < 0 || idx >= nv) fail_index(file, src.line(), i, idx, uint64_t(nv));
          corners.push_back(uint32_t(idx));
        }
        add_polygon(corners, mesh, notes);
      }
      if (e == L.vertex_element) {
        check_finite(v, i, file, src.line());
        mesh.vertices.push_back(v);
      }
    }
  }
  finish(mesh, notes, file);
  return mesh;
}

}  // namespace hexref::surface_detail
