#include "api/boundary.h"

#include <cmath>
#include <limits>
#include <new>

#include "core/error.h"

namespace hexref::api_detail {

namespace {

[[noreturn]] void garbage(const std::string& what) { throw Error(ErrorKind::Garbage, what); }

uint32_t index_of(std::int64_t v, const char* what, size_t element) {
  if (v < 0 || v >= std::int64_t{std::numeric_limits<uint32_t>::max()})
    garbage(std::string(what) + " " + std::to_string(element) + ": vertex index " + std::to_string(v) + " is out of range");
  return static_cast<uint32_t>(v);
}

Vec3 point_of(const api::Point& p, size_t element) {
  if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    throw Error(ErrorKind::NonFinite, "point " + std::to_string(element) + " has a non-finite coordinate", {},
                {static_cast<int64_t>(element)});
  return {p[0], p[1], p[2]};
}

}  // namespace

HexMesh to_internal(const api::HexMesh& mesh) {
  HexMesh m;
  m.vertices.reserve(mesh.points.size());
  for (size_t i = 0; i < mesh.points.size(); ++i) m.vertices.push_back(point_of(mesh.points[i], i));
  m.hexes.reserve(mesh.hexes.size());
  for (size_t h = 0; h < mesh.hexes.size(); ++h) {
    Hex hex;
    for (int k = 0; k < 8; ++k) hex[k] = index_of(mesh.hexes[h][k], "hex", h);
    m.hexes.push_back(hex);
  }
  if (!mesh.regions.empty() && mesh.regions.size() != mesh.hexes.size())
    garbage(std::to_string(mesh.regions.size()) + " regions for " + std::to_string(mesh.hexes.size()) + " hexes");
  m.region = mesh.regions;
  for (size_t i = 0; i < mesh.hanging.size(); ++i) {
    const api::HangingNode& h = mesh.hanging[i];
    if (h.kind != 2 && h.kind != 4) garbage("hanging node " + std::to_string(i) + ": kind must be 2 or 4");
    HangingNode n;
    n.vertex = index_of(h.vertex, "hanging node", i);
    n.kind = static_cast<uint8_t>(h.kind);
    for (int k = 0; k < h.kind; ++k) n.masters[k] = index_of(h.masters[k], "hanging node", i);
    m.hanging.push_back(n);
  }
  return m;
}

api::HexMesh to_public(const hexref::HexMesh& mesh) {
  api::HexMesh m;
  m.points.reserve(mesh.vertices.size());
  for (const Vec3& v : mesh.vertices) m.points.push_back({v.x, v.y, v.z});
  m.hexes.reserve(mesh.hexes.size());
  for (const Hex& h : mesh.hexes) m.hexes.push_back({h[0], h[1], h[2], h[3], h[4], h[5], h[6], h[7]});
  m.regions = mesh.region;
  for (const HangingNode& n : mesh.hanging)
    m.hanging.push_back({n.vertex, n.kind, {n.masters[0], n.masters[1], n.masters[2], n.masters[3]}});
  return m;
}

SurfaceMesh to_internal(const api::Surface& surface) {
  SurfaceMesh s;
  s.vertices.reserve(surface.points.size());
  for (size_t i = 0; i < surface.points.size(); ++i) s.vertices.push_back(point_of(surface.points[i], i));
  s.triangles.reserve(surface.triangles.size());
  for (size_t t = 0; t < surface.triangles.size(); ++t) {
    Tri tri;
    for (int k = 0; k < 3; ++k) {
      tri[k] = index_of(surface.triangles[t][k], "triangle", t);
      if (tri[k] >= s.vertices.size()) garbage("triangle " + std::to_string(t) + " names vertex " + std::to_string(tri[k]) +
                                               " of " + std::to_string(s.vertices.size()));
    }
    s.triangles.push_back(tri);
  }
  return s;
}

Box3 box_of(const std::array<api::Point, 2>& lo_hi) {
  return {{lo_hi[0][0], lo_hi[0][1], lo_hi[0][2]}, {lo_hi[1][0], lo_hi[1][1], lo_hi[1][2]}};
}

api::Surface to_public(const SurfaceMesh& surface, const std::string& name) {
  api::Surface s;
  s.name = name;
  for (const Vec3& v : surface.vertices) s.points.push_back({v.x, v.y, v.z});
  for (const Tri& t : surface.triangles) s.triangles.push_back({t[0], t[1], t[2]});
  return s;
}

std::vector<std::pair<std::string, SurfaceMesh>> named_surfaces(const std::vector<api::Surface>& surfaces) {
  std::vector<std::pair<std::string, SurfaceMesh>> out;
  for (size_t i = 0; i < surfaces.size(); ++i)
    out.emplace_back(surfaces[i].name.empty() ? "surface " + std::to_string(i + 1) : surfaces[i].name,
                     to_internal(surfaces[i]));
  return out;
}

void rethrow_public() {
  try {
    throw;
  } catch (const api::Error&) {
    throw;
  } catch (const Error& e) {
    throw api::Error(error_kind_name(e.kind()), e.what(), e.exit_code());
  } catch (const std::bad_alloc&) {
    throw api::Error(error_kind_name(ErrorKind::ResourceLimit), "out of memory", 3);
  } catch (const std::exception& e) {
    throw api::Error("internal", e.what(), 1);
  }
}

}  // namespace hexref::api_detail

namespace hexref::api {

Error::Error(std::string kind, const std::string& message, int exit_code)
    : std::runtime_error(message), kind_(std::move(kind)), exit_code_(exit_code) {}

Error::~Error() = default;

const char* version() { return HEXREF_VERSION; }

}  // namespace hexref::api
