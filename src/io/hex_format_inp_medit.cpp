// Abaqus/CalculiX .inp and MEDIT .mesh. Both number the hex corners like VTK (C3D8 and MEDIT Hexahedra: face
// 1-2-3-4, then the opposite face 5-6-7-8 with node i+4 across from node i), so nodes are written as they are.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <unordered_map>

#include "core/parallel.h"
#include "exact/hex_validity.h"
#include "io/hex_io_detail.h"

namespace hexref {

namespace detail {
namespace {

struct InpReal {
  char text[32];
  size_t size = 0;
  double value = 0;  // what the text reads back as
};

InpReal format_inp_real(double v) {
  if (!std::isfinite(v)) throw Error(ErrorKind::InvariantViolated, "an .inp number must be finite");
  InpReal r;
  char* end = r.text + sizeof r.text;
  auto shortest = std::to_chars(r.text, end, v);
  r.size = size_t(shortest.ptr - r.text);
  r.value = v;
  if (r.size <= kInpRealWidth) return r;  // round-trips by construction
  // Too long: the most significant digits that fit, in whichever of %g's form and the exponent form fits.
  auto fits = [&](std::to_chars_result t) {
    r.size = size_t(t.ptr - r.text);
    return t.ec == std::errc() && r.size <= kInpRealWidth && parse_double({r.text, r.size}, r.value) && std::isfinite(r.value);
  };
  for (int digits = 16; digits >= 1; --digits)
    if (fits(std::to_chars(r.text, end, v, std::chars_format::general, digits)) ||
        fits(std::to_chars(r.text, end, v, std::chars_format::scientific, digits - 1)))
      return r;
  char shown[32];
  std::snprintf(shown, sizeof shown, "%.17g", v);
  throw Error(ErrorKind::InvariantViolated, std::string("the number ") + shown + " does not fit an .inp field");
}

}  // namespace
}  // namespace detail

std::string inp_real(double v) {
  const detail::InpReal r = detail::format_inp_real(v);
  return std::string(r.text, r.size);
}

}  // namespace hexref

