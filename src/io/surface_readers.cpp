// Surface readers. See surface_readers.h for the formats, the error kinds and the arithmetic used.
//
// Design: the whole file is read into memory and parsed with pointer cursors and std::from_chars.
// Every count taken from a header is compared with the bytes left before anything is reserved, and
// every loop consumes at least one byte per iteration (or is bounded by such a count), so no byte
// sequence can make a reader allocate without bound or spin.
#include "io/surface_readers.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <vector>

#include "core/error.h"

namespace hexref {
namespace {

constexpr uint64_t kMaxVertices = std::numeric_limits<uint32_t>::max();

// ---------------------------------------------------------------------------------------------
// Errors

[[noreturn]] void fail(ErrorKind kind, const std::string& file, const std::string& what,
                       std::vector<int64_t> elements = {}) {
  throw Error(kind, file + ": " + what, file, std::move(elements));
}

[[noreturn]] void fail_at(ErrorKind kind, const std::string& file, int64_t line, const std::string& what,
                          std::vector<int64_t> elements = {}) {
  throw Error(kind, file + ":" + std::to_string(line) + ": " + what, file, std::move(elements));
}

// Tokens quoted in messages are cut short: a 1 MB garbage token should not become a 1 MB message.
std::string quote(std::string_view tok) {
  std::string s(tok.substr(0, 40));
  for (char& c : s)
    if (!std::isprint(static_cast<unsigned char>(c))) c = '?';
  return "'" + s + (tok.size() > 40 ? "...'" : "'");
}

// ---------------------------------------------------------------------------------------------
// Text scanning

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }
bool is_space(char c) { return is_blank(c) || c == '\n'; }

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

// Splits one line into whitespace-separated tokens.
struct LineTokens {
  std::string_view rest;
  bool next(std::string_view& tok) {
    size_t i = 0;
    while (i < rest.size() && is_blank(rest[i])) ++i;
    if (i == rest.size()) { rest = {}; return false; }
    size_t j = i;
    while (j < rest.size() && !is_blank(rest[j])) ++j;
    tok = rest.substr(i, j - i);
    rest = rest.substr(j);
    return true;
  }
};

// Hands out lines (without '\n' and trailing '\r') and counts them.
struct LineReader {
  std::string_view data;
  size_t pos = 0;
  int64_t line = 0;  // number of the line last returned (1-based)

  bool next(std::string_view& out) {
    if (pos >= data.size()) return false;
    size_t nl = data.find('\n', pos);
    size_t stop = nl == std::string_view::npos ? data.size() : nl;
    out = data.substr(pos, stop - pos);
    if (!out.empty() && out.back() == '\r') out.remove_suffix(1);
    pos = nl == std::string_view::npos ? data.size() : nl + 1;
    ++line;
    return true;
  }
  // Next line with something left once a '#' comment is removed.
  bool next_content(std::string_view& out) {
    while (next(out)) {
      size_t hash = out.find('#');
      if (hash != std::string_view::npos) out = out.substr(0, hash);
      for (char c : out)
        if (!is_blank(c)) return true;
    }
    return false;
  }
  size_t remaining() const { return data.size() - std::min(pos, data.size()); }
};

// Whitespace-separated tokens across lines (STL ascii, PLY ascii body), with the line of each token.
struct TokenReader {
  std::string_view data;
  size_t pos = 0;
  int64_t line = 1;

