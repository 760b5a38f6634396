// Gmsh MSH 4.1 and 2.2 ASCII. Element type 5 (8-node hexahedron); Gmsh's hex corner order equals VTK's,
// so nodes are written as they are. Regions become 3D physical groups with tag region+1 (Gmsh needs
// tags > 0) named "exterior" (region 0) and "object_k"; one volume entity per region (entity tag region+1).
// Levels are an $ElementData view named "level".
#include <algorithm>
#include <map>

#include "io/hex_io_detail.h"

namespace hexref::detail {

namespace {

constexpr int kGmshHex = 5;

std::string region_name(int32_t region) { return region == 0 ? "exterior" : "object_" + std::to_string(region); }

// The regions present, in ascending order (empty when the mesh has none).
std::vector<int32_t> regions_present(const HexMesh& m) {
  std::vector<int32_t> r(m.region);
  std::sort(r.begin(), r.end());
  r.erase(std::unique(r.begin(), r.end()), r.end());
  return r;
}

void put_physical_names(OutBuffer& out, const std::vector<int32_t>& regions) {
  if (regions.empty()) return;
  out.put("$PhysicalNames\n");
  out.put_int(int64_t(regions.size()));
  out.put('\n');
  for (int32_t r : regions) {
    out.put("3 ");
    out.put_int(int64_t(r) + 1);
    out.put(" \"");
    out.put(region_name(r));
    out.put("\"\n");
  }
  out.put("$EndPhysicalNames\n");
}

void put_level_data(OutBuffer& out, const HexMesh& m) {
  if (m.level.empty()) return;
  out.put("$ElementData\n1\n\"level\"\n1\n0\n3\n0\n1\n");
  out.put_int(int64_t(m.hexes.size()));
  out.put('\n');
  for (size_t h = 0; h < m.hexes.size(); ++h) {
    out.put_int(int64_t(h) + 1);
    out.put(' ');
    out.put_int(m.level[h]);
    out.put('\n');
  }
  out.put("$EndElementData\n");
}

void put_hex_nodes(OutBuffer& out, const Hex& h) {
  for (uint32_t v : h) {
    out.put(' ');
    out.put_int(int64_t(v) + 1);
  }
  out.put('\n');
}

void write_msh41(OutBuffer& out, const HexMesh& m) {
  const std::vector<int32_t> regions = regions_present(m);
  // Entity per region (tag region+1), or a single entity 1 without physical group when regions are unknown.
  std::vector<int32_t> entity_region = regions.empty() ? std::vector<int32_t>{-1} : regions;
  std::vector<std::vector<uint32_t>> members(entity_region.size());
  for (size_t h = 0; h < m.hexes.size(); ++h) {
    size_t e = regions.empty() ? 0 : size_t(std::lower_bound(regions.begin(), regions.end(), m.region[h]) - regions.begin());
    members[e].push_back(uint32_t(h));
  }
  out.put("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n");
  put_physical_names(out, regions);
  out.put("$Entities\n0 0 0 ");
  out.put_int(int64_t(entity_region.size()));
  out.put('\n');
  for (size_t e = 0; e < entity_region.size(); ++e) {
    Vec3 lo{0, 0, 0}, hi{0, 0, 0};
    bool first = true;
    for (uint32_t h : members[e])
      for (uint32_t v : m.hexes[h]) {
        const Vec3& p = m.vertices[v];
        if (first) lo = hi = p;
        first = false;
        for (int k = 0; k < 3; ++k) {
          lo[k] = std::min(lo[k], p[k]);
          hi[k] = std::max(hi[k], p[k]);
        }
      }
    out.put_int(regions.empty() ? 1 : int64_t(entity_region[e]) + 1);
    out.put(' ');
    out.put_xyz(lo);
    out.put(' ');
    out.put_xyz(hi);
    out.put(regions.empty() ? " 0 0\n" : " 1 ");
    if (!regions.empty()) {
      out.put_int(int64_t(entity_region[e]) + 1);
      out.put(" 0\n");
    }
  }
  out.put("$EndEntities\n$Nodes\n");
  const int64_t nv = int64_t(m.vertices.size());
  const int64_t first_entity = regions.empty() ? 1 : int64_t(regions.front()) + 1;
  if (nv == 0) {
    out.put("0 0 0 0\n");
  } else {
    // All nodes in one block on the first volume: every node needs an entity, any one of its hexes' will do.
    out.put("1 ");
    out.put_int(nv);
    out.put(" 1 ");
    out.put_int(nv);
    out.put("\n3 ");
    out.put_int(first_entity);
    out.put(" 0 ");
    out.put_int(nv);
    out.put('\n');
    for (int64_t i = 1; i <= nv; ++i) {
      out.put_int(i);
      out.put('\n');
    }
    for (const Vec3& p : m.vertices) {
      out.put_xyz(p);
      out.put('\n');
    }
  }
  out.put("$EndNodes\n$Elements\n");
  const int64_t nh = int64_t(m.hexes.size());
  size_t blocks = 0;
  for (const auto& mem : members) blocks += !mem.empty();
  out.put_int(int64_t(blocks));
  out.put(' ');
  out.put_int(nh);
  out.put(nh == 0 ? " 0 0\n" : " 1 ");
  if (nh != 0) {
    out.put_int(nh);
    out.put('\n');
  }
  for (size_t e = 0; e < entity_region.size(); ++e) {
    if (members[e].empty()) continue;
    out.put("3 ");
    out.put_int(regions.empty() ? 1 : int64_t(entity_region[e]) + 1);
    out.put(" 5 ");
    out.put_int(int64_t(members[e].size()));
    out.put('\n');
    for (uint32_t h : members[e]) {
      out.put_int(int64_t(h) + 1);  // element tag = hex index + 1, so reading by tag restores the order
      put_hex_nodes(out, m.hexes[h]);
    }
  }
  out.put("$EndElements\n");
  put_level_data(out, m);
}

void write_msh22(OutBuffer& out, const HexMesh& m) {
  out.put("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n");
  put_physical_names(out, regions_present(m));
  out.put("$Nodes\n");
  out.put_int(int64_t(m.vertices.size()));
  out.put('\n');
  for (size_t i = 0; i < m.vertices.size(); ++i) {
    out.put_int(int64_t(i) + 1);
    out.put(' ');
    out.put_xyz(m.vertices[i]);
    out.put('\n');
  }
  out.put("$EndNodes\n$Elements\n");
  out.put_int(int64_t(m.hexes.size()));
  out.put('\n');
  for (size_t h = 0; h < m.hexes.size(); ++h) {
    out.put_int(int64_t(h) + 1);
    out.put(" 5 2 ");
    // Tags: physical group (0 = none), elementary entity.
    int64_t tag = m.region.empty() ? 0 : int64_t(m.region[h]) + 1;
    out.put_int(tag);
    out.put(' ');
    out.put_int(m.region.empty() ? 1 : tag);
    put_hex_nodes(out, m.hexes[h]);
  }
  out.put("$EndElements\n");
  put_level_data(out, m);
}

}  // namespace

void write_msh(OutBuffer& out, const HexMesh& m, int version) {
  if (version == 22) write_msh22(out, m);
  else write_msh41(out, m);
}

// ---- reader ----

namespace {

constexpr int64_t kMaxTag = int64_t(1) << 62;

// Dimension and node count of Gmsh element types (0 when unknown).
struct GmshType {
  int dim = -1;
  int nodes = 0;
};
GmshType gmsh_type(int64_t t) {
  switch (t) {
    case 15: return {0, 1};
    case 1: return {1, 2};   case 8: return {1, 3};   case 26: return {1, 4};  case 27: return {1, 5};  case 28: return {1, 6};
    case 2: return {2, 3};   case 3: return {2, 4};   case 9: return {2, 6};   case 10: return {2, 9};  case 16: return {2, 8};
    case 20: return {2, 9};  case 21: return {2, 10}; case 22: return {2, 12}; case 23: return {2, 15}; case 24: return {2, 15};
    case 25: return {2, 21};
    case 4: return {3, 4};   case 5: return {3, 8};   case 6: return {3, 6};   case 7: return {3, 5};   case 11: return {3, 10};
    case 12: return {3, 27}; case 13: return {3, 18}; case 14: return {3, 14}; case 17: return {3, 20}; case 18: return {3, 15};
    case 19: return {3, 13}; case 29: return {3, 20}; case 30: return {3, 35}; case 31: return {3, 56}; case 92: return {3, 64};
    case 93: return {3, 125};
    default: return {};
  }
}

const char* gmsh_type_name(int64_t t) {
  switch (t) {
    case 4: case 11: case 29: case 30: case 31: return "tetrahedron";
    case 6: case 13: case 18: return "prism";
    case 7: case 14: case 19: return "pyramid";
    case 12: case 17: case 92: case 93: return "higher-order hexahedron";
    default: return "3D element";
  }
}

struct RawHex {
  int64_t tag;
  int64_t physical;  // 0 when none
  std::array<int64_t, 8> nodes;
};

class MshReader {
 public:
  MshReader(const std::string& path, std::string_view data) : path_(path), in_(path, data) {}

