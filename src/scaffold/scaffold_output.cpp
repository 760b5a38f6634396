#include "scaffold/scaffold_output.h"

#include <algorithm>
#include <cstdio>

#include "io/atomic_file.h"
#include "report/json_values.h"

namespace hexref::scaffold {

void write_scaffold_vtu(const std::string& path, const HexMesh& mesh, const std::vector<int32_t>& cell,
                        const std::vector<int32_t>& object) {
  write_file_atomically(path, [&](std::FILE* f) {
    std::fprintf(f, "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                    "<UnstructuredGrid>\n<Piece NumberOfPoints=\"%zu\" NumberOfCells=\"%zu\">\n",
                 mesh.vertices.size(), mesh.hexes.size());
    std::fputs("<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n", f);
    for (const Vec3& v : mesh.vertices) std::fprintf(f, "%.17g %.17g %.17g\n", v.x, v.y, v.z);
    std::fputs("</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n", f);
    for (const Hex& h : mesh.hexes)
      std::fprintf(f, "%u %u %u %u %u %u %u %u\n", h[0], h[1], h[2], h[3], h[4], h[5], h[6], h[7]);
    std::fputs("</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n", f);
    for (size_t i = 0; i < mesh.hexes.size(); ++i) std::fprintf(f, "%zu\n", 8 * (i + 1));
    std::fputs("</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n", f);
    for (size_t i = 0; i < mesh.hexes.size(); ++i) std::fputs("12\n", f);
    std::fputs("</DataArray>\n</Cells>\n<CellData>\n", f);
    for (const auto& [name, values] : {std::pair{"cell", &cell}, std::pair{"object", &object}}) {
      std::fprintf(f, "<DataArray type=\"Int32\" Name=\"%s\" format=\"ascii\">\n", name);
      for (int32_t v : *values) std::fprintf(f, "%d\n", v);
      std::fputs("</DataArray>\n", f);
    }
    std::fputs("</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n", f);
  });
}

nlohmann::json scaffold_json(const VoronoiScaffold& s) {
  const ScaffoldStats& st = s.stats;
  nlohmann::json sites = nlohmann::json::array();
  for (const Site& site : s.sites)
    sites.push_back({{"object", site.object + 1},
                     {"exterior", site.exterior},
                     {"position", {site.position.x, site.position.y, site.position.z}}});
  nlohmann::json inv = nlohmann::json::array();
  for (const auto& r : s.invariants) inv.push_back(invariant_json(r));
  return {{"mode", "voronoi"},
          {"samples", st.samples},
          {"samples_added", st.samples_added},
          {"sample_refinement_rounds", st.sample_rounds},
          {"delaunay_tetrahedra", st.delaunay_tets},
          {"cospherical_facets", st.cospherical_facets},
          {"sites", s.sites.size()},
          {"sites_per_object", st.sites_per_object},
          {"site_list", sites},
          {"cells", s.diagram.cells.size()},
          {"scaffold_hexes", s.scaffold.hexes.size()},
          {"scaffold_points", s.scaffold.points.size()},
          {"iterations", st.iterations},
          {"lateral_splits", st.lateral_splits},
          {"centre_splits", st.centre_splits},
          {"exterior_sites", st.exterior_sites},
          {"perturbations", st.perturbations},
          {"degeneracies_seen", st.degeneracies_seen},
          {"centres", {{"site", st.centres_site}, {"vertex_average", st.centres_vertex_average}, {"kernel", st.centres_kernel}}},
          {"patches_seen_from_outside", std::count(s.scaffold.centre_view.begin(), s.scaffold.centre_view.end(), int8_t{-1})},
          {"exact_clips", st.exact_clips},
          {"invariants", inv},
          {"ok", s.ok()}};
}

}  // namespace hexref::scaffold