namespace hexref::detail {

namespace {

// Hex indices grouped by region, regions ascending (one group with region -1 when regions are unknown).
std::vector<std::pair<int32_t, std::vector<uint32_t>>> by_region(const HexMesh& m) {
  std::map<int32_t, std::vector<uint32_t>> groups;
  for (size_t h = 0; h < m.hexes.size(); ++h) groups[m.region.empty() ? -1 : m.region[h]].push_back(uint32_t(h));
  return {groups.begin(), groups.end()};
}

void put_id_list(OutBuffer& out, const std::vector<uint32_t>& hexes) {
  for (size_t i = 0; i < hexes.size(); ++i) {
    out.put_int(int64_t(hexes[i]) + 1);
    out.put((i % 16 == 15 || i + 1 == hexes.size()) ? "\n" : ", ");  // Abaqus: at most 16 entries per line
  }
}

void put_inp_real(OutBuffer& out, double v) {
  const InpReal r = format_inp_real(v);
  out.put(std::string_view(r.text, r.size));
}

// The coordinates as the file stores them: what read_inp reads back.
std::vector<Vec3> written_coordinates(const HexMesh& m) {
  std::vector<Vec3> w(m.vertices.size());
  parallel_for(size_t(0), w.size(), [&](size_t i) {
    for (int k = 0; k < 3; ++k) w[i][k] = format_inp_real(m.vertices[i][k]).value;
  });
  return w;
}

std::array<Vec3, 8> corners(const std::vector<Vec3>& x, const Hex& h) {
  std::array<Vec3, 8> c;
  for (int i = 0; i < 8; ++i) c[size_t(i)] = x[h[size_t(i)]];
  return c;
}

struct PointHash {
  size_t operator()(const Vec3& p) const {
    uint64_t h = 0;
    for (int k = 0; k < 3; ++k) {
      const double x = p[k] + 0.0;  // -0 and 0 are one point
      uint64_t b;
      std::memcpy(&b, &x, sizeof b);
      h = (h ^ b) * 0x100000001b3ull;
    }
    return size_t(h ^ (h >> 29));
  }
};

// Rounding must not break what holds in memory: a hex certified valid stays certified valid on the written
// coordinates (the exact certificate decides, on those doubles), and distinct vertices stay distinct. Rounding
// is monotone in each coordinate, so the box faces stay planes; hanging nodes move off their constraint by
// at most 5e-13 of the largest coordinate (13 digits at least), far inside I-HANG's 1e-9.
void refuse_broken_rounding(const HexMesh& m, const std::vector<Vec3>& w, const std::string& path) {
  std::vector<char> moved(m.vertices.size(), 0);
  size_t moved_count = 0;
  for (size_t i = 0; i < w.size(); ++i) moved_count += moved[i] = !(w[i] == m.vertices[i]);
  if (moved_count == 0) return;
  auto refuse = [&](const std::string& what, int64_t element) {
    throw Error(ErrorKind::InvariantViolated,
                "cannot write " + path + ": rounding the node coordinates to " + std::to_string(kInpRealWidth) +
                    " characters " + what + " (write .vtu, .msh or .hex, which keep every bit)", path, {element});
  };
  std::vector<char> broken(m.hexes.size(), 0);
  parallel_for(size_t(0), m.hexes.size(), [&](size_t h) {
    const Hex& hex = m.hexes[h];
    if (std::none_of(hex.begin(), hex.end(), [&](uint32_t v) { return moved[v]; })) return;
    broken[h] = !exact::hex_certified_valid(corners(w, hex)) && exact::hex_certified_valid(corners(m.vertices, hex));
  });
  if (auto it = std::find(broken.begin(), broken.end(), 1); it != broken.end()) {
    const int64_t h = it - broken.begin() + 1;
    refuse("makes hex " + std::to_string(h) + " invalid (exact certificate)", h);
  }
  // Two vertices can only meet where one of them moved: the moved ones by written position, then every vertex.
  std::unordered_map<Vec3, uint32_t, PointHash> at;
  at.reserve(moved_count);
  for (size_t i = 0; i < w.size(); ++i)
    if (moved[i]) at.emplace(w[i], uint32_t(i));
  for (size_t i = 0; i < w.size(); ++i) {
    auto it = at.find(w[i]);
    if (it != at.end() && !(m.vertices[it->second] == m.vertices[i]))
      refuse("makes nodes " + std::to_string(std::min<size_t>(i, it->second) + 1) + " and " +
                 std::to_string(std::max<size_t>(i, it->second) + 1) + " coincide", -1);
  }
}

using Terms = std::vector<std::pair<uint32_t, double>>;  // (vertex, weight): vertex = sum weight * master

// Each hanging node's constraint over nodes that do not hang. HexMesh::hanging can chain (the corner of a
// coarse face can itself sit on a coarser edge); a solver eliminates each dependent DOF once and Abaqus does
// not take it on another equation's independent side, so a hanging master is replaced by its own constraint.
class Constraints {
 public:
  Constraints(const HexMesh& m, const std::string& path)
      : m_(m), path_(path), terms_(m.hanging.size()), state_(m.hanging.size(), 0) {
    for (size_t i = 0; i < m.hanging.size(); ++i) {
      auto [it, fresh] = index_.emplace(m.hanging[i].vertex, uint32_t(i));
      if (fresh) continue;
      const HangingNode &a = m.hanging[it->second], &b = m.hanging[i];
      if (a.kind != b.kind || !std::equal(a.masters.begin(), a.masters.begin() + a.kind, b.masters.begin()))
        fail("node " + std::to_string(b.vertex + 1) + " has two different hanging-node constraints", b.vertex);
    }
  }
  // The expanded constraint of the first entry of each hanging vertex; empty for a repeated entry.
  const Terms& of(size_t i) {
    static const Terms none;
    if (index_.at(m_.hanging[i].vertex) != i) return none;
    return expand(uint32_t(i), 0);
  }