  HexMesh read() {
    if (in_.peek() != "$MeshFormat") in_.fail(ErrorKind::Garbage, "not a Gmsh file (no $MeshFormat)");
    while (!in_.at_end()) {
      std::string_view section = in_.token("section");
      if (section.empty() || section[0] != '$') in_.fail(ErrorKind::Garbage, "expected a $Section, got " + quote_token(section));
      std::string name(section.substr(1));
      bool parsed = true;  // parsed sections end with $End<name>; skipped ones consume it themselves
      if (name == "MeshFormat") mesh_format();
      else if (!have_format_) in_.fail(ErrorKind::Garbage, "$MeshFormat must come first");
      else if (name == "PhysicalNames") physical_names();
      else if (name == "Entities" && v4_) entities();
      else if (name == "Nodes") v4_ ? nodes41() : nodes22();
      else if (name == "Elements") v4_ ? elements41() : elements22();
      else if (name == "ElementData") element_data();
      else if (name == "PartitionedEntities") in_.fail(ErrorKind::UnsupportedFormat, "partitioned meshes are not supported");
      else if (name == "ParametricNodes") in_.fail(ErrorKind::UnsupportedFormat, "$ParametricNodes is not supported");
      else parsed = false, skip_section(name);
      if (parsed) in_.expect("$End" + name);
    }
    return assemble();
  }

