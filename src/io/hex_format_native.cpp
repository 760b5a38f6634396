// The native `.hex` format (layout documented in io/hex_mesh_io.h).
#include "io/hex_io_detail.h"

#include "core/huge_pages.h"

namespace hexref::detail {

void write_native(OutBuffer& out, const HexMesh& m) {
  out.put("hexref-hex 1\nvertices ");
  out.put_int(static_cast<int64_t>(m.vertices.size()));
  out.put('\n');
  for (const Vec3& p : m.vertices) {
    out.put_xyz(p);
    out.put('\n');
  }
  out.put("hexes ");
  out.put_int(static_cast<int64_t>(m.hexes.size()));
  out.put('\n');
  for (size_t h = 0; h < m.hexes.size(); ++h) {
    for (uint32_t v : m.hexes[h]) {
      out.put_int(int64_t(v) + 1);
      out.put(' ');
    }
    out.put_int(m.region.empty() ? -1 : m.region[h]);
    out.put(' ');
    out.put_int(m.level.empty() ? -1 : m.level[h]);
    out.put('\n');
  }
  if (!m.hanging.empty()) put_hanging(out, m);
}

// A region/level column of all -1 means "unknown" (empty); -1 mixed with values is an error.
static void settle_column(Cursor& in, std::vector<int32_t>& column, const char* name) {
  size_t unknown = 0;
  for (int32_t v : column) unknown += (v == -1);
  if (unknown == column.size()) {
    column.clear();
  } else if (unknown != 0) {
    for (size_t h = 0; h < column.size(); ++h)
      if (column[h] == -1)
        in.fail(ErrorKind::Garbage, "hex " + std::to_string(h) + " has " + name + " -1 (unknown) while others have one",
                {int64_t(h) + 1});
  }
}

HexMesh read_native(const std::string& path, std::string_view data) {
  Cursor in(path, data);
  in.expect("hexref-hex");
  if (in.integer("format version") != 1) in.fail(ErrorKind::UnsupportedFormat, "only hexref-hex version 1 is known");
  HexMesh m;
  in.expect("vertices");
  int64_t nv = in.integer("vertex count", 0, UINT32_MAX);
  in.check_count(nv, 6, "vertices");
  resize_huge(m.vertices, static_cast<size_t>(nv));
  for (int64_t i = 0; i < nv; ++i) {
    Vec3& p = m.vertices[static_cast<size_t>(i)];
    for (int k = 0; k < 3; ++k) p[k] = in.real("coordinate of vertex", i + 1);
  }
  in.expect("hexes");
  int64_t nh = in.integer("hex count", 0, UINT32_MAX);
  in.check_count(nh, 20, "hexes");
  resize_huge(m.hexes, static_cast<size_t>(nh));
  resize_huge(m.region, static_cast<size_t>(nh));
  resize_huge(m.level, static_cast<size_t>(nh));
  for (int64_t h = 0; h < nh; ++h) {
    for (int k = 0; k < 8; ++k) {
      int64_t v = in.integer("hex vertex");
      if (v < 1 || v > nv)
        in.fail(ErrorKind::Garbage, "hex " + std::to_string(h + 1) + ": vertex " + std::to_string(v) +
                                        " out of range 1.." + std::to_string(nv), {h + 1});
      m.hexes[static_cast<size_t>(h)][k] = static_cast<uint32_t>(v - 1);
    }
    m.region[static_cast<size_t>(h)] = static_cast<int32_t>(in.integer("region", -1, INT32_MAX - 1));
    m.level[static_cast<size_t>(h)] = static_cast<int32_t>(in.integer("level", -1, INT32_MAX));
  }
  settle_column(in, m.region, "region");
  settle_column(in, m.level, "level");
  if (!in.at_end()) {
    in.expect("hanging");
    read_hanging(in, m);
  }
  if (!in.at_end()) in.fail(ErrorKind::Garbage, "unexpected text after the mesh: " + quote_token(in.peek()));
  return m;
}

}  // namespace hexref::detail
