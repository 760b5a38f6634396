#include <CGAL/Cartesian_converter.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "scaffold/sample_delaunay.h"

namespace hexref::scaffold {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<uint32_t, K>;
using Tds = CGAL::Triangulation_data_structure_3<Vb>;
using Delaunay = CGAL::Delaunay_triangulation_3<K, Tds>;
using ExactK = CGAL::Simple_cartesian<CGAL::Exact_rational>;

// The circumcentre of a finite Delaunay cell. Epick's rounded construction divides by the double determinant of
// the cell's edge vectors, which rounds to 0 for a sliver whose exact orientation is not 0 (CGAL asserts, in
// builds without NDEBUG such as the ASan tree; with NDEBUG the division gave inf/NaN sites). Such flat cells, and
// any rounded result that is not finite, are constructed exactly (rationals) and rounded once.
K::Point_3 circumcentre(const K::Point_3& p, const K::Point_3& q, const K::Point_3& r, const K::Point_3& s) {
  const K::Vector_3 a = q - p, b = r - p, c = s - p;
  const double det = CGAL::determinant(a, b, c);
  const double scale = std::sqrt(a.squared_length() * b.squared_length() * c.squared_length());
  if (std::abs(det) > 1e-10 * scale) {  // far from flat: the rounded determinant is not 0
    const K::Point_3 centre = CGAL::circumcenter(p, q, r, s);
    if (std::isfinite(centre.x()) && std::isfinite(centre.y()) && std::isfinite(centre.z())) return centre;
  }
  const CGAL::Cartesian_converter<K, ExactK> to_exact;
  const ExactK::Point_3 e = CGAL::circumcenter(to_exact(p), to_exact(q), to_exact(r), to_exact(s));
  return K::Point_3(CGAL::to_double(e.x()), CGAL::to_double(e.y()), CGAL::to_double(e.z()));
}
}  // namespace

SampleDelaunay delaunay_of_samples(const std::vector<Vec3>& samples) {
  std::vector<std::pair<K::Point_3, uint32_t>> points;
  points.reserve(samples.size());
  for (uint32_t i = 0; i < samples.size(); ++i)
    points.emplace_back(K::Point_3(samples[i].x, samples[i].y, samples[i].z), i);
  const Delaunay dt(points.begin(), points.end());
  SampleDelaunay out;
  if (dt.dimension() < 3) return out;  // the caller reports it (no hexref::Error here: this library links first)
  out.neighbours.resize(samples.size());
  out.duplicate_samples = static_cast<int64_t>(samples.size() - dt.number_of_vertices());
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    const uint32_t a = e->first->vertex(e->second)->info(), b = e->first->vertex(e->third)->info();
    out.neighbours[a].push_back(b);
    out.neighbours[b].push_back(a);
  }
  for (auto& list : out.neighbours) std::sort(list.begin(), list.end());
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c) {
    DelaunayTet t;
    for (int i = 0; i < 4; ++i) t.samples[i] = c->vertex(i)->info();
    const K::Point_3 centre = circumcentre(c->vertex(0)->point(), c->vertex(1)->point(), c->vertex(2)->point(),
                                           c->vertex(3)->point());
    t.circumcentre = {centre.x(), centre.y(), centre.z()};
    t.radius2 = CGAL::to_double(CGAL::squared_distance(centre, c->vertex(0)->point()));
    out.tets.push_back(t);
  }
  for (auto f = dt.finite_facets_begin(); f != dt.finite_facets_end(); ++f) {
    const auto cell = f->first;
    const auto mirror = dt.mirror_facet(*f);
    if (dt.is_infinite(cell) || dt.is_infinite(mirror.first)) continue;
    if (dt.side_of_sphere(cell, mirror.first->vertex(mirror.second)->point()) == CGAL::ON_BOUNDARY)
      ++out.cospherical_facets;
  }
  return out;
}

}  // namespace hexref::scaffold
