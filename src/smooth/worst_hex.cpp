#include "smooth/worst_hex.h"

#include <cstring>
#include <map>

#include "quality/jacobian.h"
#include "smooth/pinned_vertices.h"

namespace hexref {

namespace {

const char* holding(const HexMesh& mesh, const Box3& domain, uint32_t v, Pin pin, const InterfaceSet& iface,
                    const std::vector<FeatureTag>& tags) {
  switch (pin) {
    case Pin::Box: {
      const uint8_t on = box_planes(mesh.vertices[v], domain);
      return on == 7 ? "box corner" : (on & (on - 1)) ? "box edge" : "box face";
    }
    case Pin::Hanging: return "hanging";
    case Pin::Master: return "master";
    default: break;
  }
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
  static const char* const kOrder[] = {"box corner", "box edge", "box face", "hanging", "master", "corner", "crease", "interface", "free"};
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
  const std::vector<Pin> pins = pin_reasons(mesh, domain);
  const Hex& h = mesh.hexes[w.hex];
  Vec3 sum{0, 0, 0};
  for (int k = 0; k < 8; ++k) {
    w.vertices[k] = h[k];
    w.held_by[k] = holding(mesh, domain, h[k], pins[h[k]], iface, tags);
    sum = sum + mesh.vertices[h[k]];
  }
  w.centre = (1.0 / 8) * sum;
  if (!mesh.region.empty()) w.region = mesh.region[w.hex];
  if (!mesh.level.empty()) w.level = mesh.level[w.hex];
  return w;
}

}  // namespace hexref
