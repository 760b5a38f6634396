// STL surfaces, binary and ascii (told apart by the binary size rule, then by a leading "solid"); corners with
// bit-identical coordinates are welded into one vertex.
#include "io/surface_reader_detail.h"

#include <bit>
#include <limits>

namespace hexref::surface_detail {

namespace {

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
    if (!iequals(tok, word)) fail_at(ErrorKind::Garbage, file, in.line, "expected '" + std::string(word) + "', found " + quote_token(tok));
  };
  while (in.next(tok)) {
    if (!iequals(tok, "solid")) fail_at(ErrorKind::Garbage, file, in.line, "expected 'solid', found " + quote_token(tok));
    in.skip_line();  // the solid's name
    for (;;) {
      if (!in.next(tok)) fail(ErrorKind::Truncated, file, "file ends before 'endsolid'");
      if (iequals(tok, "endsolid")) { in.skip_line(); break; }
      if (!iequals(tok, "facet")) fail_at(ErrorKind::Garbage, file, in.line, "expected 'facet' or 'endsolid', found " + quote_token(tok));
      expect("normal");
      for (int k = 0; k < 3; ++k)  // normals are not used; some writers put nan there
        if (!in.next(tok)) fail(ErrorKind::Truncated, file, "file ends inside facet " + std::to_string(facet));
      expect("outer");
      expect("loop");
      corners.clear();
      for (;;) {
        if (!in.next(tok)) fail(ErrorKind::Truncated, file, "file ends inside facet " + std::to_string(facet));
        if (iequals(tok, "endloop")) break;
        if (!iequals(tok, "vertex")) fail_at(ErrorKind::Garbage, file, in.line, "expected 'vertex' or 'endloop', found " + quote_token(tok));
        Vec3 v;
        for (int k = 0; k < 3; ++k) {
          if (!in.next(tok)) fail(ErrorKind::Truncated, file, "file ends inside facet " + std::to_string(facet));
          if (!parse_double(tok, v[k])) fail_at(ErrorKind::Garbage, file, in.line, "bad coordinate " + quote_token(tok));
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

}  // namespace

SurfaceMesh read_stl(std::string_view data, const std::string& file, ReadNotes& notes) {
  bool size_matches = data.size() >= 84 &&
                      84 + 50 * uint64_t(load_le32(reinterpret_cast<const unsigned char*>(data.data()) + 80)) == data.size();
  if (size_matches || !starts_with_solid(data)) return read_stl_binary(data, file, notes);
  return read_stl_ascii(data, file, notes);
}

}  // namespace hexref::surface_detail
