#include "smooth/worst_hex.h"

#include <cstring>
#include <map>

#include "quality/jacobian.h"

namespace hexref {

namespace {

const char* holding(const HexMesh& mesh, uint32_t v, const Box3& domain, const InterfaceSet& iface,
                    const std::vector<FeatureTag>& tags, const std::vector<char>& hanging,
                    const std::vector<char>& master) {
  for (int a = 0; a < 3; ++a)
    if (mesh.vertices[v][a] == domain.lo[a] || mesh.vertices[v][a] == domain.hi[a]) return "box";
  if (hanging[v]) return "hanging";
  if (master[v]) return "master";
  if (v < iface.vertex_object.size() && iface.vertex_object[v] >= 0) {
    if (!tags.empty() && tags[v] == FeatureTag::Corner) return "corner";
    if (!tags.empty() && tags[v] == FeatureTag::Edge) return "crease";
    return "interface";
  }
  return "free";
}

}  // namespace

std::string WorstHex::summary() const {
  if (hex < 0) return "no hexes";
  static const char* const kOrder[] = {"box", "hanging", "master", "corner", "crease", "interface", "free"};
  std::string out;
  for (const char* kind : kOrder) {
    int n = 0;
    for (const char* h : held_by) n += h && std::strcmp(h, kind) == 0;
    if (n) out += (out.empty() ? "" : ", ") + std::to_string(n) + " " + kind;
  }
  return out;
}

WorstHex diagnose_worst_hex(const HexMesh& mesh, const Box3& domain, const InterfaceSet& iface,
                            const std::vector<FeatureTag>& tags) {
  WorstHex w;
  const std::vector<double> sj = scaled_jacobians(mesh);
  for (size_t e = 0; e < sj.size(); ++e)  // the first of the smallest: deterministic
    if (w.hex < 0 || sj[e] < w.scaled_jacobian) w.hex = static_cast<int64_t>(e), w.scaled_jacobian = sj[e];
  if (w.hex < 0) return w;
  std::vector<char> hanging(mesh.vertices.size(), 0), master(mesh.vertices.size(), 0);
  for (const HangingNode& h : mesh.hanging) {
    hanging[h.vertex] = 1;
    for (int k = 0; k < h.kind; ++k) master[h.masters[k]] = 1;
  }
  const Hex& h = mesh.hexes[w.hex];
  Vec3 sum{0, 0, 0};
  for (int k = 0; k < 8; ++k) {
    w.vertices[k] = h[k];
    w.held_by[k] = holding(mesh, h[k], domain, iface, tags, hanging, master);
    sum = sum + mesh.vertices[h[k]];
  }
  w.centre = (1.0 / 8) * sum;
  if (!mesh.region.empty()) w.region = mesh.region[w.hex];
  if (!mesh.level.empty()) w.level = mesh.level[w.hex];
  return w;
}

}  // namespace hexref
