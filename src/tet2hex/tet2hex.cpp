#include "tet2hex/tet2hex.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>
#include <tetgen.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstring>
#include <unordered_map>

#include "core/error.h"
#include "core/parallel.h"
#include "exact/predicates.h"
#include "octree/surface_index.h"
#include "quality/move_gate.h"
#include "tet2hex/tetgen_exit.h"

namespace hexref {

double regular_tet_volume(double t) { return t * t * t / (6 * std::sqrt(2.0)); }

std::vector<Vec3> region_points(const std::vector<SurfaceObject>& objects, const std::vector<int>& nesting_depth,
                                const Box3& domain) {
  const SurfaceIndex index(objects, nesting_depth, domain, 8);
  std::vector<Vec3> points;
  // Exterior: near a domain corner, walking inward along the diagonal until no object holds the point.
  bool found = false;
  for (double t : {1e-3, 1e-2, 0.05, 0.2, 0.5}) {
    for (int corner = 0; corner < 8 && !found; ++corner) {
      Vec3 p;
      for (int i = 0; i < 3; ++i) {
        const double f = (corner >> i) & 1 ? 1 - t : t;
        p[i] = domain.lo[i] + f * (domain.hi[i] - domain.lo[i]);
      }
      if (index.region_of(p) == 0) {
        points.push_back(p);
        found = true;
      }
    }
    if (found) break;
  }
  if (!found) throw Error(ErrorKind::InvariantViolated, "tet2hex: no exterior point found for the TetGen region list");
  // Object k: just inside a triangle, along the inward normal, where the innermost object is k itself.
  for (size_t k = 0; k < objects.size(); ++k) {
    const SurfaceMesh& m = objects[k].mesh;
    found = false;
    for (size_t t = 0; t < m.triangles.size() && !found; ++t) {
      const Vec3 a = m.vertices[m.triangles[t][0]], b = m.vertices[m.triangles[t][1]], c = m.vertices[m.triangles[t][2]];
      const Vec3 n = cross(b - a, c - a);
      const double len = norm(n);
      if (!(len > 0)) continue;
      const Vec3 centre = (1.0 / 3) * (a + b + c);
      for (double h : {1e-2, 1e-4, 1e-6}) {
        const Vec3 p = centre - (h * std::sqrt(len) / len) * n;  // inward: the objects are oriented outward
        if (index.region_of(p) == static_cast<int>(k) + 1) {
          points.push_back(p);
          found = true;
          break;
        }
      }
    }
    if (!found)
      throw Error(ErrorKind::TetgenFailed,
                  "tet2hex: no point found inside object " + std::to_string(k + 1) +
                      " for the TetGen region list (a flat, degenerate or self-intersecting surface, or thinner than "
                      "the probe offsets everywhere)",
                  objects[k].file);
  }
  return points;
}

std::string tetgen_switches(const TetgenOptions& options) {
  std::string s = options.switches;
  if (s.empty()) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "pq%.6g", options.quality);
    s = buf;
    if (options.max_volume > 0) {
      // Fixed notation (TetGen's parser reads digits and '.'), with enough decimals for ~10 significant digits.
      const int decimals = std::clamp(10 - static_cast<int>(std::floor(std::log10(options.max_volume))), 1, 60);
      std::snprintf(buf, sizeof buf, "a%.*f", decimals, options.max_volume);
      s += buf;
    }
  }
  for (char c : std::string("pzAQ"))
    if (s.find(c) == std::string::npos) s += c;
  return s;
}

