// Internal helpers shared by the surface readers (surface_format_*.cpp; not a public interface): errors naming the
// file and line, line and token scanning, and the checks and construction every format ends with.
#pragma once
#include <algorithm>
#include <cctype>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "io/surface_readers.h"
#include "io/text_parse.h"

namespace hexref::surface_detail {

inline constexpr uint64_t kMaxVertices = UINT32_MAX;  // vertex ids are uint32_t

[[noreturn]] void fail(ErrorKind kind, const std::string& file, const std::string& what, std::vector<int64_t> elements = {});
[[noreturn]] void fail_at(ErrorKind kind, const std::string& file, int64_t line, const std::string& what,
                          std::vector<int64_t> elements = {});

inline bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }
inline bool is_space(char c) { return is_blank(c) || c == '\n'; }

inline bool iequals(std::string_view a, std::string_view b) {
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

// NonFinite naming the vertex (and the line when > 0).
void check_finite(const Vec3& v, int64_t index, const std::string& file, int64_t line);
void check_vertex_capacity(uint64_t count, const std::string& file);  // ResourceLimit beyond 2^32-1 vertices
// Fan-triangulates one polygon of already range-checked indices.
void add_polygon(const std::vector<uint32_t>& corners, SurfaceMesh& mesh, ReadNotes& notes);
[[noreturn]] void fail_index(const std::string& file, int64_t line, int64_t face, int64_t index, uint64_t vertex_count);
[[noreturn]] void fail_few_corners(const std::string& file, int64_t line, int64_t face, int64_t n);
// Empty check and unreferenced-vertex count, common to all formats.
void finish(SurfaceMesh& mesh, ReadNotes& notes, const std::string& file);

// The formats (surface_format_off.cpp, _obj, _stl, _ply): `data` is the whole file, not empty.
SurfaceMesh read_off(std::string_view data, const std::string& file, ReadNotes& notes);
SurfaceMesh read_obj(std::string_view data, const std::string& file, ReadNotes& notes);
SurfaceMesh read_stl(std::string_view data, const std::string& file, ReadNotes& notes);
SurfaceMesh read_ply(std::string_view data, const std::string& file, ReadNotes& notes);

}  // namespace hexref::surface_detail
