#include "scaffold/build_scaffold.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "core/error.h"
#include "core/progress.h"
#include "quality/jacobian.h"
#include "exact/ray_parity.h"
#include "invariants/mesh_invariants.h"
#include "scaffold/sample_partition.h"
#include "scaffold/scaffold_checks.h"
#include "scaffold/site_acceptance.h"
#include "scaffold/site_choice.h"

namespace hexref::scaffold {

namespace {

using Key = std::array<double, 3>;
Key key_of(const Vec3& p) { return {p.x, p.y, p.z}; }

bool strictly_inside_box(const Vec3& p, const Box3& b) {
  for (int a = 0; a < 3; ++a)
    if (!(p[a] > b.lo[a] && p[a] < b.hi[a])) return false;
  return true;
}

void reject_nested(const std::vector<SurfaceObject>& objects) {
  for (size_t i = 0; i < objects.size(); ++i)
    for (size_t j = 0; j < objects.size(); ++j)
      if (i != j && exact::side_of_closed_surface(objects[j].mesh, objects[i].mesh.vertices[0]) == Sign::Negative)
        throw Error(ErrorKind::ScaffoldFailed, "object " + std::to_string(i + 1) + " lies inside object " +
                                                   std::to_string(j + 1) +
                                                   ": the Voronoi scaffold separates side-by-side objects only (use --scaffold cuboid)");
}

// Inner maxima of the distance to the samples: Voronoi vertices of the sample diagram whose 4 samples belong to
// one object and which lie inside it (exact parity, evaluated lazily and cached).
class Candidates {
 public:
  Candidates(const std::vector<SurfaceObject>& objects, const SamplePartition& p, const Box3& box)
      : objects_(objects), p_(p), box_(box), inside_(p.delaunay.tets.size(), -1), incident_(p.samples.points.size()),
        by_object_(objects.size()) {
    for (uint32_t t = 0; t < p.delaunay.tets.size(); ++t) {
      const auto& s = p.delaunay.tets[t].samples;
      const int k = p.samples.object[s[0]];
      if (p.samples.object[s[1]] != k || p.samples.object[s[2]] != k || p.samples.object[s[3]] != k) continue;
      by_object_[k].push_back(t);
      for (uint32_t v : s) incident_[v].push_back(t);
    }
    for (auto& list : by_object_)
      std::stable_sort(list.begin(), list.end(), [&](uint32_t a, uint32_t b) { return radius2(a) > radius2(b); });
    std::map<Key, uint32_t> sample_of;
    for (uint32_t i = 0; i < p.samples.points.size(); ++i) sample_of.emplace(key_of(p.samples.points[i]), i);
    for (const auto& o : objects) {
      std::vector<uint32_t> ids;
      for (const Vec3& v : o.mesh.vertices) ids.push_back(sample_of.at(key_of(v)));
      vertex_sample_.push_back(std::move(ids));
    }
  }

  // The largest-radius inner maximum of object k not yet used.
  bool largest(int k, const std::set<Key>& used, Vec3& out) {
    for (uint32_t t : by_object_[k])
      if (usable(t, k, used)) return out = position(t), true;
    return false;
  }

  // The usable inner maximum of any object nearest p (for a cell that needs splitting whatever it holds).
  bool nearest(const Vec3& p, const std::set<Key>& used, Vec3& out) {
    std::vector<std::pair<double, std::pair<int, uint32_t>>> order;
    for (size_t k = 0; k < by_object_.size(); ++k)
      for (uint32_t t : by_object_[k]) order.push_back({norm(position(t) - p), {static_cast<int>(k), t}});
    std::sort(order.begin(), order.end());
    for (const auto& [d, which] : order)
      if (usable(which.second, which.first, used)) return out = position(which.second), out_object_ = which.first, true;
    return false;
  }
  int last_object() const { return out_object_; }

