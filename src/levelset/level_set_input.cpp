#include "levelset/level_set_input.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "input/components.h"

namespace hexref {

namespace {

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

struct Component {
  int64_t triangles = 0, vertices = 0, edges = 0;
  double volume = 0;
};

Component measure(const SurfaceMesh& m) {
  Component c;
  c.triangles = static_cast<int64_t>(m.triangles.size());
  c.vertices = static_cast<int64_t>(m.vertices.size());
  std::vector<std::pair<uint32_t, uint32_t>> edges;
  edges.reserve(m.triangles.size() * 3);
  for (const Tri& t : m.triangles) {
    for (int e = 0; e < 3; ++e) {
      const uint32_t a = t[e], b = t[(e + 1) % 3];
      edges.emplace_back(std::min(a, b), std::max(a, b));
    }
    const Vec3 p = m.vertices[t[0]], q = m.vertices[t[1]], r = m.vertices[t[2]];
    c.volume += dot(p, cross(q, r)) / 6;
  }
  std::sort(edges.begin(), edges.end());
  c.edges = static_cast<int64_t>(std::unique(edges.begin(), edges.end()) - edges.begin());
  return c;
}

std::vector<int64_t> expectation(const std::vector<int64_t>& given, size_t count, const char* option) {
  if (given.empty()) return {};
  if (given.size() == 1) return std::vector<int64_t>(count, given[0]);
  if (given.size() != count)
    throw Error(ErrorKind::BadOption, std::string(option) + " is given " + std::to_string(given.size()) +
                                          " times for " + std::to_string(count) + " isovalues (give it once, or once per --iso)");
  return given;
}

}  // namespace

ContourMethod contour_method(const LevelSetOptions& o) {
  if (o.method) return *o.method;
  return o.isos.size() > 1 ? ContourMethod::Tetrahedra : ContourMethod::Mc33;
}

SurfaceSummary summarize_surface(const std::string& label, const SurfaceMesh& mesh) {
  SurfaceSummary s;
  if (mesh.triangles.empty()) return s;
  for (const SurfaceObject& o : split_components(label, mesh)) {
    const Component c = measure(o.mesh);
    const int64_t chi = c.vertices - c.edges + c.triangles;
    s.triangles += c.triangles;
    s.vertices += c.vertices;
    s.components += 1;
    s.euler += chi;
    s.genus += (2 - chi) / 2;
    s.volume += c.volume;
    s.largest_component_triangles = std::max(s.largest_component_triangles, c.triangles);
  }
  return s;
}

std::vector<IsoSurface> extract_level_sets(const ScalarVolume& volume, const LevelSetOptions& options) {
  if (options.isos.empty()) throw Error(ErrorKind::BadOption, "a level set needs at least one --iso");
  std::vector<double> sorted = options.isos;
  std::sort(sorted.begin(), sorted.end());
  for (size_t i = 0; i < sorted.size(); ++i) {
    if (!std::isfinite(sorted[i])) throw Error(ErrorKind::BadOption, "--iso must be finite");
    if (i && sorted[i] == sorted[i - 1]) throw Error(ErrorKind::BadOption, "--iso " + number(sorted[i]) + " given twice");
  }
  const double pad = options.pad_value ? *options.pad_value : default_pad_value(volume, sorted.front());
  if (!(pad < sorted.front()))
    throw Error(ErrorKind::BadOption, "--pad-value " + number(pad) + " must be below every isovalue (the padding is outside)");
  if (options.pad_layers < 1 || options.pad_layers > 64) throw Error(ErrorKind::BadOption, "--pad-layers must be in [1, 64]");
  if (options.min_component_triangles < 0 || !(options.min_component_volume >= 0))
    throw Error(ErrorKind::BadOption, "--min-component-triangles and --min-component-volume must not be negative");
  std::vector<IsoSurface> out;
  for (double iso : options.isos) {
    IsoSurface s;
    s.iso = iso;
    s.label = volume.source + "@iso=" + number(iso);
    SurfaceMesh all = contour_volume(volume, iso, {pad, options.pad_layers, contour_method(options)}, &s.contour);
    if (all.triangles.empty())
      throw Error(ErrorKind::EmptyInput, s.label + ": the level set is empty (no sample >= the isovalue)", volume.source);
    std::vector<SurfaceObject> parts = split_components(s.label, all);
    SurfaceSummary extracted;
    std::vector<Component> measured;
    for (const SurfaceObject& o : parts) measured.push_back(measure(o.mesh));
    size_t largest = 0;
    for (size_t c = 0; c < parts.size(); ++c)
      if (measured[c].triangles > measured[largest].triangles) largest = c;
    for (size_t c = 0; c < parts.size(); ++c) {
      const bool keep = (!options.keep_largest || c == largest) &&
                        measured[c].triangles >= options.min_component_triangles &&
                        std::fabs(measured[c].volume) >= options.min_component_volume;
      if (!keep) continue;
      const uint32_t base = static_cast<uint32_t>(s.mesh.vertices.size());
      s.mesh.vertices.insert(s.mesh.vertices.end(), parts[c].mesh.vertices.begin(), parts[c].mesh.vertices.end());
      for (const Tri& t : parts[c].mesh.triangles) s.mesh.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    }
    s.extracted = summarize_surface(s.label, all);
    all = {};
    if (s.mesh.triangles.empty())
      throw Error(ErrorKind::EmptyInput, s.label + ": every component was dropped by --min-component-*", volume.source);
    s.kept = summarize_surface(s.label, s.mesh);
    out.push_back(std::move(s));
  }
  return out;
}

void check_expected_topology(const std::vector<IsoSurface>& surfaces, const LevelSetOptions& options) {
  const auto genus = expectation(options.expect_genus, surfaces.size(), "--expect-genus");
  const auto components = expectation(options.expect_components, surfaces.size(), "--expect-components");
  for (size_t i = 0; i < surfaces.size(); ++i) {
    const SurfaceSummary& k = surfaces[i].kept;
    const bool bad_c = !components.empty() && components[i] != k.components;
    const bool bad_g = !genus.empty() && genus[i] != k.genus;
    if (!bad_c && !bad_g) continue;
    std::string what = surfaces[i].label + ": expected";
    if (!components.empty()) what += " " + std::to_string(components[i]) + " components";
    if (!genus.empty()) what += std::string(components.empty() ? "" : ",") + " genus " + std::to_string(genus[i]);
    what += "; found " + std::to_string(k.components) + " components, genus " + std::to_string(k.genus) + " (chi " +
            std::to_string(k.euler) + ", " + std::to_string(k.triangles) + " triangles)";
    throw Error(ErrorKind::TopologyMismatch, what, surfaces[i].label, {k.components, k.genus});
  }
}

LoadedInput prepare_level_sets(std::vector<IsoSurface>& surfaces) {
  std::vector<std::pair<std::string, SurfaceMesh>> files;
  for (IsoSurface& s : surfaces) files.emplace_back(s.label, std::move(s.mesh));
  return prepare_objects(std::move(files));
}

namespace {
nlohmann::json summary_json(const SurfaceSummary& s) {
  return {{"triangles", s.triangles}, {"vertices", s.vertices}, {"components", s.components}, {"euler", s.euler},
          {"genus", s.genus}, {"volume", s.volume}, {"largest_component_triangles", s.largest_component_triangles}};
}
}  // namespace

nlohmann::json level_set_json(const ScalarVolume& volume, const LevelSetOptions& options,
                              const std::vector<IsoSurface>& surfaces, double pad) {
  nlohmann::json j;
  j["source"] = volume.source;
  j["format"] = volume.format;
  j["dims"] = {volume.dims[0], volume.dims[1], volume.dims[2]};
  j["spacing"] = {volume.spacing.x, volume.spacing.y, volume.spacing.z};
  j["origin"] = {volume.origin.x, volume.origin.y, volume.origin.z};
  j["pad_value"] = pad;
  j["pad_layers"] = options.pad_layers;
  j["contour"] = contour_method(options) == ContourMethod::Mc33 ? "mc33" : "tetrahedra";
  j["inside"] = "value >= iso";
  j["cut_margin"] = kCutMargin;
  j["keep_largest"] = options.keep_largest;
  j["min_component_triangles"] = options.min_component_triangles;
  j["min_component_volume"] = options.min_component_volume;
  j["surfaces"] = nlohmann::json::array();
  for (const IsoSurface& s : surfaces) {
    nlohmann::json cases = nlohmann::json::object();
    for (const auto& [base, n] : s.contour.base_cases) cases[std::to_string(base)] = n;
    j["surfaces"].push_back({{"iso", s.iso},
                             {"label", s.label},
                             {"extracted", summary_json(s.extracted)},
                             {"kept", summary_json(s.kept)},
                             {"contour",
                              {{"cells_cut", s.contour.cells_cut},
                               {"ambiguous_faces", s.contour.ambiguous_faces},
                               {"tunnel_cells", s.contour.tunnel_cells},
                               {"centroid_vertices", s.contour.centroid_vertices},
                               {"samples_at_iso", s.contour.samples_at_iso},
                               {"base_cases", cases}}}});
  }
  return j;
}

}  // namespace hexref