  bool next(std::string_view& tok) {
    while (pos < data.size() && is_space(data[pos])) {
      if (data[pos] == '\n') ++line;
      ++pos;
    }
    if (pos >= data.size()) return false;
    size_t start = pos;
    while (pos < data.size() && !is_space(data[pos])) ++pos;
    tok = data.substr(start, pos - start);
    return true;
  }
  void skip_line() {
    while (pos < data.size() && data[pos] != '\n') ++pos;
  }
  size_t remaining() const { return data.size() - std::min(pos, data.size()); }
};

// Decimal text to double, correctly rounded. Overflow gives +-inf and underflow 0 or a subnormal (as
// strtod does) so that the finiteness check, not the parser, reports huge values.
bool parse_double(std::string_view tok, double& out) {
  const char* b = tok.data();
  const char* e = b + tok.size();
  if (b != e && *b == '+') ++b;  // from_chars refuses a leading '+'
  if (b == e) return false;
  auto r = std::from_chars(b, e, out, std::chars_format::general);
  if (r.ptr != e) return false;
  if (r.ec == std::errc()) return true;
  if (r.ec != std::errc::result_out_of_range) return false;
  std::string copy(b, e);
  out = std::strtod(copy.c_str(), nullptr);
  return true;
}

bool parse_int(std::string_view tok, int64_t& out) {
  const char* b = tok.data();
  const char* e = b + tok.size();
  if (b != e && *b == '+') ++b;
  if (b == e) return false;
  auto r = std::from_chars(b, e, out);
  return r.ec == std::errc() && r.ptr == e;
}

// ---------------------------------------------------------------------------------------------
// Shared construction

void check_finite(const Vec3& v, int64_t index, const std::string& file, int64_t line) {
  if (is_finite(v)) return;
  std::string what = "vertex " + std::to_string(index) + " has a non-finite coordinate";
  if (line > 0) fail_at(ErrorKind::NonFinite, file, line, what, {index});
  fail(ErrorKind::NonFinite, file, what, {index});
}

void check_vertex_capacity(uint64_t count, const std::string& file) {
  if (count > kMaxVertices)
    fail(ErrorKind::ResourceLimit, file, "more than 2^32-1 vertices are not supported");
}

// Fan-triangulates one polygon of already range-checked indices.
void add_polygon(const std::vector<uint32_t>& corners, SurfaceMesh& mesh, ReadNotes& notes) {
  for (size_t i = 1; i + 1 < corners.size(); ++i) mesh.triangles.push_back({corners[0], corners[i], corners[i + 1]});
  if (corners.size() > 3) ++notes.polygons_triangulated;
}

[[noreturn]] void fail_index(const std::string& file, int64_t line, int64_t face, int64_t index,
                             uint64_t vertex_count) {
  std::string what = "face " + std::to_string(face) + ": vertex index " + std::to_string(index) +
                     " out of range (" + std::to_string(vertex_count) + " vertices)";
  if (line > 0) fail_at(ErrorKind::Garbage, file, line, what, {face, index});
  fail(ErrorKind::Garbage, file, what, {face, index});
}

[[noreturn]] void fail_few_corners(const std::string& file, int64_t line, int64_t face, int64_t n) {
  std::string what = "face " + std::to_string(face) + " has " + std::to_string(n) + " corners (at least 3 needed)";
  if (line > 0) fail_at(ErrorKind::Garbage, file, line, what, {face});
  fail(ErrorKind::Garbage, file, what, {face});
}

// Empty check and unreferenced-vertex count, common to all formats.
void finish(SurfaceMesh& mesh, ReadNotes& notes, const std::string& file) {
  if (mesh.triangles.empty()) fail(ErrorKind::EmptyInput, file, "no triangles");
  std::vector<char> used(mesh.vertices.size(), 0);
  for (const Tri& t : mesh.triangles)
    for (uint32_t v : t) used[v] = 1;
  notes.unreferenced_vertices = std::count(used.begin(), used.end(), 0);
}

// ---------------------------------------------------------------------------------------------
// OFF

SurfaceMesh read_off(std::string_view data, const std::string& file, ReadNotes& notes) {
  notes.format = "off";
  LineReader lines{data};
  std::string_view line, tok;
  if (!lines.next_content(line)) fail(ErrorKind::EmptyInput, file, "no OFF header");
  LineTokens tokens{line};
  tokens.next(tok);
  if (tok != "OFF") fail_at(ErrorKind::Garbage, file, lines.line, "expected 'OFF' header, found " + quote(tok));

  // The counts follow on the header line or on the next content line.
  if (!tokens.next(tok)) {
    if (!lines.next_content(line)) fail(ErrorKind::Truncated, file, "file ends before the OFF counts");
    tokens = LineTokens{line};
    tokens.next(tok);
  }
  int64_t nv = 0, nf = 0;
  std::string_view tok_f;
  if (!parse_int(tok, nv) || !tokens.next(tok_f) || !parse_int(tok_f, nf) || nv < 0 || nf < 0)
    fail_at(ErrorKind::Garbage, file, lines.line, "bad OFF counts line");

  // A vertex line takes at least 6 bytes ("0 0 0\n"), a face line at least 8 ("3 0 0 0\n").
  uint64_t left = lines.remaining();
  if (uint64_t(nv) > left || uint64_t(nf) > left || uint64_t(nv) * 6 + uint64_t(nf) * 8 > left + 1)
    fail(ErrorKind::Truncated, file,
         "declares " + std::to_string(nv) + " vertices and " + std::to_string(nf) + " faces but has only " +
             std::to_string(left) + " bytes left");
  check_vertex_capacity(uint64_t(nv), file);

  SurfaceMesh mesh;
  mesh.vertices.reserve(size_t(nv));
  mesh.triangles.reserve(size_t(nf));
  for (int64_t i = 0; i < nv; ++i) {
    if (!lines.next_content(line))
      fail(ErrorKind::Truncated, file, "file ends after " + std::to_string(i) + " of " + std::to_string(nv) + " vertices");
    LineTokens t{line};
    Vec3 v;
    for (int k = 0; k < 3; ++k) {
      if (!t.next(tok) || !parse_double(tok, v[k]))
        fail_at(ErrorKind::Garbage, file, lines.line, "vertex " + std::to_string(i) + ": expected 3 numbers");
    }
    check_finite(v, i, file, lines.line);
    mesh.vertices.push_back(v);
  }
  std::vector<uint32_t> corners;
  for (int64_t f = 0; f < nf; ++f) {
    if (!lines.next_content(line))
      fail(ErrorKind::Truncated, file, "file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces");
    LineTokens t{line};
    int64_t n = 0;
    if (!t.next(tok) || !parse_int(tok, n))
      fail_at(ErrorKind::Garbage, file, lines.line, "face " + std::to_string(f) + ": bad corner count " + quote(tok));
    if (n < 3) fail_few_corners(file, lines.line, f, n);
    corners.clear();
    for (int64_t k = 0; k < n; ++k) {  // bounded: each corner consumes a token of this line
      int64_t idx = 0;
      if (!t.next(tok))
        fail_at(ErrorKind::Garbage, file, lines.line, "face " + std::to_string(f) + ": fewer indices than its count");
      if (!parse_int(tok, idx))
        fail_at(ErrorKind::Garbage, file, lines.line, "face " + std::to_string(f) + ": bad index " + quote(tok));
      if (idx < 0 || idx >= nv) fail_index(file, lines.line, f, idx, uint64_t(nv));
      corners.push_back(uint32_t(idx));
    }
    add_polygon(corners, mesh, notes);  // further tokens (colours) are ignored
  }
  finish(mesh, notes, file);
  return mesh;
}

// ---------------------------------------------------------------------------------------------
// OBJ

bool obj_ignored_statement(std::string_view kw) {
  static constexpr std::string_view kIgnored[] = {
      "vt", "vn", "vp", "o", "g", "s", "usemtl", "mtllib", "l", "p", "mg", "lod", "usemap", "maplib",
      "shadow_obj", "trace_obj", "bevel", "c_interp", "d_interp", "ctech", "stech", "cstype", "deg",
      "bmat", "step", "curv", "curv2", "surf", "parm", "trim", "hole", "scrv", "sp", "end", "con", "call", "csh"};
  for (std::string_view s : kIgnored)
    if (kw == s) return true;
  return false;
}

SurfaceMesh read_obj(std::string_view data, const std::string& file, ReadNotes& notes) {
  notes.format = "obj";
  SurfaceMesh mesh;
  LineReader lines{data};
  std::string_view line, tok;
  std::vector<uint32_t> corners;
  // Positive indices may name vertices defined further down; they are checked at the end.
  struct Pending { int64_t face, index, line; };
  std::vector<Pending> forward;
  int64_t face = 0;
  while (lines.next_content(line)) {
    LineTokens t{line};
    t.next(tok);
    if (tok == "v") {
      Vec3 v;
      for (int k = 0; k < 3; ++k)
        if (!t.next(tok) || !parse_double(tok, v[k]))
          fail_at(ErrorKind::Garbage, file, lines.line, "vertex " + std::to_string(mesh.vertices.size()) + ": expected 3 numbers");
      check_vertex_capacity(mesh.vertices.size() + 1, file);
      check_finite(v, int64_t(mesh.vertices.size()), file, lines.line);
      mesh.vertices.push_back(v);
    } else if (tok == "f") {
      corners.clear();
      const int64_t nv = int64_t(mesh.vertices.size());
      while (t.next(tok)) {
        std::string_view head = tok.substr(0, tok.find('/'));  // v, v/vt, v//vn, v/vt/vn
        int64_t idx = 0;
        if (!parse_int(head, idx) || idx == 0)
          fail_at(ErrorKind::Garbage, file, lines.line, "face " + std::to_string(face) + ": bad corner " + quote(tok));
        int64_t resolved = idx > 0 ? idx - 1 : nv + idx;  // negative: relative to the vertices so far
        if (resolved < 0 || resolved >= int64_t(kMaxVertices)) fail_index(file, lines.line, face, idx, uint64_t(nv));
        if (resolved >= nv) forward.push_back({face, idx, lines.line});
        corners.push_back(uint32_t(resolved));
      }
      if (corners.size() < 3) fail_few_corners(file, lines.line, face, int64_t(corners.size()));
      add_polygon(corners, mesh, notes);
      ++face;
    } else if (!obj_ignored_statement(tok)) {
      fail_at(ErrorKind::Garbage, file, lines.line, "unknown OBJ statement " + quote(tok));
    }
  }
  for (const Pending& p : forward)
    if (p.index > int64_t(mesh.vertices.size())) fail_index(file, p.line, p.face, p.index, mesh.vertices.size());
  finish(mesh, notes, file);
  return mesh;
}

// ---------------------------------------------------------------------------------------------
// STL

// Merges corners whose three coordinates are bit-identical, numbering vertices by first occurrence.
// Open addressing with linear probing over vertex ids: no per-entry allocation (STL files of
// millions of triangles weld three times as many corners).
class Welder {
 public:
  Welder(SurfaceMesh& mesh, size_t expected) : mesh_(mesh) { rehash(std::bit_ceil(std::max<size_t>(16, 2 * expected))); }
  uint32_t add(const Vec3& v, const std::string& file) {
    ++corners_;
    const Key key = key_of(v);
    size_t i = hash(key) & (slots_.size() - 1);
    for (; slots_[i] != kEmpty; i = (i + 1) & (slots_.size() - 1))
      if (key_of(mesh_.vertices[slots_[i]]) == key) return slots_[i];
    check_vertex_capacity(mesh_.vertices.size() + 1, file);
    const uint32_t id = uint32_t(mesh_.vertices.size());
    mesh_.vertices.push_back(v);
    slots_[i] = id;
    if (2 * mesh_.vertices.size() > slots_.size()) rehash(2 * slots_.size());
    return id;
  }
  int64_t welded() const { return corners_ - int64_t(mesh_.vertices.size()); }