  // The pole nearest a triangle: the largest-radius usable inner maximum on one of its vertices' samples; else
  // the usable inner maximum of the object nearest the triangle's centroid. With `cell`, only maxima strictly
  // inside that cell count (so that the new site really splits it); false when there is none.
  bool near_triangle(int k, uint32_t triangle, const std::set<Key>& used, Vec3& out, const SiteCell* cell = nullptr) {
    const Tri& tri = objects_[k].mesh.triangles[triangle];
    auto in_cell = [&](uint32_t t) {
      if (!cell) return true;
      const Vec3 p = position(t);
      for (int a = 0; a < 3; ++a)
        if (p[a] < cell->bounds.lo[a] || p[a] > cell->bounds.hi[a]) return false;
      return strictly_inside(*cell, to_q(p));
    };
    int64_t best = -1;
    for (uint32_t v : tri)
      for (uint32_t t : incident_[vertex_sample_[k][v]])
        if ((best < 0 || radius2(t) > radius2(static_cast<uint32_t>(best))) && usable(t, k, used) && in_cell(t)) best = t;
    if (best >= 0) return out = position(static_cast<uint32_t>(best)), true;
    const auto& m = objects_[k].mesh;
    const Vec3 c = (1.0 / 3) * (m.vertices[tri[0]] + m.vertices[tri[1]] + m.vertices[tri[2]]);
    std::vector<std::pair<double, uint32_t>> order;
    for (uint32_t t : by_object_[k]) order.push_back({norm(position(t) - c), t});
    std::sort(order.begin(), order.end());
    for (const auto& [d, t] : order)
      if (usable(t, k, used) && in_cell(t)) return out = position(t), true;
    return false;
  }

 private:
  const std::vector<SurfaceObject>& objects_;
  const SamplePartition& p_;
  Box3 box_;
  std::vector<int8_t> inside_;
  std::vector<std::vector<uint32_t>> incident_, by_object_, vertex_sample_;
  int out_object_ = 0;

  double radius2(uint32_t t) const { return p_.delaunay.tets[t].radius2; }
  Vec3 position(uint32_t t) const { return p_.delaunay.tets[t].circumcentre; }
  bool usable(uint32_t t, int k, const std::set<Key>& used) {
    if (used.count(key_of(position(t)))) return false;
    if (inside_[t] < 0)
      inside_[t] = strictly_inside_box(position(t), box_) &&
                   exact::side_of_closed_surface(objects_[k].mesh, position(t)) == Sign::Negative;
    return inside_[t] == 1;
  }
};

// Every surface vertex with its squared distance to the nearest site (double; guides the split choice only).
std::vector<std::pair<Vec3, double>> nearest_site_distances(const std::vector<SurfaceObject>& objects,
                                                            const std::vector<Site>& sites) {
  std::vector<std::pair<Vec3, double>> out;
  for (const auto& o : objects)
    for (const Vec3& v : o.mesh.vertices) {
      double best = HUGE_VAL;
      for (const Site& s : sites) best = std::min(best, dot(v - s.position, v - s.position));
      out.push_back({v, best});
    }
  return out;
}

// A deterministic offset in [-1, 1] (splitmix64 of the site, attempt and axis).
double jitter(uint64_t site, uint64_t attempt, uint64_t axis) {
  uint64_t z = site * 0x9E3779B97F4A7C15ull + attempt * 0xBF58476D1CE4E5B9ull + axis * 0x94D049BB133111EBull + 1;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) / static_cast<double>(1ull << 52) - 1.0;
}

// Moves every site (or those marked in `only`) by 1e-7 * L * 2^scale along splitmix64 offsets (seeded by `seed`), keeping a site in place if the
// move would change its region (its object, or outside every object).
void perturb_sites(std::vector<Site>& sites, const std::vector<SurfaceObject>& objects, const Box3& box, int scale,
                   uint64_t seed, const std::vector<bool>* only = nullptr) {
  const double delta = 1e-7 * box.longest_side() * static_cast<double>(1 << scale);
  for (size_t i = 0; i < sites.size(); ++i) {
    if (only && !(*only)[i]) continue;
    Vec3 moved = sites[i].position;
    for (int a = 0; a < 3; ++a) moved[a] += delta * jitter(i, seed, a);
    if (strictly_inside_box(moved, box) && site_region(objects, moved) == (sites[i].exterior ? -1 : sites[i].object))
      sites[i].position = moved;
  }
}

// The diagram of `sites`, perturbing them (in place) while it has degeneracies.
SiteDiagram simple_diagram(std::vector<Site>& sites, const std::vector<SurfaceObject>& objects, const Box3& box,
                           const ScaffoldOptions& options, ScaffoldStats& stats) {
  for (int attempt = 0;; ++attempt) {
    SiteDiagram d = site_diagram(sites, box);
    const int64_t degenerate = count_degeneracies(d);
    if (degenerate == 0) return d;
    stats.degeneracies_seen += degenerate;
    if (attempt == options.max_perturbations)
      throw Error(ErrorKind::ScaffoldFailed, "site diagram (S13/S20): " + std::to_string(degenerate) +
                                                 " degenerate vertices remain after " + std::to_string(attempt) + " perturbations");
    perturb_sites(sites, objects, box, attempt, attempt);
    ++stats.perturbations;
  }
}

// The site loop did not converge: what failed, where, and what the user can do (spec/scaffold.md).
std::string unconverged_sites_message(const std::vector<SurfaceObject>& objects, const std::vector<Site>& sites,
                                      const std::vector<AcceptanceFailure>& failures, int max_sites) {
  const AcceptanceFailure& f = failures.front();
  const SurfaceMesh& m = objects[f.object].mesh;
  const Tri& t = m.triangles[f.triangle];
  const Vec3 at = (1.0 / 3) * (m.vertices[t[0]] + m.vertices[t[1]] + m.vertices[t[2]]);
  const std::string where = "(" + std::to_string(at.x) + ", " + std::to_string(at.y) + ", " + std::to_string(at.z) + ")";
  const int owner = sites[f.cell].object;
  std::string why =
      f.separation
          ? "the cell of a site of object " + std::to_string(owner + 1) + " still holds object " +
                std::to_string(f.object + 1) + "'s triangle " + std::to_string(f.triangle) + " near " + where +
                ": the objects come closer there than the sites can separate"
          : "the cell of a site of object " + std::to_string(f.object + 1) + " is not star-shaped from any centre " +
                "keeping its hexes valid, at triangle " + std::to_string(f.triangle) + " near " + where +
                ": the surface folds there (a thin part, a deep groove) more finely than the sites can follow";
  return "the Voronoi scaffold's site loop (S19) reached " + std::to_string(max_sites) + " sites with " +
         std::to_string(failures.size()) + " cell(s) still failing; first: " + why +
         ". Mesh on the cuboid scaffold (--scaffold cuboid; --scaffold auto falls back to it by itself)";
}

}  // namespace