 private:
  static constexpr int kMaxDepth = 64;  // hexref's 2:1 meshes chain one or two deep

  [[noreturn]] void fail(const std::string& what, uint32_t vertex) const {
    throw Error(ErrorKind::InvariantViolated, "cannot write " + path_ + ": " + what, path_, {int64_t(vertex) + 1});
  }

  const Terms& expand(uint32_t i, int depth) {
    if (state_[i] == 2) return terms_[i];
    const HangingNode& g = m_.hanging[i];
    if (state_[i] == 1 || depth > kMaxDepth)
      fail("the hanging-node constraint of node " + std::to_string(g.vertex + 1) + " depends on itself (or chains over " +
               std::to_string(kMaxDepth) + " deep)", g.vertex);
    state_[i] = 1;
    Terms t;
    auto add = [&t](uint32_t v, double w) {
      auto it = std::find_if(t.begin(), t.end(), [v](const auto& e) { return e.first == v; });
      if (it == t.end()) t.push_back({v, w});
      else it->second += w;
    };
    for (int k = 0; k < g.kind; ++k) {
      const double w = 1.0 / g.kind;
      auto master = index_.find(g.masters[size_t(k)]);
      if (master == index_.end()) add(g.masters[size_t(k)], w);
      else
        for (const auto& [v, wv] : expand(master->second, depth + 1)) add(v, w * wv);  // dyadic: exact
    }
    terms_[i] = std::move(t);
    state_[i] = 2;
    return terms_[i];
  }

  const HexMesh& m_;
  const std::string& path_;
  std::unordered_map<uint32_t, uint32_t> index_;  // hanging vertex -> its first entry
  std::vector<Terms> terms_;
  std::vector<char> state_;  // 0 new, 1 being expanded, 2 done
};

// *EQUATION: per hanging node and DOF (1-3 displacements, 11 temperature), the term count, then
// "node, dof, coefficient" triples, the dependent first with coefficient 1, at most 4 terms per line.
void put_equations(OutBuffer& out, const HexMesh& m) {
  if (m.hanging.empty()) return;
  Constraints constraints(m, out.path());
  out.put("** hanging nodes: each is tied to the nodes of the coarser edge or face it lies on\n*EQUATION\n");
  for (size_t i = 0; i < m.hanging.size(); ++i) {
    const Terms& t = constraints.of(i);
    if (t.empty()) continue;
    for (int dof : {1, 2, 3, 11}) {
      out.put_int(int64_t(t.size()) + 1);
      out.put('\n');
      auto term = [&](uint32_t v, double c) {
        out.put_int(int64_t(v) + 1);
        out.put(", ");
        out.put_int(dof);
        out.put(", ");
        put_inp_real(out, c);
      };
      term(m.hanging[i].vertex, 1);
      for (size_t k = 0; k < t.size(); ++k) {
        out.put((k + 1) % 4 == 0 ? "\n" : ", ");
        term(t[k].first, -t[k].second);
      }
      out.put('\n');
    }
  }
}

}  // namespace

void write_inp(OutBuffer& out, const HexMesh& m) {
  const std::vector<Vec3> written = written_coordinates(m);
  refuse_broken_rounding(m, written, out.path());
  out.put("*HEADING\nhexref hexahedral mesh\n*NODE\n");
  for (size_t i = 0; i < m.vertices.size(); ++i) {
    out.put_int(int64_t(i) + 1);
    for (int k = 0; k < 3; ++k) {
      out.put(", ");
      put_inp_real(out, m.vertices[i][k]);
    }
    out.put('\n');
  }
  for (const auto& [region, hexes] : by_region(m)) {
    out.put("*ELEMENT, TYPE=C3D8, ELSET=");
    out.put(region < 0 ? std::string("HEXES") : "REGION_" + std::to_string(region));
    out.put('\n');
    for (uint32_t h : hexes) {
      out.put_int(int64_t(h) + 1);
      for (uint32_t v : m.hexes[h]) {
        out.put(", ");
        out.put_int(int64_t(v) + 1);
      }
      out.put('\n');
    }
  }
  // NALL and EALL: CalculiX 2.20 defines neither, and a deck needs them for *NODE PRINT and one *SOLID SECTION.
  for (const auto& [keyword, count] :
       {std::pair<const char*, size_t>{"*NSET, NSET=NALL", m.vertices.size()}, {"*ELSET, ELSET=EALL", m.hexes.size()}}) {
    if (count == 0) continue;
    out.put(keyword);
    out.put(", GENERATE\n1, ");
    out.put_int(int64_t(count));
    out.put(", 1\n");
  }
  if (!m.level.empty()) {
    std::map<int32_t, std::vector<uint32_t>> levels;
    for (size_t h = 0; h < m.hexes.size(); ++h) levels[m.level[h]].push_back(uint32_t(h));
    for (const auto& [level, hexes] : levels) {
      out.put("*ELSET, ELSET=LEVEL_");
      out.put_int(level);
      out.put('\n');
      put_id_list(out, hexes);
    }
  }
  put_equations(out, m);
}

// ---- inp reader ----

namespace {

std::string_view trim(std::string_view s) {
  size_t a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string_view::npos ? std::string_view() : s.substr(a, b - a + 1);
}

std::string upper(std::string_view s) {
  std::string r(s);
  for (char& c : r) c = (c >= 'a' && c <= 'z') ? char(c - 'a' + 'A') : c;
  return r;
}

// "LEVEL_3" with prefix "LEVEL_" -> 3; -1 when it does not match.
int64_t suffix_number(const std::string& name, const std::string& prefix) {
  int64_t v = -1;
  if (name.rfind(prefix, 0) != 0 || !parse_int(std::string_view(name).substr(prefix.size()), v) || v < 0 || v > INT32_MAX)
    return -1;
  return v;
}

class InpReader {
 public:
  InpReader(const std::string& path, std::string_view data) : path_(path), data_(data) {}