 private:
  void mesh_format() {
    std::string_view version = in_.token("format version");
    int64_t file_type = in_.integer("file type");
    in_.integer("data size");
    if (version == "4.1") v4_ = true;
    else if (version == "2.2" || version == "2.1" || version == "2" || version == "2.0") v4_ = false;
    else in_.fail(ErrorKind::UnsupportedFormat, "MSH version " + quote_token(version) + " is not supported (4.1 or 2.2)");
    if (file_type != 0) in_.fail(ErrorKind::UnsupportedFormat, "binary MSH is not supported (write ASCII)");
    have_format_ = true;
  }

  void skip_section(const std::string& name) {
    const std::string end = "$End" + name;
    in_.rest_of_line();
    while (in_.remaining() > 0) {
      std::string_view line = in_.rest_of_line();
      size_t a = line.find_first_not_of(" \t"), b = line.find_last_not_of(" \t");
      if (a != std::string_view::npos && line.substr(a, b - a + 1) == end) return;
    }
    in_.fail(ErrorKind::Truncated, "missing " + end);
  }

  // The rest of the line without surrounding blanks and quotes.
  std::string quoted_line() {
    std::string_view s = in_.rest_of_line();
    size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
    if (a == std::string_view::npos) return {};
    s = s.substr(a, b - a + 1);
    if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
    return std::string(s);
  }

