// OBJ surfaces: "v" vertices and "f" polygons (v, v/vt, v//vn, v/vt/vn; negative indices relative); the other
// statements of the format are ignored, an unknown one is Garbage.
#include "io/surface_reader_detail.h"

namespace hexref::surface_detail {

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
          fail_at(ErrorKind::Garbage, file, lines.line, "face " + std::to_string(face) + ": bad corner " + quote_token(tok));
        int64_t resolved = idx > 0 ? idx - 1 : nv + idx;  // negative: relative to the vertices so far
        if (resolved < 0 || resolved >= int64_t(kMaxVertices)) fail_index(file, lines.line, face, idx, uint64_t(nv));
        if (resolved >= nv) forward.push_back({face, idx, lines.line});
        corners.push_back(uint32_t(resolved));
      }
      if (corners.size() < 3) fail_few_corners(file, lines.line, face, int64_t(corners.size()));
      add_polygon(corners, mesh, notes);
      ++face;
    } else if (!obj_ignored_statement(tok)) {
      fail_at(ErrorKind::Garbage, file, lines.line, "unknown OBJ statement " + quote_token(tok));
    }
  }
  for (const Pending& p : forward)
    if (p.index > int64_t(mesh.vertices.size())) fail_index(file, p.line, p.face, p.index, mesh.vertices.size());
  finish(mesh, notes, file);
  return mesh;
}

}  // namespace hexref::surface_detail
