#include "support/scene_gen.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "examples/generators.h"
#include "input/domain.h"
#include "input/load_input.h"

namespace hexref::props {

namespace {

double grid(double x) { return std::ldexp(std::nearbyint(std::ldexp(x, 20)), -20); }
Vec3 grid(Vec3 p) { return {grid(p.x), grid(p.y), grid(p.z)}; }

std::string fmt(Vec3 p) {
  std::ostringstream os;
  os.precision(4);
  os << "(" << p.x << ", " << p.y << ", " << p.z << ")";
  return os.str();
}

// Rodrigues rotation of p about the unit axis a by angle t.
Vec3 rotate(Vec3 p, Vec3 a, double t) {
  const double c = std::cos(t), s = std::sin(t);
  return c * p + s * cross(a, p) + (1 - c) * dot(a, p) * a;
}

rc::Gen<double> gen_real(double lo, double hi) {
  return rc::gen::map(rc::gen::inRange(0, 1001), [lo, hi](int i) { return lo + (hi - lo) * i / 1000.0; });
}

}  // namespace

void showValue(const Shape& s, std::ostream& os) {
  os << s.description << " [" << s.mesh.vertices.size() << " vertices, " << s.mesh.triangles.size() << " triangles]";
}
void showValue(const Scene& s, std::ostream& os) {
  os << "scene: levels " << s.levels << " (raised to resolve features: see effective_levels)" << ", split " << (s.split == SplitMode::Adaptive ? "adaptive" : "uniform") << ", "
     << s.shapes.size() << " objects:\n";
  for (const auto& sh : s.shapes) {
    os << "  ";
    showValue(sh, os);
    os << "\n";
  }
}
std::string defect_name(Defect d) {
  switch (d) {
    case Defect::DeleteFace: return "face deleted";
    case Defect::DuplicateFace: return "face duplicated";
    case Defect::FlipFace: return "face flipped (must be repaired)";
    case Defect::PushVertexThrough: return "vertex pushed through the opposite side";
    case Defect::NaNCoordinate: return "NaN coordinate";
    case Defect::Overlap: return "two objects overlapping";
  }
  return "?";
}
void showValue(const BadScene& s, std::ostream& os) {
  os << "defect: " << defect_name(s.defect) << " (" << s.detail << ")\n";
  showValue(s.scene, os);
}

std::vector<ErrorKind> expected_kinds(Defect d) {
  switch (d) {
    case Defect::DeleteFace: return {ErrorKind::OpenSurface};
    case Defect::DuplicateFace: return {ErrorKind::NonManifoldEdge, ErrorKind::SelfIntersection};
    case Defect::FlipFace: return {};
    case Defect::PushVertexThrough: return {ErrorKind::SelfIntersection};
    case Defect::NaNCoordinate: return {ErrorKind::NonFinite};
    case Defect::Overlap: return {ErrorKind::ObjectsIntersect};
  }
  return {};
}

rc::Gen<Shape> gen_shape() {
  return rc::gen::oneOf(
      rc::gen::apply(
          [](double rx, double ry, double rz, int s) {
            Shape sh;
            sh.mesh = examples::ellipsoid({}, {rx, ry, rz}, s);
            sh.feature = std::min({rx, ry, rz});
            std::ostringstream os;
            os << "ellipsoid radii " << fmt({rx, ry, rz}) << " subdiv " << s;
            sh.description = os.str();
            return sh;
          },
          gen_real(0.25, 0.5), gen_real(0.25, 0.5), gen_real(0.25, 0.5), rc::gen::inRange(1, 3)),
      rc::gen::apply(
          [](double R, double f, int nu, int nv) {
            Shape sh;
            sh.mesh = examples::torus({}, R, R * f, nu, nv);
            sh.feature = R * f;
            std::ostringstream os;
            os << "torus R " << R << " r " << R * f << " segments " << nu << "x" << nv;
            sh.description = os.str();
            return sh;
          },
          gen_real(0.35, 0.45), gen_real(0.4, 0.5), rc::gen::inRange(8, 17), rc::gen::inRange(6, 11)),
      rc::gen::apply(
          [](int s, int seed) {
            Shape sh;
            sh.mesh = examples::icosphere({}, 1.0, s);
            sh.feature = 0.3;
            // Radius function: smooth, in [0.3, 0.5] (star-shaped), with phases from the seed. An independent random
            // radius per vertex made spikes and fins thinner than any cell, so the feature bound below was false
            // (a campaign found I-IFACE failing on such a fin at every level).
            uint64_t x = static_cast<uint64_t>(seed) * 0x9E3779B97F4A7C15ULL + 1;
            double phase[3];
            for (double& ph : phase) {
              x ^= x << 13, x ^= x >> 7, x ^= x << 17;
              ph = 6.283185307179586 * static_cast<double>(x % 1000) / 1000.0;
            }
            for (Vec3& p : sh.mesh.vertices)
              p = (0.4 + (std::sin(2 * p.x + phase[0]) + std::sin(2 * p.y + phase[1]) + std::sin(2 * p.z + phase[2])) / 30) * p;
            sh.description = "star-shaped icosphere subdiv " + std::to_string(s) + ", radius seed " + std::to_string(seed);
            return sh;
          },
          rc::gen::inRange(1, 3), rc::gen::inRange(0, 1000000)),
      rc::gen::apply(
          [](double x, double y, double z, int n) {
            Shape sh;
            sh.mesh = examples::box({-x, -y, -z}, {x, y, z}, n);
            sh.feature = std::min({x, y, z});
            sh.description = "box half-sides " + fmt({x, y, z}) + " grid " + std::to_string(n);
            return sh;
          },
          gen_real(0.15, 0.4), gen_real(0.15, 0.4), gen_real(0.15, 0.4), rc::gen::inRange(1, 4)));
}

Shape placed(const Shape& s, double angle, Vec3 axis, Vec3 t) {
  Shape out = s;
  const double n = norm(axis);
  const Vec3 a = n > 0 ? (1 / n) * axis : Vec3{0, 0, 1};
  for (Vec3& p : out.mesh.vertices) p = grid(rotate(p, a, angle) + t);
  out.description += ", rotated " + std::to_string(angle).substr(0, 5) + " about " + fmt(a) + ", at " + fmt(t);
  return out;
}

namespace {
rc::Gen<Shape> gen_placed(Vec3 at) {
  return rc::gen::apply([at](const Shape& s, double angle, double ax, double ay, double az,
                             double dx, double dy, double dz) { return placed(s, angle, {ax, ay, az}, at + Vec3{dx, dy, dz}); },
                        gen_shape(), gen_real(0, 3.14159), gen_real(-1, 1), gen_real(-1, 1), gen_real(0.1, 1),
                        gen_real(-0.02, 0.02), gen_real(-0.02, 0.02), gen_real(-0.02, 0.02));
}
rc::Gen<Scene> with_options(rc::Gen<std::vector<Shape>> shapes) {
  return rc::gen::apply(
      [](std::vector<Shape> s, int levels, bool uniform) {
        Scene sc;
        sc.shapes = std::move(s);
        sc.levels = levels;
        sc.split = uniform ? SplitMode::Uniform : SplitMode::Adaptive;
        return sc;
      },
      shapes, rc::gen::inRange(3, 5), rc::gen::weightedElement<bool>({{4, false}, {1, true}}));
}
}  // namespace

namespace {
rc::Gen<std::vector<Shape>> gen_defect() {
  return rc::gen::oneOf(
      rc::gen::apply(
          [](double R, double f, int nu, int nv, double angle) {
            Shape sh;
            sh.mesh = examples::torus({}, R, R * f, nu, nv);
            sh.feature = R * f;
            std::ostringstream os;
            os << "thin torus R " << R << " r " << R * f << " segments " << nu << "x" << nv;
            sh.description = os.str();
            return std::vector<Shape>{placed(sh, angle, {1, 0.3, 0.2}, {0.011, 0.013, 0.007})};
          },
          gen_real(0.35, 0.45), gen_real(0.12, 0.3), rc::gen::inRange(24, 41), rc::gen::inRange(8, 13),
          gen_real(0, 3.14159)),
      rc::gen::apply(
          [](double r, double gap, int s) {
            std::vector<Shape> two(2);
            for (int side = 0; side < 2; ++side) {
              Shape& sh = two[side];
              sh.mesh = examples::icosphere({}, r, s);
              sh.feature = r;
              sh.description = "sphere r " + std::to_string(r) + " subdiv " + std::to_string(s) + ", gap " + std::to_string(gap);
              const double x = (side ? 1 : -1) * (r + 0.5 * gap);
              two[side] = placed(sh, 0, {0, 0, 1}, {x + 0.011, 0.013, 0.007});
            }
            return two;
          },
          gen_real(0.2, 0.27), gen_real(0.03, 0.15), rc::gen::inRange(2, 4)));
}
}  // namespace

rc::Gen<Scene> gen_defective() {
  return rc::gen::apply(
      [](std::vector<Shape> defect, std::vector<Shape> others, int levels) {
        Scene sc;
        sc.shapes = std::move(defect);
        for (Shape& o : others) sc.shapes.push_back(std::move(o));
        sc.levels = levels;
        return sc;
      },
      gen_defect(),
      rc::gen::mapcat(rc::gen::inRange(1, 3), [](int n) {
        std::vector<rc::Gen<Shape>> parts;
        for (int i = 1; i <= n; ++i) parts.push_back(gen_placed({1.25 * i + 0.011, 0.017 * i, 0.003}));
        return rc::gen::map(rc::gen::tuple(parts[0], n > 1 ? parts[1] : parts[0]), [n](const auto& t) {
          std::vector<Shape> v = {std::get<0>(t)};
          if (n > 1) v.push_back(std::get<1>(t));
          return v;
        });
      }),
      rc::gen::inRange(4, 6));
}

rc::Gen<Scene> gen_single() {
  return with_options(rc::gen::map(gen_placed({0.013, 0.021, 0.007}), [](Shape s) { return std::vector<Shape>{s}; }));
}

rc::Gen<Scene> gen_disjoint() {
  // Slots 1.25 apart; every shape (rotated) fits in a ball of radius 0.55 + 0.02: disjoint by construction.
  return with_options(rc::gen::mapcat(rc::gen::inRange(2, 4), [](int n) {
    std::vector<rc::Gen<Shape>> parts;
    for (int i = 0; i < n; ++i) parts.push_back(gen_placed({1.25 * i + 0.011, 0.017 * i, 0.003}));
    return rc::gen::map(rc::gen::tuple(parts[0], parts[1], n > 2 ? parts[2] : parts[1]), [n](const auto& t) {
      std::vector<Shape> v = {std::get<0>(t), std::get<1>(t)};
      if (n > 2) v.push_back(std::get<2>(t));
      return v;
    });
  }));
}

rc::Gen<Scene> gen_nested() {
  return with_options(rc::gen::apply(
      [](double outer, double ratio, int s) {
        Shape a, b;
        a.mesh = examples::icosphere({0.013, 0.021, 0.007}, outer, s);
        b.mesh = examples::ellipsoid({0.02, 0.01, 0.0}, {outer * ratio, outer * ratio * 0.8, outer * ratio * 0.9}, s);
        for (Vec3& p : a.mesh.vertices) p = grid(p);
        for (Vec3& p : b.mesh.vertices) p = grid(p);
        a.feature = b.feature = outer * ratio * 0.8;
        a.description = "outer icosphere radius " + std::to_string(outer) + " subdiv " + std::to_string(s);
        b.description = "inner ellipsoid, " + std::to_string(ratio) + " of it";
        return std::vector<Shape>{a, b};
      },
      gen_real(0.8, 1.2), gen_real(0.35, 0.6), rc::gen::inRange(1, 3)));
}

rc::Gen<Scene> gen_valid() { return rc::gen::weightedOneOf<Scene>({{3, gen_single()}, {2, gen_disjoint()}, {1, gen_nested()}}); }

rc::Gen<BadScene> gen_invalid() {
  return rc::gen::apply(
      [](Scene sc, int which, int pick) {
        BadScene b;
        b.defect = static_cast<Defect>(which);
        SurfaceMesh& m = sc.shapes[0].mesh;
        const size_t t = static_cast<size_t>(pick) % m.triangles.size();
        switch (b.defect) {
          case Defect::DeleteFace: m.triangles.erase(m.triangles.begin() + t); break;
          case Defect::DuplicateFace: m.triangles.push_back(m.triangles[t]); break;
          case Defect::FlipFace: std::swap(m.triangles[t][1], m.triangles[t][2]); break;
          case Defect::PushVertexThrough: {
            // Move a vertex through the centre to beyond the far side (a star-shaped or convex shape folds over).
            const uint32_t v = m.triangles[t][0];
            Vec3 c;
            for (const Vec3& p : m.vertices) c += p;
            c = (1.0 / m.vertices.size()) * c;
            m.vertices[v] = grid(c + (-2.5) * (m.vertices[v] - c));
            break;
          }
          case Defect::NaNCoordinate: m.vertices[m.triangles[t][1]].y = std::nan(""); break;
          case Defect::Overlap: {
            Shape copy = placed(sc.shapes[0], 0.3, {0.2, 0.5, 1}, {0.05, 0.04, 0.03});
            sc.shapes.push_back(copy);
            break;
          }
        }
        b.detail = "triangle " + std::to_string(t) + " of object 1";
        b.scene = std::move(sc);
        return b;
      },
      gen_single(), rc::gen::inRange(0, 6), rc::gen::inRange(0, 1 << 20));
}

std::vector<std::pair<std::string, SurfaceMesh>> files_of(const Scene& scene) {
  std::vector<std::pair<std::string, SurfaceMesh>> files;
  for (size_t i = 0; i < scene.shapes.size(); ++i) files.emplace_back("shape" + std::to_string(i + 1) + ".off", scene.shapes[i].mesh);
  return files;
}

Box3 default_domain(const LoadedInput& input) { return cube_around(domain_from_margin(input.objects, 0.1)); }

Box3 dyadic_domain(const LoadedInput& input) {
  const Box3 d = default_domain(input);
  const double side = std::ldexp(1.0, static_cast<int>(std::ceil(std::log2(d.longest_side()))) + 1);
  Box3 out;
  for (int i = 0; i < 3; ++i) {
    out.lo[i] = std::ldexp(std::floor(std::ldexp(d.lo[i], 4)), -4);
    out.hi[i] = out.lo[i] + side;
  }
  return out;
}

int effective_levels(const Scene& scene, double L) {
  double feature = 1e300;
  for (const auto& s : scene.shapes) feature = std::min(feature, s.feature);
  int levels = scene.levels;
  while (levels < 6 && std::ldexp(L, -levels) > feature / 1.5) ++levels;
  return levels;
}

Meshed mesh_scene(const Scene& scene, CheckLevel check, const Box3* domain, int smooth_steps, double merge_angle,
                  std::shared_ptr<const HexScaffold> scaffold) {
  Meshed m;
  m.input = prepare_objects(files_of(scene));
  PipelineInput pin = make_pipeline_input(m.input, domain ? *domain : default_domain(m.input));
  pin.scaffold = std::move(scaffold);
  MeshOptions o;
  if (smooth_steps >= 0) o.smooth.steps = smooth_steps;
  if (smooth_steps == 0) {  // no position post-processing at all (feature capture, the optimiser, the distance and crease fits and the lift depend on order)
    o.optimise.sweeps = 0;
    o.lift.rounds = 0;
    o.distance_fit.passes = 0;
    o.crease_fit.rounds = 0;
    o.features.capture = false;
  }
  o.levels = effective_levels(scene, pin.domain.longest_side());
  o.split = scene.split;
  o.check = check;
  o.boundary_merge.max_angle_degrees = merge_angle;
  m.result = run_mesh_pipeline(pin, o, {});
  return m;
}

}  // namespace hexref::props
