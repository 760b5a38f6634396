// The seed corpora of the fuzz targets (fuzz/seeds.h).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz/seeds.h"
#include "examples/generators.h"
#include "input/domain.h"
#include "input/load_input.h"
#include "io/hex_mesh_io.h"
#include "io/surface_writers.h"
#include "pipeline/mesh_pipeline.h"

namespace fs = std::filesystem;
using namespace hexref;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void put(const fs::path& dir, const std::string& name, const std::string& bytes) {
  fs::create_directories(dir);
  std::ofstream(dir / name, std::ios::binary) << bytes;
}

std::vector<std::pair<std::string, SurfaceMesh>> small_surfaces() {
  return {{"icosphere0", examples::icosphere({0.5, 0.5, 0.5}, 0.3, 0)},
          {"icosphere1", examples::icosphere({0.5, 0.5, 0.5}, 0.3, 1)},
          {"box1", examples::box({0.2, 0.2, 0.2}, {0.8, 0.7, 0.6}, 1)},
          {"torus", examples::torus({0.5, 0.5, 0.5}, 0.3, 0.1, 6, 3)},
          {"two-ellipsoids", examples::merge({examples::ellipsoid({0.3, 0.5, 0.5}, {0.15, 0.1, 0.1}, 0),
                                              examples::ellipsoid({0.7, 0.5, 0.5}, {0.1, 0.15, 0.1}, 0)})},
          {"nested", examples::merge({examples::icosphere({0.5, 0.5, 0.5}, 0.4, 0),
                                      examples::icosphere({0.5, 0.5, 0.5}, 0.15, 0)})}};
}

// Variants the writers do not produce.
void handwritten_surfaces(const fs::path& out) {
  put(out / "stl", "ascii.stl",
      "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
      "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 0 0 1\nendloop\nendfacet\nendsolid t\n");
  put(out / "obj", "polygons.obj",
      "# quad faces, normals, texture coordinates, negative indices\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
      "vn 0 0 1\nvt 0 0\nf 1/1/1 2/1/1 3/1/1 4/1/1\nf -1 -2 -3\ng part\no obj\ns off\n");
  put(out / "off", "polygons.off", "OFF\n# comment\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 1\n4 0 1 2 3\n3 0 1 4\n");
  std::string le = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                   "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const float v[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  le.append(reinterpret_cast<const char*>(v), sizeof v);
  le.push_back(3);
  const int f[3] = {0, 1, 2};
  le.append(reinterpret_cast<const char*>(f), sizeof f);
  put(out / "ply", "binary-le.ply", le);
  std::string be = "ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
                   "property double z\nelement face 1\nproperty list uchar uint vertex_indices\nend_header\n";
  be.append(72, '\0');
  be.push_back(3);
  be.append(12, '\0');
  put(out / "ply", "binary-be.ply", be);
}

HexMesh small_mesh(const SurfaceMesh& s, int levels, SplitMode split) {
  std::vector<std::pair<std::string, SurfaceMesh>> files;
  files.emplace_back("seed.off", s);
  const LoadedInput in = prepare_objects(std::move(files));
  const PipelineInput pin = make_pipeline_input(in, cube_around(domain_from_margin(in.objects, 0.1)));
  MeshOptions o;
  o.levels = levels;
  o.split = split;
  o.smooth.steps = 2;
  return run_mesh_pipeline(pin, o, {}).mesh;
}

HexMesh unit_cube() {
  HexMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  m.hexes = {{0, 1, 2, 3, 4, 5, 6, 7}};
  m.region = {0};
  m.level = {0};
  return m;
}

void hex_seeds(const fs::path& out, const std::string& stem, const HexMesh& mesh) {
  const fs::path tmp = out / ".tmp";
  fs::create_directories(tmp);
  struct Target { const char* dir; const char* ext; int msh; };
  for (const Target& t : {Target{"vtu", "vtu", 41}, {"vtk", "vtk", 41}, {"msh22", "msh", 22}, {"msh41", "msh", 41},
                          {"inp", "inp", 41}, {"medit", "mesh", 41}, {"hex", "hex", 41}, {"check", "hex", 41}}) {
    const fs::path file = tmp / (stem + "." + t.ext);
    HexWriteOptions o;
    o.msh_version = t.msh;
    write_hex_mesh(file.string(), mesh, o);
    put(out / t.dir, stem + "." + t.ext, slurp(file));
  }
  fs::remove_all(tmp);
}

}  // namespace

namespace hexref::fuzz {

void make_seeds(const fs::path& out) {
  for (const auto& [name, s] : small_surfaces()) {
    for (const char* ext : {"off", "obj", "stl", "ply"}) {
      fs::create_directories(out / ext);
      write_surface((out / ext / (name + "." + ext)).string(), s);
    }
    if (s.triangles.size() <= 100) {
      fs::create_directories(out / "mesh");
      write_surface((out / "mesh" / (name + ".off")).string(), s);
    }
  }
  handwritten_surfaces(out);
  hex_seeds(out, "cube", unit_cube());
  hex_seeds(out, "sphere-uniform", small_mesh(examples::icosphere({0.5, 0.5, 0.5}, 0.3, 1), 2, SplitMode::Uniform));
  hex_seeds(out, "sphere-adaptive", small_mesh(examples::icosphere({0.5, 0.5, 0.5}, 0.3, 1), 2, SplitMode::Adaptive));
}

}  // namespace hexref::fuzz