namespace {

struct PipeHeader {
  uint64_t magic = 0x68657874657467ULL;  // "hextetg"
  uint64_t points = 0, tets = 0, attributes = 0;
};

bool write_all(int fd, const void* data, size_t bytes) {
  const char* p = static_cast<const char*>(data);
  while (bytes > 0) {
    const ssize_t n = ::write(fd, p, bytes);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    bytes -= static_cast<size_t>(n);
  }
  return true;
}

// The child: builds the PLC, runs TetGen, streams the result; never returns.
[[noreturn]] void run_child(int fd, const std::vector<SurfaceObject>& objects, const std::vector<Vec3>& region_pts,
                            const Box3& domain, const std::string& switches) {
  const int devnull = ::open("/dev/null", O_WRONLY);
  if (devnull >= 0) {  // TetGen prints warnings even with Q; hexref's stdout is not its to use
    ::dup2(devnull, 1);
    ::dup2(devnull, 2);
  }
  try {
    tetgenio in, out;
    size_t npoints = 8;
    size_t nfacets = 6;
    for (const auto& o : objects) {
      npoints += o.mesh.vertices.size();
      nfacets += o.mesh.triangles.size();
    }
    in.firstnumber = 0;
    in.numberofpoints = static_cast<int>(npoints);
    in.pointlist = new REAL[npoints * 3];
    for (int c = 0; c < 8; ++c)
      for (int i = 0; i < 3; ++i) in.pointlist[3 * c + i] = (c >> i) & 1 ? domain.hi[i] : domain.lo[i];
    in.numberoffacets = static_cast<int>(nfacets);
    in.facetlist = new tetgenio::facet[nfacets];
    size_t f = 0;
    auto add_facet = [&](std::initializer_list<int> ids) {
      tetgenio::facet& fc = in.facetlist[f++];
      tetgenio::init(&fc);
      fc.numberofpolygons = 1;
      fc.polygonlist = new tetgenio::polygon[1];
      tetgenio::init(&fc.polygonlist[0]);
      fc.polygonlist[0].numberofvertices = static_cast<int>(ids.size());
      fc.polygonlist[0].vertexlist = new int[ids.size()];
      std::copy(ids.begin(), ids.end(), fc.polygonlist[0].vertexlist);
    };
    // Box corner c has coordinate i = hi when bit i of c is set; each face listed as a cycle.
    add_facet({0, 2, 6, 4});
    add_facet({1, 3, 7, 5});
    add_facet({0, 1, 5, 4});
    add_facet({2, 3, 7, 6});
    add_facet({0, 1, 3, 2});
    add_facet({4, 5, 7, 6});
    size_t offset = 8;
    for (const auto& o : objects) {
      for (size_t v = 0; v < o.mesh.vertices.size(); ++v)
        for (int i = 0; i < 3; ++i) in.pointlist[3 * (offset + v) + i] = o.mesh.vertices[v][i];
      for (const Tri& t : o.mesh.triangles)
        add_facet({static_cast<int>(offset + t[0]), static_cast<int>(offset + t[1]), static_cast<int>(offset + t[2])});
      offset += o.mesh.vertices.size();
    }
    in.numberofregions = static_cast<int>(region_pts.size());
    in.regionlist = new REAL[5 * region_pts.size()];
    for (size_t r = 0; r < region_pts.size(); ++r) {
      for (int i = 0; i < 3; ++i) in.regionlist[5 * r + i] = region_pts[r][i];
      in.regionlist[5 * r + 3] = static_cast<REAL>(r + 1);  // attribute = region + 1, so 0 means "unassigned"
      in.regionlist[5 * r + 4] = -1;                         // no per-region volume bound
    }
    std::vector<char> sw(switches.begin(), switches.end());
    sw.push_back(0);
    tetrahedralize(sw.data(), &in, &out);
    PipeHeader h;
    h.points = static_cast<uint64_t>(out.numberofpoints);
    h.tets = static_cast<uint64_t>(out.numberoftetrahedra);
    h.attributes = static_cast<uint64_t>(out.numberoftetrahedronattributes);
    if (out.numberofcorners != 4) _exit(kTetgenExitBase + 2);
    bool ok = write_all(fd, &h, sizeof h) && write_all(fd, out.pointlist, sizeof(REAL) * 3 * h.points) &&
              write_all(fd, out.tetrahedronlist, sizeof(int) * 4 * h.tets);
    if (ok && h.attributes) ok = write_all(fd, out.tetrahedronattributelist, sizeof(REAL) * h.attributes * h.tets);
    ::close(fd);
    _exit(ok ? 0 : 1);
  } catch (int code) {  // TetGen's own terminatetetgen, when the override is not linked in
    _exit(kTetgenExitBase + (code & 63));
  } catch (...) {
    _exit(kTetgenExitBase + 2);
  }
}

std::string describe_tetgen_code(int code) {
  switch (code) {
    case 1: return "out of memory";
    case 2: return "internal error";
    case 3: return "self-intersecting facets";
    case 4: return "a feature smaller than TetGen's tolerance";
    case 5: return "two facets too close";
    case 10: return "invalid input";
    default: return "error code " + std::to_string(code);
  }
}

}  // namespace

