// OFF surfaces: "OFF", the counts (on that line or the next), vertex lines, polygon lines ("n i1 ... in",
// further tokens such as colours ignored); "#" comments.
#include "io/surface_reader_detail.h"

namespace hexref::surface_detail {

SurfaceMesh read_off(std::string_view data, const std::string& file, ReadNotes& notes) {
  notes.format = "off";
  LineReader lines{data};
  std::string_view line, tok;
  if (!lines.next_content(line)) fail(ErrorKind::EmptyInput, file, "no OFF header");
  LineTokens tokens{line};
  tokens.next(tok);
  if (tok != "OFF") fail_at(ErrorKind::Garbage, file, lines.line, "expected 'OFF' header, found " + quote_token(tok));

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
      fail_at(ErrorKind::Garbage, file, lines.line, "face " + std::to_string(f) + ": bad corner count " + quote_token(tok));
    if (n < 3) fail_few_corners(file, lines.line, f, n);
    corners.clear();
    for (int64_t k = 0; k < n; ++k) {  // bounded: each corner consumes a token of this line
      int64_t idx = 0;
      if (!t.next(tok))
        fail_at(ErrorKind::Garbage, file, lines.line, "face " + std::to_string(f) + ": fewer indices than its count");
      if (!parse_int(tok, idx))
        fail_at(ErrorKind::Garbage, file, lines.line, "face " + std::to_string(f) + ": bad index " + quote_token(tok));
      if (idx < 0 || idx >= nv) fail_index(file, lines.line, f, idx, uint64_t(nv));
      corners.push_back(uint32_t(idx));
    }
    add_polygon(corners, mesh, notes);  // further tokens (colours) are ignored
  }
  finish(mesh, notes, file);
  return mesh;
}

}  // namespace hexref::surface_detail
