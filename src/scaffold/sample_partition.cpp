#include "scaffold/sample_partition.h"

#include <algorithm>
#include <map>
#include <string>

#include "core/error.h"
#include "exact/rational_geometry.h"
#include "scaffold/sample_grid.h"

namespace hexref::scaffold {

namespace {

struct SurfaceTriangle {
  int object;
  uint32_t triangle;
};

std::vector<SurfaceTriangle> all_triangles(const std::vector<SurfaceObject>& objects) {
  std::vector<SurfaceTriangle> out;
  for (size_t k = 0; k < objects.size(); ++k)
    for (uint32_t t = 0; t < objects[k].mesh.triangles.size(); ++t) out.push_back({static_cast<int>(k), t});
  return out;
}

// The closed Voronoi cell of sample q meets the triangle (exact).
bool cell_meets_triangle(const Samples& s, const SampleDelaunay& d, uint32_t q, const std::array<Vec3, 3>& tri) {
  std::vector<QPoint> polygon = {to_q(tri[0]), to_q(tri[1]), to_q(tri[2])};
  const QPoint site = to_q(s.points[q]);
  for (uint32_t r : d.neighbours[q]) {
    polygon = clip_polygon(polygon, bisector(site, to_q(s.points[r])));
    if (polygon.empty()) return false;
  }
  return true;
}

void add_unique(Samples& s, std::map<std::array<double, 3>, uint32_t>& seen, const Vec3& p, int object) {
  if (seen.emplace(std::array<double, 3>{p.x, p.y, p.z}, static_cast<uint32_t>(s.points.size())).second) {
    s.points.push_back(p);
    s.object.push_back(object);
  }
}

}  // namespace

Samples surface_vertex_samples(const std::vector<SurfaceObject>& objects) {
  Samples s;
  std::map<std::array<double, 3>, uint32_t> seen;
  for (size_t k = 0; k < objects.size(); ++k)
    for (const Vec3& v : objects[k].mesh.vertices) add_unique(s, seen, v, static_cast<int>(k));
  return s;
}

namespace {

struct Failure {
  size_t triangle;  // index into all_triangles
  uint32_t sample;  // the foreign sample whose cell meets it
};

std::vector<Failure> failing_triangles(const std::vector<SurfaceObject>& objects, const std::vector<SurfaceTriangle>& triangles,
                                       const Samples& samples, const SampleDelaunay& delaunay, const Box3& box,
                                       int64_t* exact_tests) {
  Box3 bounds = box;
  for (const Vec3& p : samples.points)
    for (int a = 0; a < 3; ++a) bounds.lo[a] = std::min(bounds.lo[a], p[a]), bounds.hi[a] = std::max(bounds.hi[a], p[a]);
  const PointGrid grid(samples.points, bounds);
  std::vector<Failure> out;
  for (size_t i = 0; i < triangles.size(); ++i) {
    const SurfaceTriangle& ref = triangles[i];
    const auto& mesh = objects[ref.object].mesh;
    const Tri& t = mesh.triangles[ref.triangle];
    const std::array<Vec3, 3> tri = {mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]};
    const Vec3 c = (1.0 / 3) * (tri[0] + tri[1] + tri[2]);
    double radius = 0, longest = 0;
    for (int j = 0; j < 3; ++j) {
      radius = std::max(radius, norm(tri[j] - c));
      longest = std::max(longest, norm(tri[(j + 1) % 3] - tri[j]));
    }
    for (uint32_t q : grid.within(c, radius + longest)) {
      if (samples.object[q] == ref.object) continue;
      if (exact_tests) ++*exact_tests;
      if (cell_meets_triangle(samples, delaunay, q, tri)) {
        out.push_back({i, q});
        break;
      }
    }
  }
  return out;
}

}  // namespace

InvariantReport check_sample_separation(const std::vector<SurfaceObject>& objects, const Samples& samples,
                                        const SampleDelaunay& delaunay, const Box3& box, int64_t* exact_tests) {
  InvariantReport r;
  r.id = "I-SEP-SAMPLES";
  r.description = "every triangle of object k lies in the Voronoi cells of object k's samples (exact)";
  if (delaunay.neighbours.size() != samples.points.size()) {
    r.add_violation(-1, "the triangulation does not belong to these samples");
    return r;
  }
  const std::vector<SurfaceTriangle> triangles = all_triangles(objects);
  r.checked = static_cast<int64_t>(triangles.size());
  for (const Failure& f : failing_triangles(objects, triangles, samples, delaunay, box, exact_tests)) {
    const SurfaceTriangle& ref = triangles[f.triangle];
    r.add_violation(static_cast<int64_t>(f.triangle),
                    "object " + std::to_string(ref.object + 1) + " triangle " + std::to_string(ref.triangle) +
                        " meets the cell of sample " + std::to_string(f.sample) + " of object " +
                        std::to_string(samples.object[f.sample] + 1));
  }
  return r;
}

SamplePartition partition_samples(const std::vector<SurfaceObject>& objects, const Box3& box, int max_rounds) {
  SamplePartition p;
  p.samples = surface_vertex_samples(objects);
  std::map<std::array<double, 3>, uint32_t> seen;
  for (uint32_t i = 0; i < p.samples.points.size(); ++i) {
    const Vec3& v = p.samples.points[i];
    seen.emplace(std::array<double, 3>{v.x, v.y, v.z}, i);
  }
  const std::vector<SurfaceTriangle> triangles = all_triangles(objects);
  std::vector<int> level(triangles.size(), 0);
  for (int round = 0;; ++round) {
    p.delaunay = delaunay_of_samples(p.samples.points);
    if (p.delaunay.neighbours.size() != p.samples.points.size())
      throw Error(ErrorKind::ScaffoldFailed, "sample Delaunay (S11): the samples do not span three dimensions");
    p.separation = check_sample_separation(objects, p.samples, p.delaunay, box, &p.exact_cell_tests);
    if (p.separation.ok()) return p;
    if (round == max_rounds)
      throw Error(ErrorKind::ScaffoldFailed,
                  "sample separation (S10) still fails for " + std::to_string(p.separation.violations) +
                      " triangles after " + std::to_string(max_rounds) + " refinement rounds; first: " +
                      p.separation.examples.front().detail);
    // A failing triangle's sampling level rises by one: it gets the points of the barycentric grid with
    // 2^level steps per edge (level 1: the edge midpoints and, from level 2 on, interior points).
    const size_t before = p.samples.points.size();
    for (const Failure& f : failing_triangles(objects, triangles, p.samples, p.delaunay, box, nullptr)) {
      const auto& mesh = objects[triangles[f.triangle].object].mesh;
      const Tri& t = mesh.triangles[triangles[f.triangle].triangle];
      const Vec3 a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
      const int k = triangles[f.triangle].object;
      const int n = 1 << std::min(++level[f.triangle], 8);
      for (int i = 0; i <= n; ++i)
        for (int j = 0; i + j <= n; ++j)
          add_unique(p.samples, seen, (static_cast<double>(i) / n) * a + (static_cast<double>(j) / n) * b +
                                          (static_cast<double>(n - i - j) / n) * c, k);
    }
    p.samples_added += static_cast<int64_t>(p.samples.points.size() - before);
    p.refinement_rounds = round + 1;
    if (p.samples.points.size() == before)
      throw Error(ErrorKind::ScaffoldFailed, "sample separation (S10): refinement added no sample");
  }
}

}  // namespace hexref::scaffold