 private:
  static constexpr uint32_t kEmpty = std::numeric_limits<uint32_t>::max();
  struct Key {
    uint64_t x, y, z;
    bool operator==(const Key&) const = default;
  };
  static Key key_of(const Vec3& v) {
    return {std::bit_cast<uint64_t>(v.x), std::bit_cast<uint64_t>(v.y), std::bit_cast<uint64_t>(v.z)};
  }
  static size_t hash(const Key& k) {
    uint64_t h = k.x * 0x9E3779B97F4A7C15ull;
    h = (h ^ (h >> 31) ^ k.y) * 0xC2B2AE3D27D4EB4Full;
    h = (h ^ (h >> 29) ^ k.z) * 0x165667B19E3779F9ull;
    return size_t(h ^ (h >> 32));
  }
  void rehash(size_t capacity) {
    slots_.assign(capacity, kEmpty);
    for (uint32_t id = 0; id < mesh_.vertices.size(); ++id) {
      size_t i = hash(key_of(mesh_.vertices[id])) & (capacity - 1);
      while (slots_[i] != kEmpty) i = (i + 1) & (capacity - 1);
      slots_[i] = id;
    }
  }
  SurfaceMesh& mesh_;
  std::vector<uint32_t> slots_;
  int64_t corners_ = 0;
};

uint32_t load_le32(const unsigned char* p) {
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}
float load_le_float(const unsigned char* p) { return std::bit_cast<float>(load_le32(p)); }

bool starts_with_solid(std::string_view data) {
  size_t i = 0;
  while (i < data.size() && is_space(data[i])) ++i;
  return data.size() - i >= 5 && iequals(data.substr(i, 5), "solid");
}

SurfaceMesh read_stl_binary(std::string_view data, const std::string& file, ReadNotes& notes) {
  notes.format = "stl-binary";
  if (data.size() < 84) fail(ErrorKind::Truncated, file, "binary STL shorter than its 84-byte header");
  const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
  const uint64_t n = load_le32(bytes + 80);
  if (84 + 50 * n > data.size())
    fail(ErrorKind::Truncated, file,
         "binary STL declares " + std::to_string(n) + " triangles (" + std::to_string(84 + 50 * n) +
             " bytes) but has " + std::to_string(data.size()) + " bytes");
  SurfaceMesh mesh;
  mesh.triangles.reserve(size_t(n));
  Welder welder(mesh, size_t(n / 2 + 3));
  for (uint64_t f = 0; f < n; ++f) {
    const unsigned char* p = bytes + 84 + 50 * f + 12;  // skip the normal: it is recomputed when needed
    Tri tri;
    for (int c = 0; c < 3; ++c) {
      Vec3 v{load_le_float(p), load_le_float(p + 4), load_le_float(p + 8)};
      p += 12;
      check_finite(v, int64_t(3 * f + c), file, 0);
      tri[c] = welder.add(v, file);
    }
    mesh.triangles.push_back(tri);
  }
  notes.vertices_welded = welder.welded();
  finish(mesh, notes, file);
  return mesh;
}

SurfaceMesh read_stl_ascii(std::string_view data, const std::string& file, ReadNotes& notes) {
  notes.format = "stl-ascii";
  SurfaceMesh mesh;
  Welder welder(mesh, data.size() / 200 + 3);
  TokenReader in{data};
  std::string_view tok;
  int64_t facet = 0, raw_vertex = 0;
  std::vector<uint32_t> corners;
  auto expect = [&](std::string_view word) {
    if (!in.next(tok)) fail(ErrorKind::Truncated, file, "file ends inside facet " + std::to_string(facet) + " (expected '" + std::string(word) + "')");
    if (!iequals(tok, word)) fail_at(ErrorKind::Garbage, file, in.line, "expected '" + std::string(word) + "', found " + quote(tok));
  };
  while (in.next(tok)) {
    if (!iequals(tok, "solid")) fail_at(ErrorKind::Garbage, file, in.line, "expected 'solid', found " + quote(tok));
    in.skip_line();  // the solid's name
    for (;;) {
      if (!in.next(tok)) fail(ErrorKind::Truncated, file, "file ends before 'endsolid'");
      if (iequals(tok, "endsolid")) { in.skip_line(); break; }
      if (!iequals(tok, "facet")) fail_at(ErrorKind::Garbage, file, in.line, "expected 'facet' or 'endsolid', found " + quote(tok));
      expect("normal");
      for (int k = 0; k < 3; ++k)  // normals are not used; some writers put nan there
        if (!in.next(tok)) fail(ErrorKind::Truncated, file, "file ends inside facet " + std::to_string(facet));
      expect("outer");
      expect("loop");
      corners.clear();
      for (;;) {
        if (!in.next(tok)) fail(ErrorKind::Truncated, file, "file ends inside facet " + std::to_string(facet));
        if (iequals(tok, "endloop")) break;
        if (!iequals(tok, "vertex")) fail_at(ErrorKind::Garbage, file, in.line, "expected 'vertex' or 'endloop', found " + quote(tok));
        Vec3 v;
        for (int k = 0; k < 3; ++k) {
          if (!in.next(tok)) fail(ErrorKind::Truncated, file, "file ends inside facet " + std::to_string(facet));
          if (!parse_double(tok, v[k])) fail_at(ErrorKind::Garbage, file, in.line, "bad coordinate " + quote(tok));
        }
        check_finite(v, raw_vertex++, file, in.line);
        corners.push_back(welder.add(v, file));
      }
      if (corners.size() < 3) fail_few_corners(file, in.line, facet, int64_t(corners.size()));
      expect("endfacet");
      add_polygon(corners, mesh, notes);
      ++facet;
    }
  }
  notes.vertices_welded = welder.welded();
  finish(mesh, notes, file);
  return mesh;
}

SurfaceMesh read_stl(std::string_view data, const std::string& file, ReadNotes& notes) {
  bool size_matches = data.size() >= 84 &&
                      84 + 50 * uint64_t(load_le32(reinterpret_cast<const unsigned char*>(data.data()) + 80)) == data.size();
  if (size_matches || !starts_with_solid(data)) return read_stl_binary(data, file, notes);
  return read_stl_ascii(data, file, notes);
}

// ---------------------------------------------------------------------------------------------
// PLY

enum class PlyType { I8, U8, I16, U16, I32, U32, F32, F64 };

bool ply_type_from_name(std::string_view s, PlyType& t) {
  static constexpr std::pair<std::string_view, PlyType> kNames[] = {
      {"char", PlyType::I8},    {"int8", PlyType::I8},     {"uchar", PlyType::U8},    {"uint8", PlyType::U8},
      {"short", PlyType::I16},  {"int16", PlyType::I16},   {"ushort", PlyType::U16},  {"uint16", PlyType::U16},
      {"int", PlyType::I32},    {"int32", PlyType::I32},   {"uint", PlyType::U32},    {"uint32", PlyType::U32},
      {"float", PlyType::F32},  {"float32", PlyType::F32}, {"double", PlyType::F64},  {"float64", PlyType::F64}};
  for (const auto& [name, type] : kNames)
    if (s == name) { t = type; return true; }
  return false;
}

size_t ply_size(PlyType t) {
  switch (t) {
    case PlyType::I8: case PlyType::U8: return 1;
    case PlyType::I16: case PlyType::U16: return 2;
    case PlyType::I32: case PlyType::U32: case PlyType::F32: return 4;
    case PlyType::F64: return 8;
  }
  return 1;
}

bool ply_is_float(PlyType t) { return t == PlyType::F32 || t == PlyType::F64; }

struct PlyProperty {
  std::string name;
  bool is_list = false;
  PlyType count_type = PlyType::U8;
  PlyType type = PlyType::F32;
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
      else fail_at(ErrorKind::UnsupportedFormat, file, ln, "unknown PLY format " + quote(tok));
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
        if (ply_is_float(p.count_type)) fail_at(ErrorKind::Garbage, file, ln, "list count type must be an integer type");
      } else if (!ply_type_from_name(a, p.type) || !t.next(name)) {
        fail_at(ErrorKind::Garbage, file, ln, "bad property line");
      }
      p.name = std::string(name);
      h.elements.back().props.push_back(std::move(p));
    } else {
      fail_at(ErrorKind::Garbage, file, ln, "unknown PLY header line " + quote(tok));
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
      if (!fprops[i].is_list || ply_is_float(fprops[i].type))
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
      min_bytes += h.encoding == PlyEncoding::Ascii ? 2 : ply_size(p.is_list ? p.count_type : p.type);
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
      : body_(body), enc_(enc), tokens_{body, 0, first_line}, file_(file) {
    swap_ = (enc == PlyEncoding::BinaryLE) != (std::endian::native == std::endian::little);
  }
  void locate(const std::string& element, int64_t index) { element_ = &element; index_ = index; }

  double real(PlyType t) {
    if (enc_ == PlyEncoding::Ascii) {
      double v = 0;
      std::string_view tok = token();
      if (!parse_double(tok, v)) garbage("bad number " + quote(tok));
      return v;
    }
    return binary_real(t);
  }
  int64_t integer(PlyType t) {
    if (enc_ == PlyEncoding::Ascii) {
      int64_t v = 0;
      std::string_view tok = token();
      if (!parse_int(tok, v)) garbage("bad integer " + quote(tok));
      return v;
    }
    return int64_t(binary_real(t));  // every integer type up to 32 bits is exact in a double
  }
  void skip(PlyType t, uint64_t n) {
    if (enc_ == PlyEncoding::Ascii) {
      for (uint64_t i = 0; i < n; ++i) real(t);  // each value consumes a token: bounded by the file
      return;
    }
    if (n > (body_.size() - pos_) / ply_size(t)) truncated();
    pos_ += n * ply_size(t);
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
  template <class T>
  T load() {
    if (body_.size() - pos_ < sizeof(T)) truncated();
    unsigned char b[sizeof(T)];
    std::memcpy(b, body_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    if (swap_) std::reverse(b, b + sizeof(T));
    T v;
    std::memcpy(&v, b, sizeof(T));
    return v;
  }
  double binary_real(PlyType t) {
    switch (t) {
      case PlyType::I8: return load<int8_t>();
      case PlyType::U8: return load<uint8_t>();
      case PlyType::I16: return load<int16_t>();
      case PlyType::U16: return load<uint16_t>();
      case PlyType::I32: return load<int32_t>();
      case PlyType::U32: return load<uint32_t>();
      case PlyType::F32: return load<float>();
      case PlyType::F64: return load<double>();
    }
    return 0;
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
  bool swap_ = false;
  const std::string* element_ = nullptr;
  int64_t index_ = 0;
};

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

// ---------------------------------------------------------------------------------------------

std::string load_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) fail(ErrorKind::Unreadable, path, "is a directory");
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) fail(ErrorKind::Unreadable, path, std::string("cannot open: ") + std::strerror(errno));
  std::string data;
  auto size = std::filesystem::file_size(path, ec);
  if (!ec) data.reserve(size_t(size));
  char buf[1 << 16];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) data.append(buf, n);
  bool bad = std::ferror(f);
  std::fclose(f);
  if (bad) fail(ErrorKind::Unreadable, path, "read error");
  return data;
}