TetMesh tetrahedralize_domain(const std::vector<SurfaceObject>& objects, const std::vector<int>& nesting_depth,
                              const Box3& domain, const TetgenOptions& options) {
  (void)tetgen_exit_base();  // links the terminatetetgen override
  const std::vector<Vec3> region_pts = region_points(objects, nesting_depth, domain);
  const std::string switches = tetgen_switches(options);
  int fds[2];
  if (::pipe(fds) != 0) throw Error(ErrorKind::ResourceLimit, "tet2hex: cannot create a pipe for TetGen");
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw Error(ErrorKind::ResourceLimit, "tet2hex: cannot fork the TetGen process");
  }
  if (pid == 0) {
    ::close(fds[0]);
    run_child(fds[1], objects, region_pts, domain, switches);
  }
  ::close(fds[1]);
  std::vector<char> data;
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    data.insert(data.end(), buf, buf + n);
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  const std::string what = "TetGen (switches " + switches + ")";
  if (WIFSIGNALED(status))
    throw Error(ErrorKind::TetgenFailed, what + " died with signal " + std::to_string(WTERMSIG(status)) + " (" +
                                             strsignal(WTERMSIG(status)) + ")");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (code >= kTetgenExitBase) throw Error(ErrorKind::TetgenFailed, what + " failed: " + describe_tetgen_code(code - kTetgenExitBase));
    throw Error(ErrorKind::TetgenFailed, what + " failed with exit status " + std::to_string(code));
  }
  PipeHeader h;
  if (data.size() < sizeof h) throw Error(ErrorKind::TetgenFailed, what + ": no result received");
  std::memcpy(&h, data.data(), sizeof h);
  const size_t expect = sizeof h + sizeof(REAL) * 3 * h.points + sizeof(int) * 4 * h.tets + sizeof(REAL) * h.attributes * h.tets;
  if (h.magic != PipeHeader{}.magic || data.size() != expect)
    throw Error(ErrorKind::TetgenFailed, what + ": truncated result");
  if (h.attributes < 1) throw Error(ErrorKind::InvariantViolated, what + ": no region attributes in the output");
  TetMesh mesh;
  const char* p = data.data() + sizeof h;
  mesh.points.resize(h.points);
  for (size_t i = 0; i < h.points; ++i) {
    double xyz[3];
    std::memcpy(xyz, p + sizeof(REAL) * 3 * i, sizeof xyz);
    mesh.points[i] = {xyz[0], xyz[1], xyz[2]};
  }
  p += sizeof(REAL) * 3 * h.points;
  const char* attr = p + sizeof(int) * 4 * h.tets;
  mesh.tets.resize(h.tets);
  mesh.region.resize(h.tets);
  const int regions = static_cast<int>(objects.size()) + 1;
  for (size_t t = 0; t < h.tets; ++t) {
    int ids[4];
    std::memcpy(ids, p + sizeof(int) * 4 * t, sizeof ids);
    for (int i = 0; i < 4; ++i) {
      if (ids[i] < 0 || static_cast<uint64_t>(ids[i]) >= h.points)
        throw Error(ErrorKind::InvariantViolated, what + ": tet " + std::to_string(t) + " names a missing point");
      mesh.tets[t][i] = static_cast<uint32_t>(ids[i]);
    }
    double a = 0;
    std::memcpy(&a, attr + sizeof(REAL) * h.attributes * t, sizeof a);
    const int r = static_cast<int>(std::lround(a)) - 1;
    if (r < 0 || r >= regions)
      throw Error(ErrorKind::InvariantViolated, what + ": tet " + std::to_string(t) + " is in no region (attribute " +
                                                    std::to_string(a) + ")");
    mesh.region[t] = r;
    auto& v = mesh.tets[t];
    const Sign s = exact::orient3d(mesh.points[v[0]], mesh.points[v[1]], mesh.points[v[2]], mesh.points[v[3]]);
    if (s == Sign::Zero)
      throw Error(ErrorKind::InvariantViolated, what + ": tet " + std::to_string(t) + " is flat", {}, {(int64_t)t});
    if (s == Sign::Negative) std::swap(v[2], v[3]);
  }
  return mesh;
}

