// Exodus II (.exo, .e) through the SEACAS exodus C API (Debian libexodusii-dev, over netCDF): the library that
// Cubit, MOOSE and Sierra use themselves, so names, maps and the classic netCDF layout are what their readers
// expect. Optional at configure time (HEXREF_EXODUS); without it, writing .exo is Error(BadOption).
//
// Layout: coordinates in double ("x", "y", "z"), one HEX8 element block per region (id region + 1, named as in
// io/mesh_sets.h), elements numbered block by block with the element number map giving each one's hex index + 1
// (the position in the HexMesh), then the side sets and node sets of io/mesh_sets.h (ids 1, 2, ... in that
// order, named), and `level` as an element variable at one time step (time 0) when the mesh has levels.
// HEX8 node order is VTK's (bottom 1-2-3-4, top 5-6-7-8 above them); Exodus numbers the sides of a HEX8
// 1: nodes 1-2-6-5, 2: 2-3-7-6, 3: 3-4-8-7, 4: 1-5-8-4, 5: 1-4-3-2, 6: 5-6-7-8, so kHexFaces {0..5} are sides
// {5, 6, 1, 2, 3, 4}. No QA record (it holds the date): the same mesh gives the same bytes.
#include <algorithm>
#include <numeric>
#include <vector>

#include "core/cancel.h"
#include "io/hex_io_detail.h"
#include "io/mesh_sets.h"

#ifdef HEXREF_HAVE_EXODUS
#include <exodusII.h>
#endif

namespace hexref::detail {

#ifndef HEXREF_HAVE_EXODUS

bool exodus_available() { return false; }
void write_exodus(const std::string&, const HexMesh&, const std::string& path) {
  throw Error(ErrorKind::BadOption, "cannot write " + path + ": " + kExodusMissing, path);
}

#else

bool exodus_available() { return true; }

namespace {

constexpr int kExodusSide[6] = {5, 6, 1, 2, 3, 4};  // kHexFaces index -> Exodus HEX8 side

class ExodusFile {
 public:
  ExodusFile(const std::string& temp, const std::string& path) : path_(path) {
    ex_opts(0);  // library code never prints: failures come back as codes
    int cpu_word = 8, io_word = 8;
    id_ = ex_create(temp.c_str(), EX_CLOBBER, &cpu_word, &io_word);
    if (id_ < 0) fail("ex_create", id_);
  }
  ~ExodusFile() {
    if (id_ >= 0) ex_close(id_);
  }
  ExodusFile(const ExodusFile&) = delete;
  ExodusFile& operator=(const ExodusFile&) = delete;

  int id() const { return id_; }
  void check(int rc, const char* call) const {
    if (rc < 0) fail(call, rc);
  }
  void close() {
    const int rc = ex_close(id_);
    id_ = -1;
    check(rc, "ex_close");
  }

