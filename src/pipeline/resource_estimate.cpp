#include "pipeline/resource_estimate.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace hexref {

namespace {

// Calibration (spec/resources.md): the adaptive tree has 2.5-2.9 leaves per crossed cell in the measured runs;
// a leaf gives 8 hexes and a boundary leaf 8 more (16.0 measured); peak memory is 285-312 bytes per hex and
// about 550 per input triangle above a base of about 6 MiB. The constants round these up.
constexpr double kLeavesPerBoundary = 3.0;
constexpr double kHexesPerLeaf = 8.0;
constexpr double kExtraHexesPerBoundaryLeaf = 8.0;
constexpr double kBytesPerHex = 330.0;
constexpr double kBytesPerTriangle = 700.0;
constexpr double kBaseBytes = 8.0 * (1 << 20);

double crossed_cells(const SurfaceMesh& s, const Vec3& cell) {
  double sum = 0;
  for (const Tri& t : s.triangles) {
    const Vec3 a = s.vertices[t[0]], b = s.vertices[t[1]], c = s.vertices[t[2]];
    const Vec3 u = b - a, v = c - a;
    // |u x v| / 2 * |n_x| = |(u x v)_x| / 2, per axis.
    const double nx = u.y * v.z - u.z * v.y, ny = u.z * v.x - u.x * v.z, nz = u.x * v.y - u.y * v.x;
    sum += 0.5 * (std::fabs(nx) / (cell.y * cell.z) + std::fabs(ny) / (cell.x * cell.z) + std::fabs(nz) / (cell.x * cell.y));
  }
  return sum;
}

uint64_t read_number_file(const char* path) {
  std::ifstream in(path);
  std::string s;
  if (!(in >> s) || s == "max") return 0;
  try {
    return std::stoull(s);
  } catch (...) {
    return 0;
  }
}

}  // namespace

ResourceEstimate estimate_resources(const std::vector<const SurfaceMesh*>& surfaces, const Box3& domain, int levels,
                                    SplitMode split) {
  ResourceEstimate e;
  e.levels = levels;
  const double per_axis = std::ldexp(1.0, levels - 1);  // leaves per axis of the uniform tree
  const Vec3 size = domain.size();
  const Vec3 cell{size.x / per_axis, size.y / per_axis, size.z / per_axis};
  double triangles = 0;
  for (const SurfaceMesh* s : surfaces) {
    e.boundary_leaves += crossed_cells(*s, cell);
    triangles += static_cast<double>(s->triangles.size());
  }
  const double uniform = per_axis * per_axis * per_axis;
  const double leaves =
      split == SplitMode::Uniform ? uniform : std::min(uniform, kLeavesPerBoundary * e.boundary_leaves + 8);
  return estimate_from_tree(levels, leaves, e.boundary_leaves, triangles);
}

ResourceEstimate estimate_from_tree(int levels, double leaves, double boundary_leaves, double triangles, int deeper) {
  ResourceEstimate e;
  const double growth = std::ldexp(1.0, 2 * deeper);
  e.levels = levels + deeper;
  e.boundary_leaves = growth * boundary_leaves;
  e.leaves = growth * leaves;
  e.hexes = kHexesPerLeaf * e.leaves + kExtraHexesPerBoundaryLeaf * std::min(e.boundary_leaves, e.leaves);
  e.bytes = kBaseBytes + kBytesPerHex * e.hexes + kBytesPerTriangle * triangles;
  return e;
}

ResourceEstimate estimate_tet2hex_resources(const Box3& domain, double max_volume) {
  const Vec3 size = domain.size();
  const double tets = 3.5 * size.x * size.y * size.z / max_volume;
  ResourceEstimate e;
  e.leaves = tets;
  e.hexes = 4 * tets;
  e.bytes = 16.0 * (1 << 20) + 600.0 * tets;
  return e;
}

uint64_t physical_memory_bytes() {
  uint64_t total = 0;
  std::ifstream in("/proc/meminfo");
  std::string key;
  uint64_t kib = 0;
  std::string unit;
  while (in >> key >> kib >> unit)
    if (key == "MemTotal:") {
      total = kib * 1024;
      break;
    }
  const uint64_t cgroup = read_number_file("/sys/fs/cgroup/memory.max");
  if (cgroup > 0 && (total == 0 || cgroup < total)) total = cgroup;
  return total;
}

uint64_t default_memory_limit() {
  const uint64_t total = physical_memory_bytes();
  return total ? total / 2 : uint64_t(8) << 30;
}

std::string format_bytes(double bytes) {
  const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int u = 0;
  while (bytes >= 1024 && u < 6) {
    bytes /= 1024;
    ++u;
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, u == 0 ? "%.0f %s" : "%.3g %s", bytes, units[u]);
  return buf;
}

void check_memory_estimate(const ResourceEstimate& e, uint64_t limit) {
  if (limit == 0 || e.bytes <= static_cast<double>(limit)) return;
  char hexes[32];
  std::snprintf(hexes, sizeof hexes, "%.3g", e.hexes);
  throw Error(ErrorKind::ResourceLimit,
              "refused before meshing: " + (e.levels > 0 ? std::to_string(e.levels) + " levels need" : std::string("the run needs")) + " an estimated " +
                  format_bytes(e.bytes) + " (about " + hexes + " hexes), over the memory limit of " +
                  format_bytes(static_cast<double>(limit)) +
                  " (--max-memory); use fewer --levels or a larger --tolerance, or raise --max-memory");
}

}  // namespace hexref