  void physical_names() {
    int64_t n = in_.integer("physical name count", 0);
    in_.check_count(n, 6, "physical names");
    for (int64_t i = 0; i < n; ++i) {
      int64_t dim = in_.integer("physical dimension", 0, 3);
      int64_t tag = in_.integer("physical tag", -kMaxTag, kMaxTag);
      std::string name = quoted_line();
      if (dim == 3) names3d_[tag] = name;
    }
  }

  // Reads "numPhysicalTags tags...", returns the first (0 when none).
  int64_t physical_list() {
    int64_t n = in_.integer("physical tag count", 0);
    in_.check_count(n, 2, "physical tags");
    int64_t first = 0;
    for (int64_t i = 0; i < n; ++i) {
      int64_t t = in_.integer("physical tag", -kMaxTag, kMaxTag);
      if (i == 0) first = t;
    }
    return first;
  }

  void entities() {
    int64_t counts[4];
    for (auto& c : counts) {
      c = in_.integer("entity count", 0);
      in_.check_count(c, 8, "entities");
    }
    for (int dim = 0; dim < 4; ++dim)
      for (int64_t i = 0; i < counts[dim]; ++i) {
        int64_t tag = in_.integer("entity tag", -kMaxTag, kMaxTag);
        for (int k = 0; k < (dim == 0 ? 3 : 6); ++k) in_.real("entity bounding box");
        int64_t physical = physical_list();
        if (dim > 0) {
          int64_t nb = in_.integer("bounding entity count", 0);
          in_.check_count(nb, 2, "bounding entities");
          for (int64_t b = 0; b < nb; ++b) in_.integer("bounding entity");
        }
        if (dim == 3) volume_physical_[tag] = physical;
      }
  }

  void add_node(int64_t tag, Vec3 p) {
    node_tags_.push_back(tag);
    coords_.push_back(p);
  }

  void nodes41() {
    int64_t blocks = in_.integer("node block count", 0);
    int64_t total = in_.integer("node count", 0, UINT32_MAX);
    in_.integer("min node tag");
    in_.integer("max node tag");
    in_.check_count(total, 8, "nodes");
    in_.check_count(blocks, 8, "node blocks");
    node_tags_.reserve(size_t(total));
    coords_.reserve(size_t(total));
    for (int64_t b = 0; b < blocks; ++b) {
      int64_t dim = in_.integer("entity dimension", 0, 3);
      in_.integer("entity tag");
      int64_t parametric = in_.integer("parametric flag", 0, 1);
      int64_t n = in_.integer("nodes in block", 0, total - int64_t(node_tags_.size()));
      in_.check_count(n, 8, "nodes");
      size_t first = node_tags_.size();
      for (int64_t i = 0; i < n; ++i) add_node(in_.integer("node tag", 1, kMaxTag), Vec3{});
      for (int64_t i = 0; i < n; ++i) {
        Vec3& p = coords_[first + size_t(i)];
        for (int k = 0; k < 3; ++k) p[k] = in_.real("coordinate of node", node_tags_[first + size_t(i)]);
        for (int64_t k = 0; k < (parametric ? dim : 0); ++k) in_.real("parametric coordinate");
      }
    }
    if (int64_t(node_tags_.size()) != total) in_.fail(ErrorKind::Garbage, "node blocks do not add up to the node count");
  }

  void nodes22() {
    int64_t n = in_.integer("node count", 0, UINT32_MAX);
    in_.check_count(n, 8, "nodes");
    node_tags_.reserve(size_t(n));
    coords_.reserve(size_t(n));
    for (int64_t i = 0; i < n; ++i) {
      int64_t tag = in_.integer("node tag", 1, kMaxTag);
      Vec3 p;
      for (int k = 0; k < 3; ++k) p[k] = in_.real("coordinate of node", tag);
      add_node(tag, p);
    }
  }

