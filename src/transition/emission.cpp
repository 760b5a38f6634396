#include "transition/emission.h"

#include <array>

#include "core/error.h"

namespace hexref::transition {

void emit_template(const PlacedTemplate& placed, const CellTree& tree, const Cell& cell, const TransitionSink& sink) {
  const uint32_t s = tree.size_of(cell);
  const uint32_t o[3] = {cell.origin.i, cell.origin.j, cell.origin.k};
  std::array<uint32_t, 9 * 9 * 9> id;
  id.fill(UINT32_MAX);
  auto vertex = [&](const Point8& p) {
    uint32_t& v = id[(p[2] * 9 + p[1]) * 9 + p[0]];
    if (v != UINT32_MAX) return v;
    bool on_lattice = true, on_boundary = false;
    for (int a = 0; a < 3; ++a) {
      on_lattice &= (uint64_t(p[a]) * s) % 8 == 0;
      on_boundary |= p[a] == 0 || p[a] == 8;
    }
    if (on_lattice) {
      v = sink.lattice_vertex({o[0] + p[0] * s / 8, o[1] + p[1] * s / 8, o[2] + p[2] * s / 8});
      return v;
    }
    if (on_boundary)  // never: the templates' boundary points are quarters (templates.h)
      throw Error(ErrorKind::InvariantViolated, "transition template point off the lattice on a cell face");
    uint32_t lo[3], hi[3];
    for (int a = 0; a < 3; ++a) lo[a] = o[a] + p[a] * s / 8, hi[a] = o[a] + (p[a] * s + 7) / 8;
    Vec3 sum;
    for (int c = 0; c < 8; ++c)
      sum += tree.lattice().point(cell.block, {(c & 1) ? hi[0] : lo[0], (c & 2) ? hi[1] : lo[1], (c & 4) ? hi[2] : lo[2]});
    v = sink.new_vertex((1.0 / 8) * sum);
    return v;
  };
  for (const TemplateHex& h : placed_template(placed.kind, placed.symmetry)) {
    Hex hex;
    for (int i = 0; i < 8; ++i) hex[i] = vertex(h[i]);
    sink.hex(hex);
  }
}

}  // namespace hexref::transition