VoronoiScaffold build_voronoi_scaffold(const std::vector<SurfaceObject>& objects, const Box3& box,
                                       const ScaffoldOptions& options) {
  if (objects.empty()) throw Error(ErrorKind::ScaffoldFailed, "the Voronoi scaffold needs at least one object");
  reject_nested(objects);
  VoronoiScaffold out;
  ScaffoldStats& stats = out.stats;
  const SamplePartition partition = partition_samples(objects, box, options.max_sample_rounds);
  stats.samples = static_cast<int64_t>(partition.samples.points.size());
  stats.samples_added = partition.samples_added;
  stats.sample_rounds = partition.refinement_rounds;
  stats.delaunay_tets = static_cast<int64_t>(partition.delaunay.tets.size());
  stats.cospherical_facets = partition.delaunay.cospherical_facets;
  stats.exact_clips = partition.exact_cell_tests;

  Candidates candidates(objects, partition, box);
  std::set<Key> used;
  for (size_t k = 0; k < objects.size(); ++k) {
    Vec3 p;
    if (!candidates.largest(static_cast<int>(k), used, p))
      throw Error(ErrorKind::ScaffoldFailed, "object " + std::to_string(k + 1) + " has no interior maximum of the sample distance");
    used.insert(key_of(p));
    out.sites.push_back({p, static_cast<int>(k)});
  }
  auto say = [&](const std::string& line) {
    if (options.progress) options.progress(line);
  };
  say("samples " + std::to_string(stats.samples) + " (" + std::to_string(stats.samples_added) + " added), " +
      std::to_string(stats.delaunay_tets) + " Delaunay tetrahedra");
  int rounding_perturbations = 0;
  // The loop ends at acceptance, not at a known count: the fraction is of the site limit (an upper bound).
  Progress progress("voronoi scaffold sites (of the limit)", uint64_t(std::max(options.max_sites, 1)));
  size_t sites_reported = 0;
  for (;;) {
    progress.advance(out.sites.size() - std::min(sites_reported, out.sites.size()));
    sites_reported = std::max(sites_reported, out.sites.size());
    ++stats.iterations;
    out.diagram = simple_diagram(out.sites, objects, box, options, stats);
    const CellContents contents = cell_contents(objects, out.diagram, out.sites);
    stats.exact_clips += contents.exact_clips;
    std::vector<AcceptanceFailure> failures = acceptance(objects, out.sites, contents, {});  // C-SEP'
    std::vector<bool> failing(out.sites.size(), false);
    for (const AcceptanceFailure& f : failures) failing[f.cell] = true;
    // STAR enters the centre choice as half-spaces; a cell where no centre satisfies them and keeps the corners
    // positive is a STAR failure at its first triangle back-facing from the site, or else (the surface is
    // star-shaped from the site but no centre gives valid hexes) a centre failure.
    const auto constraints = star_constraints(objects, out.diagram, out.sites, contents);
    std::vector<int> no_centre_cells, no_centre;
    out.scaffold = radial_scaffold(out.diagram, out.sites, &constraints, &no_centre_cells, true);
    std::vector<Site> split_sites;  // for Conflict and Centre cells (site_choice.h)
    std::vector<std::pair<Vec3, double>> surface;  // computed when a cell needs it
    int troubles[3] = {0, 0, 0};
    for (int c : no_centre_cells) {
      if (failing[c]) continue;
      const QPoint site = to_q(out.sites[c].position);
      if (surface.empty()) surface = nearest_site_distances(objects, out.sites);
      SplitContext context{{}, &surface};
      for (const TriangleRef& r : contents.triangles[c])
        for (uint32_t v : objects[r.object].mesh.triangles[r.triangle]) context.patch.push_back(objects[r.object].mesh.vertices[v]);
      const CellDiagnosis d = diagnose_cell(out.diagram.cells[c].polytope, constraints[c], site, context);
      ++troubles[static_cast<int>(d.trouble)];
      if (d.trouble == CellTrouble::Conflict && d.violated >= 0 && !d.far_end_cut) {
        int own = 0;
        for (const TriangleRef& r : contents.triangles[c])
          if (r.object == out.sites[c].object && own++ == d.violated) failures.push_back({c, r.object, r.triangle, false});
        continue;
      }
      if (d.trouble != CellTrouble::Star) {
        const Vec3 p = to_double(d.split_point);
        const int region = site_region(objects, p);
        if (!(d.split_point == site) && strictly_inside(out.diagram.cells[c], d.split_point)) {
          used.insert(key_of(p));
          split_sites.push_back({p, region >= 0 ? region : out.sites[c].object, region < 0});
        } else {
          no_centre.push_back(c);
        }
        continue;
      }
      // The star kernel is empty, so the site itself sees some own triangle from behind: split there (below).
      bool star_failure = false;
      for (const TriangleRef& r : contents.triangles[c]) {
        if (r.object != out.sites[c].object) continue;
        const SurfaceMesh& m = objects[r.object].mesh;
        const Tri& t = m.triangles[r.triangle];
        if (orient(site, to_q(m.vertices[t[0]]), to_q(m.vertices[t[1]]), to_q(m.vertices[t[2]])) != Sign::Positive) {
          failures.push_back({c, r.object, r.triangle, false});
          star_failure = true;
          break;
        }
      }
      if (!star_failure) no_centre.push_back(c);
    }
    int separation_failures = 0;
    for (const AcceptanceFailure& f : failures) separation_failures += f.separation;
    say("iteration " + std::to_string(stats.iterations) + ": " + std::to_string(out.sites.size()) + " sites, " +
        std::to_string(out.scaffold.hexes.size()) + " hexes; cells failing: " + std::to_string(separation_failures) +
        " separation, " + std::to_string(troubles[0]) + " star (empty star kernel), " + std::to_string(troubles[1]) +
        " conflict (star kernel misses K(C)), " + std::to_string(troubles[2]) + " centre (empty K(C)); " +
        std::to_string(no_centre.size()) + " split at the nearest interior maximum");
    if (failures.empty() && no_centre.empty() && split_sites.empty()) {
      // The scaffold is written in doubles: a corner positive only in rationals (a nearly flat cell vertex) would
      // invert there, so the rounded hexes are checked too (exact orient on the doubles) and the sites perturbed.
      const HexMesh rounded_mesh = to_hex_mesh(out.scaffold);
      const InvariantReport rounded = check_block_corners(rounded_mesh);
      if (rounded.ok()) break;
      std::vector<bool> inverted(out.sites.size(), false);  // the cells owning an inverted hex
      for (size_t h = 0; h < rounded_mesh.hexes.size(); ++h)
        if (!corners_positive_exact(hex_points(rounded_mesh, h))) inverted[out.scaffold.cell[h]] = true;
      if (rounding_perturbations == options.max_perturbations)
        throw Error(ErrorKind::ScaffoldFailed, "radial scaffold (S20): " + std::to_string(rounded.violations) +
                                                   " hex corners invert when rounded to doubles after " +
                                                   std::to_string(rounding_perturbations) + " perturbations" +
                                                   (rounded.examples.empty() ? "" : " (" + rounded.examples[0].detail + ")"));
      say("iteration " + std::to_string(stats.iterations) + ": " + std::to_string(rounded.violations) +
          " corners invert in doubles; perturbing their cells' sites");
      perturb_sites(out.sites, objects, box, rounding_perturbations, 16 + rounding_perturbations, &inverted);
      ++rounding_perturbations;
      ++stats.perturbations;
      continue;
    }
    for (const Site& s : split_sites) {
      out.sites.push_back(s);
      ++stats.centre_splits;
      stats.exterior_sites += s.exterior;
    }
    // Adds p as a lateral-split site of `object`; false when p is a site already.
    auto add_split_site = [&](const Vec3& p, int object) {
      if (!used.insert(key_of(p)).second) return false;
      out.sites.push_back({p, object});
      ++stats.lateral_splits;
      return true;
    };
    for (const AcceptanceFailure& f : failures) {
      Vec3 p;
      const SiteCell& cell = out.diagram.cells[f.cell];
      const QPoint site = to_q(out.sites[f.cell].position);
      const SurfaceMesh& m = objects[f.object].mesh;
      const Tri& t = m.triangles[f.triangle];
      const std::array<Vec3, 3> tri = {m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]};
      QPoint q;
      // C-SEP': a site just under the foreign triangle, within the gap between the objects.
      if (f.separation && separation_split(cell, site, tri, objects, f.object, q) && add_split_site(to_double(q), f.object))
        continue;
      if (candidates.near_triangle(f.object, f.triangle, used, p, &cell) && add_split_site(p, f.object)) continue;
      if (star_split(cell, site, tri, objects, f.object, q) && add_split_site(to_double(q), f.object)) continue;
      if (!candidates.near_triangle(f.object, f.triangle, used, p))
        throw Error(ErrorKind::ScaffoldFailed, "lateral split (S19): object " + std::to_string(f.object + 1) +
                                                   " has no unused interior maximum left for cell " + std::to_string(f.cell));
      add_split_site(p, f.object);  // unused: near_triangle skips sites
    }
    for (int cell : no_centre) {
      Vec3 p;
      if (!candidates.nearest(to_double(vertex_average(out.diagram.cells[cell].polytope.vertices)), used, p))
        throw Error(ErrorKind::ScaffoldFailed, "radial scaffold (S20): cell " + std::to_string(cell) +
                                                   " has no valid centre and no unused interior maximum is left");
      used.insert(key_of(p));
      out.sites.push_back({p, candidates.last_object()});
      ++stats.centre_splits;
    }
    if (static_cast<int>(out.sites.size()) > options.max_sites) {
      if (failures.empty())
        throw Error(ErrorKind::ScaffoldFailed, "site insertion (S19/S20) reached " + std::to_string(options.max_sites) +
                                                   " sites and cell " + std::to_string(no_centre_cells.front()) +
                                                   " still has no centre keeping every hex corner positive");
      throw Error(ErrorKind::ScaffoldFailed, unconverged_sites_message(objects, out.sites, failures, options.max_sites));
    }
  }
  stats.sites_per_object.assign(objects.size(), 0);
  for (const Site& s : out.sites) ++stats.sites_per_object[s.object];
  for (CentreKind k : out.scaffold.centre_kind)
    (k == CentreKind::Site ? stats.centres_site : (k == CentreKind::VertexAverage ? stats.centres_vertex_average : stats.centres_kernel))++;
  out.invariants.push_back(partition.separation);
  out.invariants.push_back(check_site_separation(objects, out.diagram, out.sites));
  out.invariants.push_back(check_star(objects, out.diagram, out.sites, out.scaffold.centres));
  out.invariants.push_back(check_scaffold_hexes(out.scaffold));
  out.invariants.push_back(check_scaffold_conformity(out.scaffold, box));
  out.invariants.push_back(check_scaffold_jacobians(out.scaffold));
  out.invariants.push_back(check_scaffold_volume(out.scaffold, box));
  return out;
}

}  // namespace hexref::scaffold