std::string lower_extension(const std::string& name) {
  std::string ext = std::filesystem::path(name).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

enum class Format { Off, Obj, Stl, Ply };

Format format_of(const std::string& name) {
  std::string ext = lower_extension(name);
  if (ext == ".off") return Format::Off;
  if (ext == ".obj") return Format::Obj;
  if (ext == ".stl") return Format::Stl;
  if (ext == ".ply") return Format::Ply;
  fail(ErrorKind::UnsupportedFormat, name,
       "unknown extension '" + ext + "' (expected .off, .obj, .stl or .ply)");
}

}  // namespace

SurfaceMesh read_surface_from_bytes(std::string_view bytes, const std::string& name, ReadNotes& notes) {
  Format format = format_of(name);
  notes = ReadNotes{};
  if (std::all_of(bytes.begin(), bytes.end(), is_space)) fail(ErrorKind::EmptyInput, name, "file is empty");
  switch (format) {
    case Format::Off: return read_off(bytes, name, notes);
    case Format::Obj: return read_obj(bytes, name, notes);
    case Format::Stl: return read_stl(bytes, name, notes);
    case Format::Ply: return read_ply(bytes, name, notes);
  }
  fail(ErrorKind::UnsupportedFormat, name, "unknown format");
}

SurfaceMesh read_surface(const std::string& path, ReadNotes& notes) {
  format_of(path);  // an unknown extension is reported before the file is opened
  std::string data = load_file(path);
  return read_surface_from_bytes(data, path, notes);
}

}  // namespace hexref