namespace {

// The mean of points given in sorted-id order; a coordinate shared by all of them is copied exactly, so a point
// derived from points on a domain plane stays on it (I-CONF compares domain planes exactly).
Vec3 mean_of(std::initializer_list<Vec3> pts) {
  Vec3 sum, out;
  for (const Vec3& p : pts) sum += p;
  for (int i = 0; i < 3; ++i) {
    bool same = true;
    for (const Vec3& p : pts) same &= p[i] == pts.begin()[0][i];
    out[i] = same ? pts.begin()[0][i] : sum[i] / static_cast<double>(pts.size());
  }
  return out;
}

// Each hex is an affine image of the one of the reference tet (valid: det J > 0 inside), up to the rounding of the
// derived points, so it is certified valid unless its tet is nearly flat; the move gate's predicate says so, and
// the first hex it refuses is an invariant violation (never a mesh with a hex inverted inside).
void check_certified(const HexMesh& mesh) {
  std::vector<char> bad(mesh.hexes.size(), 0);
  parallel_for(size_t(0), mesh.hexes.size(), [&](size_t e) { bad[e] = !hex_valid(mesh.vertices, mesh.hexes[e]); });
  const auto it = std::find(bad.begin(), bad.end(), 1);
  if (it == bad.end()) return;
  const size_t e = static_cast<size_t>(it - bad.begin());
  throw Error(ErrorKind::InvariantViolated,
              "tet2hex: hex " + std::to_string(e) + " (of tet " + std::to_string(e / 4) +
                  ") is not certified valid (det J <= 0 somewhere inside)",
              {}, {static_cast<int64_t>(e)});
}

struct FaceKey {
  uint32_t a, b, c;
  bool operator==(const FaceKey& o) const { return a == o.a && b == o.b && c == o.c; }
};
struct FaceKeyHash {
  size_t operator()(const FaceKey& k) const {
    uint64_t h = (uint64_t(k.a) << 32 | k.b) * 0x9E3779B97F4A7C15ULL;
    return static_cast<size_t>(h ^ (uint64_t(k.c) * 0xC2B2AE3D27D4EB4FULL) ^ (h >> 29));
  }
};

}  // namespace

HexMesh tets_to_hexes(const TetMesh& tets) {
  HexMesh out;
  std::vector<uint32_t> vertex_of(tets.points.size(), UINT32_MAX);
  std::unordered_map<uint64_t, uint32_t> edge_points;
  std::unordered_map<FaceKey, uint32_t, FaceKeyHash> face_points;
  edge_points.reserve(tets.tets.size() * 2);
  face_points.reserve(tets.tets.size() * 3);
  auto add = [&](Vec3 p) {
    out.vertices.push_back(p);
    return static_cast<uint32_t>(out.vertices.size() - 1);
  };
  auto corner = [&](uint32_t a) {
    if (vertex_of[a] == UINT32_MAX) vertex_of[a] = add(tets.points[a]);
    return vertex_of[a];
  };
  auto edge = [&](uint32_t a, uint32_t b) {
    if (a > b) std::swap(a, b);
    const auto [it, fresh] = edge_points.try_emplace(uint64_t(a) << 32 | b, 0);
    if (fresh) it->second = add(mean_of({tets.points[a], tets.points[b]}));
    return it->second;
  };
  auto face = [&](uint32_t a, uint32_t b, uint32_t c) {
    uint32_t s[3] = {a, b, c};
    std::sort(s, s + 3);
    const auto [it, fresh] = face_points.try_emplace(FaceKey{s[0], s[1], s[2]}, 0);
    if (fresh) it->second = add(mean_of({tets.points[s[0]], tets.points[s[1]], tets.points[s[2]]}));
    return it->second;
  };
  // Even permutations of (0,1,2,3), one starting at each corner: each keeps the tet's orientation.
  static constexpr int kPerm[4][4] = {{0, 1, 2, 3}, {1, 0, 3, 2}, {2, 3, 0, 1}, {3, 2, 1, 0}};
  out.hexes.reserve(tets.tets.size() * 4);
  out.region.reserve(tets.tets.size() * 4);
  for (size_t t = 0; t < tets.tets.size(); ++t) {
    const auto& v = tets.tets[t];
    uint32_t s[4] = {v[0], v[1], v[2], v[3]};
    std::sort(s, s + 4);
    const uint32_t centre = add(mean_of({tets.points[s[0]], tets.points[s[1]], tets.points[s[2]], tets.points[s[3]]}));
    for (const auto& q : kPerm) {
      const uint32_t v0 = v[q[0]], v1 = v[q[1]], v2 = v[q[2]], v3 = v[q[3]];
      out.hexes.push_back({corner(v0), edge(v0, v1), face(v0, v1, v2), edge(v0, v2), edge(v0, v3), face(v0, v1, v3),
                           centre, face(v0, v2, v3)});
      out.region.push_back(tets.region.empty() ? 0 : tets.region[t]);
    }
  }
  check_certified(out);
  return out;
}

}  // namespace hexref
