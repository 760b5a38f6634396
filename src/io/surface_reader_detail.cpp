#include "io/surface_reader_detail.h"

namespace hexref::surface_detail {

[[noreturn]] void fail(ErrorKind kind, const std::string& file, const std::string& what, std::vector<int64_t> elements) {
  throw Error(kind, file + ": " + what, file, std::move(elements));
}

[[noreturn]] void fail_at(ErrorKind kind, const std::string& file, int64_t line, const std::string& what,
                          std::vector<int64_t> elements) {
  throw Error(kind, file + ":" + std::to_string(line) + ": " + what, file, std::move(elements));
}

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

void finish(SurfaceMesh& mesh, ReadNotes& notes, const std::string& file) {
  if (mesh.triangles.empty()) fail(ErrorKind::EmptyInput, file, "no triangles");
  std::vector<char> used(mesh.vertices.size(), 0);
  for (const Tri& t : mesh.triangles)
    for (uint32_t v : t) used[v] = 1;
  notes.unreferenced_vertices = std::count(used.begin(), used.end(), 0);
}

}  // namespace hexref::surface_detail