  HexMesh read() {
    size_t pos = 0;
    while (pos < data_.size()) {
      size_t nl = data_.find('\n', pos);
      if (nl == std::string_view::npos) nl = data_.size();
      std::string_view line = trim(data_.substr(pos, nl - pos));
      pos = nl + 1;
      ++line_no_;
      if (line.empty() || line.substr(0, 2) == "**") continue;
      if (line[0] == '*') keyword(line);
      else data_line(line);
    }
    if (!pending_.empty()) fail(ErrorKind::Truncated, "element " + pending_[0] + " is incomplete at the end of the file");
    return assemble();
  }

 private:
  enum class Mode { Skip, Node, Hex, OtherElement, LevelSet };

  [[noreturn]] void fail(ErrorKind kind, const std::string& msg, std::vector<int64_t> elements = {}) const {
    throw Error(kind, path_ + ":" + std::to_string(line_no_) + ": " + msg, path_, std::move(elements));
  }

  std::vector<std::string_view> fields(std::string_view line) const {
    std::vector<std::string_view> f;
    size_t start = 0;
    for (;;) {
      size_t comma = line.find(',', start);
      f.push_back(trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    return f;
  }

  int64_t id(std::string_view s, const char* what) const {
    int64_t v = 0;
    if (!parse_int(s, v)) fail(ErrorKind::Garbage, std::string("expected an integer (") + what + "), got " + quote_token(s));
    if (v < 1 || v > (int64_t(1) << 62)) fail(ErrorKind::Garbage, std::string(what) + " " + std::to_string(v) + " out of range");
    return v;
  }

  void keyword(std::string_view line) {
    if (!pending_.empty()) fail(ErrorKind::Garbage, "element " + pending_[0] + " is incomplete");
    std::vector<std::string_view> f = fields(line.substr(1));
    std::string key = upper(f[0]);
    std::map<std::string, std::string> options;
    for (size_t i = 1; i < f.size(); ++i) {
      size_t eq = f[i].find('=');
      if (eq == std::string_view::npos) options[upper(f[i])] = "";
      else options[upper(trim(f[i].substr(0, eq)))] = upper(trim(f[i].substr(eq + 1)));
    }
    mode_ = Mode::Skip;
    if (key == "INCLUDE") fail(ErrorKind::UnsupportedFormat, "*INCLUDE is not supported");
    if (key == "NODE") {
      mode_ = Mode::Node;
    } else if (key == "ELEMENT") {
      const std::string type = options["TYPE"];
      std::string base = type.rfind("DC3D", 0) == 0 ? type.substr(1) : type;  // heat-transfer bricks: same nodes
      if (base.rfind("C3D8", 0) == 0 && base.find_first_of("0123456789", 4) == std::string::npos) {
        mode_ = Mode::Hex;
        current_region_ = suffix_number(options["ELSET"], "REGION_");
      } else if (base.rfind("C3D", 0) == 0) {
        mode_ = Mode::OtherElement;
        other_type_ = type;
      }  // anything else (shells, beams, 2D elements): lower-dimensional, skipped
    } else if (key == "ELSET") {
      int64_t level = suffix_number(options["ELSET"], "LEVEL_");
      if (level >= 0) {
        mode_ = Mode::LevelSet;
        current_level_ = int32_t(level);
        generate_ = options.count("GENERATE") > 0;
      }
    }
  }

  void data_line(std::string_view line) {
    switch (mode_) {
      case Mode::Skip: return;
      case Mode::Node: return node(line);
      case Mode::Hex: return hex(line);
      case Mode::LevelSet: return level_set(line);
      case Mode::OtherElement: {
        std::string first(fields(line)[0]);
        int64_t v = 0;
        parse_int(first, v);
        fail(ErrorKind::Garbage, "element " + first + " has type " + other_type_ + "; only linear hexahedra (C3D8) are accepted", {v});
      }
    }
  }

  void node(std::string_view line) {
    auto f = fields(line);
    if (f.size() < 4 || f[3].empty()) fail(ErrorKind::Garbage, "a node line needs an id and 3 coordinates");
    node_ids_.push_back(id(f[0], "node id"));
    Vec3 p;
    for (int k = 0; k < 3; ++k) {
      if (!parse_double(f[size_t(k) + 1], p[k]))
        fail(ErrorKind::Garbage, "node " + std::string(f[0]) + ": bad coordinate " + quote_token(f[size_t(k) + 1]));
      if (!std::isfinite(p[k]))
        fail(ErrorKind::NonFinite, "node " + std::string(f[0]) + ": coordinate is not finite", {node_ids_.back()});
    }
    coords_.push_back(p);
  }

  // Element data may continue on the next line (after a trailing comma); 9 fields make one hex.
  void hex(std::string_view line) {
    for (std::string_view f : fields(line))
      if (!f.empty()) pending_.emplace_back(f);
    if (pending_.size() < 9) return;
    if (pending_.size() > 9) fail(ErrorKind::Garbage, "element " + pending_[0] + " has more than 8 nodes");
    RawHex h;
    h.id = id(pending_[0], "element id");
    for (int k = 0; k < 8; ++k) h.nodes[k] = id(pending_[size_t(k) + 1], "node id");
    h.region = current_region_;
    hexes_.push_back(h);
    pending_.clear();
  }

  void level_set(std::string_view line) {
    auto f = fields(line);
    if (generate_) {
      if (f.size() < 2) fail(ErrorKind::Garbage, "GENERATE needs first, last[, step]");
      int64_t a = id(f[0], "element id"), b = id(f[1], "element id");
      int64_t step = f.size() > 2 && !f[2].empty() ? id(f[2], "step") : 1;
      if (b < a || (b - a) / step > int64_t(data_.size())) fail(ErrorKind::Garbage, "bad GENERATE range");
      for (int64_t e = a; e <= b; e += step) level_of_.push_back({e, current_level_});
      return;
    }
    for (std::string_view s : f)
      if (!s.empty()) level_of_.push_back({id(s, "element id"), current_level_});
  }

  HexMesh assemble() {
    HexMesh m;
    IdMap nodes;
    nodes.build(node_ids_, path_, "node");
    m.vertices.resize(coords_.size());
    for (size_t k = 0; k < coords_.size(); ++k) m.vertices[k] = coords_[nodes.order()[k]];
    std::vector<int64_t> ids(hexes_.size());
    for (size_t i = 0; i < hexes_.size(); ++i) ids[i] = hexes_[i].id;
    IdMap elements;
    elements.build(ids, path_, "element");
    m.hexes.resize(hexes_.size());
    m.region.resize(hexes_.size());
    bool all_regions = !hexes_.empty();
    for (size_t k = 0; k < hexes_.size(); ++k) {
      const RawHex& h = hexes_[elements.order()[k]];
      for (int c = 0; c < 8; ++c) {
        int64_t v = nodes.index(h.nodes[c]);
        if (v < 0)
          throw Error(ErrorKind::Garbage, path_ + ": element " + std::to_string(h.id) + " uses node " +
                                              std::to_string(h.nodes[c]) + ", which does not exist", path_, {h.id});
        m.hexes[k][c] = uint32_t(v);
      }
      if (h.region < 0) all_regions = false;
      else m.region[k] = int32_t(h.region);
    }
    if (!all_regions) m.region.clear();
    if (!level_of_.empty()) {
      m.level.assign(hexes_.size(), -1);
      for (const auto& [element, level] : level_of_) {
        int64_t k = elements.index(element);
        if (k < 0) continue;  // a set may name non-hex elements
        if (m.level[size_t(k)] != -1 && m.level[size_t(k)] != level)
          throw Error(ErrorKind::Garbage, path_ + ": element " + std::to_string(element) + " is in two LEVEL sets", path_, {element});
        m.level[size_t(k)] = level;
      }
      if (std::find(m.level.begin(), m.level.end(), -1) != m.level.end()) m.level.clear();
    }
    return m;
  }

  struct RawHex {
    int64_t id;
    std::array<int64_t, 8> nodes;
    int64_t region;
  };

  const std::string& path_;
  std::string_view data_;
  int64_t line_no_ = 0;
  Mode mode_ = Mode::Skip;
  int64_t current_region_ = -1;
  int32_t current_level_ = 0;
  bool generate_ = false;
  std::string other_type_;
  std::vector<std::string> pending_;
  std::vector<int64_t> node_ids_;
  std::vector<Vec3> coords_;
  std::vector<RawHex> hexes_;
  std::vector<std::pair<int64_t, int32_t>> level_of_;
};

}  // namespace

HexMesh read_inp(const std::string& path, std::string_view data) { return InpReader(path, data).read(); }

// ---- MEDIT ----

void write_medit(OutBuffer& out, const HexMesh& m) {
  out.put("MeshVersionFormatted 2\nDimension 3\nVertices\n");
  out.put_int(int64_t(m.vertices.size()));
  out.put('\n');
  for (const Vec3& p : m.vertices) {
    for (int k = 0; k < 3; ++k) {
      out.put_double(p[k]);
      out.put(' ');
    }
    out.put("0\n");
  }
  out.put("Hexahedra\n");
  out.put_int(int64_t(m.hexes.size()));
  out.put('\n');
  for (size_t h = 0; h < m.hexes.size(); ++h) {
    for (uint32_t v : m.hexes[h]) {
      out.put_int(int64_t(v) + 1);
      out.put(' ');
    }
    out.put_int(m.region.empty() ? 0 : m.region[h]);  // MEDIT always has a ref: unknown regions read back as 0
    out.put('\n');
  }
  out.put("End\n");
}

namespace {

// Sections of lower dimension (skipped) and the number of integers/reals per entry.
int medit_skip_width(std::string_view key) {
  static constexpr std::pair<const char*, int> kSections[] = {
      {"Edges", 3}, {"Triangles", 4}, {"Quadrilaterals", 5}, {"Corners", 1}, {"Ridges", 1},
      {"RequiredVertices", 1}, {"RequiredEdges", 1}, {"RequiredTriangles", 1}, {"RequiredQuadrilaterals", 1},
      {"Normals", 3}, {"Tangents", 3}, {"NormalAtVertices", 2}, {"TangentAtVertices", 2}, {"TangentAtEdges", 3},
      {"NormalAtTriangleVertices", 3}, {"NormalAtQuadrilateralVertices", 3}, {"EdgesP2", 4}, {"TrianglesP2", 7},
      {"QuadrilateralsQ2", 10}};
  for (const auto& [name, width] : kSections)
    if (key == name) return width;
  return 0;
}

bool medit_is_other_3d(std::string_view key) {
  for (const char* name : {"Tetrahedra", "Prisms", "Pyramids", "TetrahedraP2", "HexahedraQ2", "Polyhedra"})
    if (key == name) return true;
  return false;
}

}  // namespace

HexMesh read_medit(const std::string& path, std::string_view data) {
  Cursor in(path, data);
  in.set_comment_char('#');
  in.expect("MeshVersionFormatted");
  in.integer("mesh version", 1, 4);
  HexMesh m;
  bool have_hexes = false;
  while (!in.at_end()) {
    std::string_view key = in.token("keyword");
    if (key == "End") break;
    if (key == "Dimension") {
      if (in.integer("dimension") != 3) in.fail(ErrorKind::UnsupportedFormat, "only 3D MEDIT meshes are supported");
    } else if (key == "Vertices") {
      if (!m.vertices.empty()) in.fail(ErrorKind::Garbage, "a second Vertices section");
      int64_t n = in.integer("vertex count", 0, UINT32_MAX);
      in.check_count(n, 8, "vertices");
      m.vertices.resize(size_t(n));
      for (int64_t i = 0; i < n; ++i) {
        for (int k = 0; k < 3; ++k) m.vertices[size_t(i)][k] = in.real("coordinate of vertex", i + 1);
        in.integer("vertex ref");
      }
    } else if (key == "Hexahedra" || key == "Hexaedra") {
      if (have_hexes) in.fail(ErrorKind::Garbage, "a second Hexahedra section");
      have_hexes = true;
      int64_t n = in.integer("hex count", 0, UINT32_MAX);
      in.check_count(n, 18, "hexahedra");
      m.hexes.resize(size_t(n));
      m.region.resize(size_t(n));
      for (int64_t h = 0; h < n; ++h) {
        for (int k = 0; k < 8; ++k) {
          int64_t v = in.integer("hex vertex");
          if (v < 1 || v > int64_t(m.vertices.size()))
            in.fail(ErrorKind::Garbage, "hex " + std::to_string(h + 1) + ": vertex " + std::to_string(v) +
                                            " out of range 1.." + std::to_string(m.vertices.size()), {h + 1});
          m.hexes[size_t(h)][k] = uint32_t(v - 1);
        }
        m.region[size_t(h)] = int32_t(in.integer("hex ref", INT32_MIN, INT32_MAX));
      }
    } else if (medit_is_other_3d(key)) {
      in.fail(ErrorKind::Garbage, "element 1 of " + std::string(key) + " is not a hexahedron; only Hexahedra are accepted", {1});
    } else if (int width = medit_skip_width(key)) {
      int64_t n = in.integer("entry count", 0);
      in.check_count(n, 2 * size_t(width), "entries");
      for (int64_t i = 0; i < n * width; ++i) in.token("entry");
    } else {
      in.set_pos(in.pos() - key.size());
      in.fail(ErrorKind::UnsupportedFormat, "unknown MEDIT keyword " + quote_token(key));
    }
  }
  return m;
}

}  // namespace hexref::detail