  [[noreturn]] void not_hex(int64_t tag, int64_t type) {
    in_.fail(ErrorKind::Garbage, "element " + std::to_string(tag) + " is a " + gmsh_type_name(type) + " (type " +
                                     std::to_string(type) + "); only linear hexahedra (type 5) are accepted", {tag});
  }

  void read_hex_nodes(RawHex& h) {
    for (auto& v : h.nodes) v = in_.integer("node tag", 1, kMaxTag);
  }

  void elements41() {
    int64_t blocks = in_.integer("element block count", 0);
    int64_t total = in_.integer("element count", 0);
    in_.integer("min element tag");
    in_.integer("max element tag");
    in_.check_count(total, 4, "elements");
    in_.check_count(blocks, 8, "element blocks");
    for (int64_t b = 0; b < blocks; ++b) {
      int64_t dim = in_.integer("entity dimension", 0, 3);
      int64_t entity = in_.integer("entity tag", -kMaxTag, kMaxTag);
      int64_t type = in_.integer("element type");
      int64_t n = in_.integer("elements in block", 0);
      in_.check_count(n, 4, "elements");
      if (dim < 3) {  // boundary elements: one per line, skipped whole
        in_.rest_of_line();
        for (int64_t i = 0; i < n; ++i) {
          if (in_.remaining() == 0) in_.fail(ErrorKind::Truncated, "element block ends early");
          in_.rest_of_line();
        }
        continue;
      }
      if (type != kGmshHex && n > 0) not_hex(in_.integer("element tag"), type);
      auto it = volume_physical_.find(entity);
      int64_t physical = it == volume_physical_.end() ? 0 : it->second;
      hexes_.reserve(hexes_.size() + size_t(n));
      for (int64_t i = 0; i < n; ++i) {
        RawHex h;
        h.tag = in_.integer("element tag", 1, kMaxTag);
        h.physical = physical;
        read_hex_nodes(h);
        hexes_.push_back(h);
      }
    }
  }

  void elements22() {
    int64_t n = in_.integer("element count", 0);
    in_.check_count(n, 8, "elements");
    for (int64_t i = 0; i < n; ++i) {
      int64_t tag = in_.integer("element tag", 1, kMaxTag);
      int64_t type = in_.integer("element type");
      int64_t ntags = in_.integer("tag count", 0, 64);
      GmshType t = gmsh_type(type);
      if (t.dim < 0) in_.fail(ErrorKind::Garbage, "element " + std::to_string(tag) + " has unknown type " + std::to_string(type), {tag});
      if (t.dim == 3 && type != kGmshHex) not_hex(tag, type);
      if (t.dim < 3) {
        in_.rest_of_line();
        continue;
      }
      RawHex h;
      h.tag = tag;
      h.physical = 0;
      for (int64_t k = 0; k < ntags; ++k) {
        int64_t v = in_.integer("element tag value", -kMaxTag, kMaxTag);
        if (k == 0) h.physical = v;
      }
      read_hex_nodes(h);
      hexes_.push_back(h);
    }
  }