 private:
  [[noreturn]] void fail(const char* call, int rc) const {
    throw Error(ErrorKind::WriteFailed,
                "cannot write " + path_ + ": the exodus library's " + call + " failed (code " + std::to_string(rc) + ")",
                path_);
  }
  std::string path_;
  int id_ = -1;
};

void put_coordinates(const ExodusFile& f, const HexMesh& m) {
  std::vector<double> xyz[3];
  for (int a = 0; a < 3; ++a) {
    xyz[a].reserve(m.vertices.size());
    for (const Vec3& p : m.vertices) xyz[a].push_back(p[a]);
  }
  f.check(ex_put_coord(f.id(), xyz[0].data(), xyz[1].data(), xyz[2].data()), "ex_put_coord");
  char x[] = "x", y[] = "y", z[] = "z";
  char* names[] = {x, y, z};
  f.check(ex_put_coord_names(f.id(), names), "ex_put_coord_names");
}

// The hexes of each region, in block order; returns the file's element number (1-based) of every hex.
std::vector<int> put_blocks(const ExodusFile& f, const HexMesh& m, const MeshSets& sets) {
  std::vector<int> element(m.hexes.size());
  std::vector<int> hex_of;  // file element - 1 -> hex
  hex_of.reserve(m.hexes.size());
  for (int32_t r : sets.regions) {
    const size_t first = hex_of.size();
    for (size_t h = 0; h < m.hexes.size(); ++h)
      if (m.region.empty() || m.region[h] == r) hex_of.push_back(int(h));
    const int64_t count = int64_t(hex_of.size() - first);
    const ex_entity_id block = r + 1;
    f.check(ex_put_block(f.id(), EX_ELEM_BLOCK, block, "HEX8", count, 8, 0, 0, 0), "ex_put_block");
    std::vector<int> conn;
    conn.reserve(size_t(8 * count));
    for (size_t e = first; e < hex_of.size(); ++e)
      for (uint32_t v : m.hexes[size_t(hex_of[e])]) conn.push_back(int(v) + 1);
    f.check(ex_put_conn(f.id(), EX_ELEM_BLOCK, block, conn.data(), nullptr, nullptr), "ex_put_conn");
    f.check(ex_put_name(f.id(), EX_ELEM_BLOCK, block, region_set_name(m, r).c_str()), "ex_put_name");
    check_cancelled();
  }
  for (size_t e = 0; e < hex_of.size(); ++e) element[size_t(hex_of[e])] = int(e) + 1;
  std::vector<int> number_map(hex_of.size());
  for (size_t e = 0; e < hex_of.size(); ++e) number_map[e] = hex_of[e] + 1;
  f.check(ex_put_id_map(f.id(), EX_ELEM_MAP, number_map.data()), "ex_put_id_map");
  return element;
}

void put_side_sets(const ExodusFile& f, const MeshSets& sets, const std::vector<int>& element) {
  for (size_t s = 0; s < sets.side_sets.size(); ++s) {
    const SideSet& set = sets.side_sets[s];
    std::vector<std::pair<int, int>> sides;
    sides.reserve(set.sides.size());
    for (const HexSide& x : set.sides) sides.push_back({element[x.hex], kExodusSide[x.face]});
    std::sort(sides.begin(), sides.end());
    std::vector<int> elems, numbers;
    for (const auto& [e, n] : sides) elems.push_back(e), numbers.push_back(n);
    const ex_entity_id id = ex_entity_id(s + 1);
    f.check(ex_put_set_param(f.id(), EX_SIDE_SET, id, int64_t(sides.size()), 0), "ex_put_set_param");
    f.check(ex_put_set(f.id(), EX_SIDE_SET, id, elems.data(), numbers.data()), "ex_put_set");
    f.check(ex_put_name(f.id(), EX_SIDE_SET, id, set.name.c_str()), "ex_put_name");
  }
}

void put_node_sets(const ExodusFile& f, const MeshSets& sets) {
  for (size_t s = 0; s < sets.node_sets.size(); ++s) {
    const NodeSet& set = sets.node_sets[s];
    std::vector<int> nodes;
    nodes.reserve(set.nodes.size());
    for (uint32_t v : set.nodes) nodes.push_back(int(v) + 1);
    const ex_entity_id id = ex_entity_id(s + 1);
    f.check(ex_put_set_param(f.id(), EX_NODE_SET, id, int64_t(nodes.size()), 0), "ex_put_set_param");
    f.check(ex_put_set(f.id(), EX_NODE_SET, id, nodes.data(), nullptr), "ex_put_set");
    f.check(ex_put_name(f.id(), EX_NODE_SET, id, set.name.c_str()), "ex_put_name");
  }
}

void put_levels(const ExodusFile& f, const HexMesh& m, const MeshSets& sets) {
  if (m.level.empty()) return;
  f.check(ex_put_variable_param(f.id(), EX_ELEM_BLOCK, 1), "ex_put_variable_param");
  char level[] = "level";
  char* names[] = {level};
  f.check(ex_put_variable_names(f.id(), EX_ELEM_BLOCK, 1, names), "ex_put_variable_names");
  const double time = 0;
  f.check(ex_put_time(f.id(), 1, &time), "ex_put_time");
  for (int32_t r : sets.regions) {
    std::vector<double> values;
    for (size_t h = 0; h < m.hexes.size(); ++h)
      if (m.region.empty() || m.region[h] == r) values.push_back(m.level[h]);
    f.check(ex_put_var(f.id(), 1, EX_ELEM_BLOCK, 1, r + 1, int64_t(values.size()), values.data()), "ex_put_var");
  }
}

}  // namespace

void write_exodus(const std::string& temp, const HexMesh& m, const std::string& path) {
  // The API counts in int here (EX_ALL_INT64_API needs netCDF-4, whose HDF5 files hold timestamps).
  if (m.vertices.size() > size_t(INT32_MAX) || m.hexes.size() > size_t(INT32_MAX))
    throw Error(ErrorKind::ResourceLimit, "cannot write " + path + ": Exodus ids here are 32-bit (at most 2^31-1 nodes and hexes)",
                path);
  const MeshSets sets = mesh_sets(m);
  ExodusFile f(temp, path);
  f.check(ex_put_init(f.id(), "hexref", 3, int64_t(m.vertices.size()), int64_t(m.hexes.size()), int64_t(sets.regions.size()),
                      int64_t(sets.node_sets.size()), int64_t(sets.side_sets.size())),
          "ex_put_init");
  put_coordinates(f, m);
  const std::vector<int> element = put_blocks(f, m, sets);
  put_side_sets(f, sets, element);
  put_node_sets(f, sets);
  put_levels(f, m, sets);
  f.close();
}

#endif

}  // namespace hexref::detail