  void element_data() {
    int64_t nstrings = in_.integer("string tag count", 0, 64);
    in_.rest_of_line();
    std::string name;
    for (int64_t i = 0; i < nstrings; ++i) {
      if (in_.remaining() == 0) in_.fail(ErrorKind::Truncated, "ElementData ends early");
      std::string s = quoted_line();
      if (i == 0) name = s;
    }
    int64_t nreals = in_.integer("real tag count", 0, 64);
    for (int64_t i = 0; i < nreals; ++i) in_.real("real tag");
    int64_t nints = in_.integer("integer tag count", 0, 64);
    int64_t ints[3] = {0, 1, 0};
    for (int64_t i = 0; i < nints; ++i) {
      int64_t v = in_.integer("integer tag");
      if (i < 3) ints[i] = v;
    }
    const int64_t ncomp = ints[1], count = ints[2];
    if (ncomp < 1 || ncomp > 64) in_.fail(ErrorKind::Garbage, "ElementData component count out of range");
    in_.check_count(count, 4, "ElementData values");
    const bool keep = name == "level" && ncomp == 1;
    if (keep) level_data_.reserve(size_t(count));
    for (int64_t i = 0; i < count; ++i) {
      int64_t tag = in_.integer("element tag", 1, kMaxTag);
      for (int64_t c = 0; c < ncomp; ++c) {
        if (!keep) {
          in_.real("value");
          continue;
        }
        double v = in_.real("level");
        if (!(v >= 0 && v <= INT32_MAX) || v != double(int32_t(v))) in_.fail(ErrorKind::Garbage, "level is not a non-negative integer");
        level_data_.push_back({tag, int32_t(v)});
      }
    }
  }

  // Region from the physical tag: tag-1 when every 3D physical name is hexref's own ("exterior" for tag 1,
  // "object_k" for tag k+1), otherwise the tag itself.
  bool hexref_names() const {
    if (names3d_.empty()) return false;
    for (const auto& [tag, name] : names3d_)
      if (name != region_name(int32_t(std::clamp<int64_t>(tag - 1, 0, INT32_MAX)))) return false;
    return true;
  }

  HexMesh assemble() {
    HexMesh m;
    IdMap nodes;
    nodes.build(node_tags_, path_, "node");
    m.vertices.resize(coords_.size());
    for (size_t k = 0; k < coords_.size(); ++k) m.vertices[k] = coords_[nodes.order()[k]];
    std::vector<int64_t> tags(hexes_.size());
    for (size_t i = 0; i < hexes_.size(); ++i) tags[i] = hexes_[i].tag;
    IdMap elements;
    elements.build(tags, path_, "element");
    m.hexes.resize(hexes_.size());
    bool all_physical = !hexes_.empty();
    const bool shift = hexref_names();
    m.region.resize(hexes_.size());
    for (size_t k = 0; k < hexes_.size(); ++k) {
      const RawHex& h = hexes_[elements.order()[k]];
      for (int c = 0; c < 8; ++c) {
        int64_t v = nodes.index(h.nodes[c]);
        if (v < 0)
          throw Error(ErrorKind::Garbage, path_ + ": element " + std::to_string(h.tag) + " uses node " +
                                              std::to_string(h.nodes[c]) + ", which does not exist", path_, {h.tag});
        m.hexes[k][c] = uint32_t(v);
      }
      int64_t region = shift ? h.physical - 1 : h.physical;
      if (h.physical <= 0 || region > INT32_MAX) all_physical = false;
      else m.region[k] = int32_t(region);
    }
    if (!all_physical) m.region.clear();
    // Levels only when every hex has one.
    if (!level_data_.empty()) {
      m.level.assign(hexes_.size(), -1);
      for (const auto& [tag, value] : level_data_) {
        int64_t k = elements.index(tag);
        if (k >= 0) m.level[size_t(k)] = value;
      }
      if (std::find(m.level.begin(), m.level.end(), -1) != m.level.end()) m.level.clear();
    }
    return m;
  }

  const std::string& path_;
  Cursor in_;
  bool v4_ = false, have_format_ = false;
  std::map<int64_t, std::string> names3d_;
  std::map<int64_t, int64_t> volume_physical_;
  std::vector<int64_t> node_tags_;
  std::vector<Vec3> coords_;
  std::vector<RawHex> hexes_;
  std::vector<std::pair<int64_t, int32_t>> level_data_;
};

}  // namespace

HexMesh read_msh(const std::string& path, std::string_view data) { return MshReader(path, data).read(); }

}  // namespace hexref::detail
