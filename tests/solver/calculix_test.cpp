// CalculiX (Debian calculix-ccx, binary `ccx`) as the judge of hexref's .inp: the patch tests. Trilinear hexes
// reproduce a linear temperature field and a uniform strain exactly on any valid conforming mesh, and on a mesh
// with hanging nodes when these are tied to their edge or face (*EQUATION). So with the field imposed on the
// box-face nodes, every node's computed value must equal the field to the print precision of the .dat file
// (7 digits; the fields are centred on the box so that this is a few 1e-8 of their range); 1e-6 is asked.
// The same files with the *EQUATION block stripped (hexref's .inp before it had one) must be wrong.
// Skipped where ccx is missing (tools/setup installs it).
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "examples/generators.h"
#include "io/hex_mesh_io.h"
#include "io/surface_writers.h"
#include "support/test_support.h"

namespace hexref::testing {
namespace {

namespace fs = std::filesystem;

bool have_ccx() { return std::system("command -v ccx >/dev/null 2>&1") == 0; }

enum class Physics { Heat, Elastic };

// The imposed field, linear in the offset from the box centre c: T = dx + 2 dy + 3 dz, or the uniform strain
// u = (1e-3 dx + 2e-4 dy, 5e-4 dy, -3e-4 dz + 1e-4 dx).
std::vector<double> field(Physics physics, const Vec3& p, const Vec3& c) {
  const Vec3 d = p - c;
  if (physics == Physics::Heat) return {d.x + 2 * d.y + 3 * d.z};
  return {1e-3 * d.x + 2e-4 * d.y, 5e-4 * d.y, -3e-4 * d.z + 1e-4 * d.x};
}

bool on_box(const Vec3& p, const Box3& b) {
  for (int k = 0; k < 3; ++k)
    if (p[k] == b.lo[k] || p[k] == b.hi[k]) return true;
  return false;
}

// The .inp without its *EQUATION block: what hexref wrote before the constraints.
std::string strip_equations(const std::string& inp) {
  std::istringstream in(inp);
  std::string line, out;
  bool skipping = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '*' && line.rfind("**", 0) != 0) skipping = line.rfind("*EQUATION", 0) == 0;
    if (!skipping) out += line + "\n";
  }
  return out;
}

// Node id -> the values of the last *NODE PRINT block in a .dat ("  id  v1 [v2 v3]").
std::map<int64_t, std::vector<double>> read_dat(const fs::path& path) {
  std::map<int64_t, std::vector<double>> values;
  std::istringstream in(read_text(path));
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    int64_t id = 0;
    if (!(fields >> id)) continue;
    std::vector<double> v;
    for (double x; fields >> x;) v.push_back(x);
    if (!v.empty()) values[id] = v;
  }
  return values;
}

struct Outcome {
  bool solved = false;
  std::string log;
  double error = 0;   // max over nodes and components of |computed - field| / the component's range
  size_t nodes = 0;   // nodes compared (every node a hex uses)
};

// Solves `inp` (a hexref .inp in `dir`) for `physics` with the field on the box-face nodes; hanging nodes
// that the file constrains get no boundary condition (CalculiX refuses a DOF both dependent and prescribed).
Outcome patch_test(const fs::path& dir, const std::string& inp, Physics physics, bool constrained) {
  const HexMesh mesh = read_hex_mesh((dir / inp).string());
  std::vector<char> used(mesh.vertices.size(), 0), hanging(mesh.vertices.size(), 0);
  for (const Hex& h : mesh.hexes)
    for (uint32_t v : h) used[v] = 1;
  for (const HangingNode& g : mesh.hanging) hanging[g.vertex] = 1;
  Box3 box{mesh.vertices.at(0), mesh.vertices.at(0)};
  for (const Vec3& p : mesh.vertices)
    for (int k = 0; k < 3; ++k) box.lo[k] = std::min(box.lo[k], p[k]), box.hi[k] = std::max(box.hi[k], p[k]);
  const Vec3 centre = 0.5 * (box.lo + box.hi);
  const int components = physics == Physics::Heat ? 1 : 3;

  std::string deck = "*INCLUDE, INPUT=" + inp + "\n*MATERIAL, NAME=ONE\n*CONDUCTIVITY\n1\n*ELASTIC\n1, 0.3\n"
                     "*SOLID SECTION, ELSET=EALL, MATERIAL=ONE\n*STEP\n";
  deck += physics == Physics::Heat ? "*HEAT TRANSFER, STEADY STATE\n*BOUNDARY\n" : "*STATIC\n*BOUNDARY\n";
  for (size_t v = 0; v < mesh.vertices.size(); ++v) {
    if (!used[v] || !on_box(mesh.vertices[v], box) || (constrained && hanging[v])) continue;
    const std::vector<double> f = field(physics, mesh.vertices[v], centre);
    for (int c = 0; c < components; ++c) {
      const std::string dof = physics == Physics::Heat ? "11" : std::to_string(c + 1);
      deck += std::to_string(v + 1) + ", " + dof + ", " + dof + ", " + inp_real(f[size_t(c)]) + "\n";
    }
  }
  deck += std::string("*NODE PRINT, NSET=NALL\n") + (physics == Physics::Heat ? "NT\n" : "U\n") + "*END STEP\n";
  const std::string job = physics == Physics::Heat ? "heat" : "elastic";
  write_text(dir / (job + ".inp"), deck);
  const std::string cmd = "cd '" + dir.string() + "' && OMP_NUM_THREADS=1 ccx " + job + " > " + job + ".log 2>&1";
  Outcome out;
  out.solved = std::system(cmd.c_str()) == 0;
  out.log = read_text(dir / (job + ".log"));
  if (!out.solved) return out;

  const auto values = read_dat(dir / (job + ".dat"));
  std::vector<double> lo(size_t(components), INFINITY), hi(size_t(components), -INFINITY);
  for (size_t v = 0; v < mesh.vertices.size(); ++v)
    if (used[v]) {
      const std::vector<double> f = field(physics, mesh.vertices[v], centre);
      for (int c = 0; c < components; ++c) lo[size_t(c)] = std::min(lo[size_t(c)], f[size_t(c)]), hi[size_t(c)] = std::max(hi[size_t(c)], f[size_t(c)]);
    }
  for (size_t v = 0; v < mesh.vertices.size(); ++v) {
    if (!used[v]) continue;
    auto it = values.find(int64_t(v) + 1);
    if (it == values.end() || it->second.size() != size_t(components)) {
      out.solved = false;
      out.log += "\nnode " + std::to_string(v + 1) + " is missing from " + job + ".dat";
      return out;
    }
    const std::vector<double> f = field(physics, mesh.vertices[v], centre);
    for (int c = 0; c < components; ++c)
      out.error = std::max(out.error, std::abs(it->second[size_t(c)] - f[size_t(c)]) / (hi[size_t(c)] - lo[size_t(c)]));
    ++out.nodes;
  }
  return out;
}

// The three kinds of hexref output: --split uniform; the adaptive mesh with hanging nodes (tied by *EQUATION);
// the adaptive mesh with conforming transition templates.
enum class Mode { Uniform, Hanging, Templates };
const char* mode_name(Mode m) { return m == Mode::Uniform ? "uniform" : m == Mode::Hanging ? "hanging" : "templates"; }

struct Case {
  const char* example;
  int levels;
  Mode mode;
  Physics physics;
  bool heavy = false;  // a direct solve of minutes on 2 cores: only with HEXREF_SOLVER_FULL=1
  bool shared = false;  // `example` is a model of ../shared/data/meshes (skipped without it), not a bundled one
};

const char* physics_name(Physics p) { return p == Physics::Heat ? "heat" : "elastic"; }

std::string name_of(const Case& c) {
  return std::string(c.shared ? fs::path(c.example).stem().string() : c.example) + "_L" + std::to_string(c.levels) + "_" + mode_name(c.mode) + "_" + physics_name(c.physics);
}

std::string param_name(const ::testing::TestParamInfo<Case>& info) {
  std::string n = name_of(info.param);
  for (char& ch : n) ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  return n;
}

// Why a case does not run here, or "" when it does.
std::string skip_reason(const Case& c) {
  if (!have_ccx()) return "ccx (CalculiX) is not installed: tools/setup installs calculix-ccx";
  const char* full = std::getenv("HEXREF_SOLVER_FULL");
  if (c.heavy && !(full && std::string(full) == "1")) return "a solve of minutes here: HEXREF_SOLVER_FULL=1 runs it";
  if (c.shared && shared_meshes_dir().empty()) return "../shared/data/meshes is not present";
  return "";
}

// hexref's output of a bundled example at the case's levels and mode, as `mesh.inp` in a fresh folder.
fs::path mesh_case(const Case& c, const std::string& tag) {
  const fs::path dir = scratch_dir("solver-" + tag + "-" + name_of(c));
  std::string off = (dir / "surface.off").string();
  CommandResult r{0, ""};
  if (c.shared) off = (shared_meshes_dir() / c.example).string();
  else r = run_hexref({"example", c.example, "-o", off});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::vector<std::string> args = {"mesh", off, "-o", (dir / "mesh.inp").string(), "--levels", std::to_string(c.levels), "--quiet"};
  if (c.mode == Mode::Uniform) args.insert(args.end(), {"--split", "uniform"});
  else args.insert(args.end(), {"--split", "adaptive", "--transitions", mode_name(c.mode)});
  r = run_hexref(args);
  if (c.mode == Mode::Templates && r.exit_code == 2 && r.output.find("not done yet") != std::string::npos)
    return {};  // templates not yet made for this input (the Voronoi scaffold): the caller skips, saying so
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return dir;
}

constexpr double kAgreement = 1e-6;

class CalculixPatch : public ::testing::TestWithParam<Case> {};

TEST_P(CalculixPatch, FieldIsReproducedExactly) {
  const Case c = GetParam();
  if (std::string why = skip_reason(c); !why.empty()) GTEST_SKIP() << why;
  const fs::path dir = mesh_case(c, "patch");
  if (dir.empty()) GTEST_SKIP() << "hexref mesh --transitions templates refuses this input (not done yet)";
  ASSERT_TRUE(fs::exists(dir / "mesh.inp"));
  const size_t hanging = read_hex_mesh((dir / "mesh.inp").string()).hanging.size();
  EXPECT_EQ(hanging > 0, c.mode == Mode::Hanging) << hanging << " hanging nodes";
  const auto t0 = std::chrono::steady_clock::now();
  const Outcome o = patch_test(dir, "mesh.inp", c.physics, true);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(o.solved) << "ccx failed:\n" << o.log.substr(0, 4000);
  std::printf("patch %s: %zu nodes, %zu hanging, max error %.3g of the range (ccx %.1f s)\n", name_of(c).c_str(), o.nodes,
              hanging, o.error, seconds);
  EXPECT_LE(o.error, kAgreement);
}

// Both physics on both examples at levels 4 and 5 in each mode; the solves above 30 s on 2 cores (CalculiX's direct
// solver: elastic 40 k nodes 27-57 s, 73 k nodes 146 s; heat 73 k nodes 12-28 s) run with HEXREF_SOLVER_FULL=1
// (the templates' torus at level 5: 16,861 nodes, elastic 6.5 s, in the default run).
const Case kCases[] = {
    {"torus", 4, Mode::Hanging, Physics::Heat},             {"torus", 4, Mode::Hanging, Physics::Elastic},
    {"torus", 5, Mode::Hanging, Physics::Heat},             {"torus", 5, Mode::Hanging, Physics::Elastic},
    {"two-ellipsoids", 4, Mode::Hanging, Physics::Heat},    {"two-ellipsoids", 4, Mode::Hanging, Physics::Elastic},
    {"two-ellipsoids", 5, Mode::Hanging, Physics::Heat},    {"two-ellipsoids", 5, Mode::Hanging, Physics::Elastic},
    {"torus", 4, Mode::Templates, Physics::Heat},           {"torus", 4, Mode::Templates, Physics::Elastic},
    {"torus", 5, Mode::Templates, Physics::Heat},           {"torus", 5, Mode::Templates, Physics::Elastic},
    {"two-ellipsoids", 4, Mode::Templates, Physics::Heat},  {"two-ellipsoids", 4, Mode::Templates, Physics::Elastic},
    {"two-ellipsoids", 5, Mode::Templates, Physics::Heat},  {"two-ellipsoids", 5, Mode::Templates, Physics::Elastic},
    {"torus", 4, Mode::Uniform, Physics::Heat},             {"torus", 4, Mode::Uniform, Physics::Elastic},
    {"two-ellipsoids", 4, Mode::Uniform, Physics::Heat},    {"two-ellipsoids", 4, Mode::Uniform, Physics::Elastic},
    {"torus", 5, Mode::Uniform, Physics::Heat},             {"torus", 5, Mode::Uniform, Physics::Elastic, true},
    {"two-ellipsoids", 5, Mode::Uniform, Physics::Heat, true}, {"two-ellipsoids", 5, Mode::Uniform, Physics::Elastic, true}};

INSTANTIATE_TEST_SUITE_P(BundledExamples, CalculixPatch, ::testing::ValuesIn(kCases), param_name);

// Real models (../shared), the default output (conforming templates) and hanging nodes, the heat patch test; the
// rocker arm (raised to 54,872 nodes at level 5) also elastic, with HEXREF_SOLVER_FULL=1 (measured 1.0e-7, 85 s).
const Case kSharedCases[] = {{"fandisk.obj", 5, Mode::Templates, Physics::Heat, false, true},
                             {"fandisk.obj", 5, Mode::Hanging, Physics::Heat, false, true},
                             {"fuze.ply", 5, Mode::Templates, Physics::Heat, false, true},
                             {"fuze.ply", 5, Mode::Hanging, Physics::Heat, false, true},
                             {"rocker-arm.obj", 5, Mode::Templates, Physics::Heat, false, true},
                             {"rocker-arm.obj", 5, Mode::Templates, Physics::Elastic, true, true}};  // 85 s here
INSTANTIATE_TEST_SUITE_P(SharedModels, CalculixPatch, ::testing::ValuesIn(kSharedCases), param_name);

// A locally refined mesh (spec/subdivision.md, Local refinement): a torus whose tube the requested level does
// not resolve beside a sphere it does; the torus's boundary cells go 2 levels deeper and the sphere's stay, the
// transitions between them conforming (measured: level 4, 20,712 hexes, 21,463 nodes, object 1 raised by 2).
TEST(CalculixLocalRefinement, ThinTorusBesideASphere) {
  if (!have_ccx()) GTEST_SKIP() << "ccx (CalculiX) is not installed: tools/setup installs calculix-ccx";
  const fs::path dir = scratch_dir("solver-local-refinement");
  write_surface((dir / "torus.off").string(), examples::torus({-1.2, 0, 0}, 0.8, 0.15, 64, 16));
  write_surface((dir / "sphere.off").string(), examples::icosphere({1.3, 0, 0}, 0.9, 3));
  const CommandResult r = run_hexref({"mesh", (dir / "torus.off").string(), (dir / "sphere.off").string(), "-o",
                                      (dir / "mesh.inp").string(), "--report", (dir / "report.json").string(),
                                      "--levels", "4", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string report = read_text(dir / "report.json");
  ASSERT_NE(report.find("\"refined_locally\""), std::string::npos) << "the run was not refined locally";
  EXPECT_NE(report.find("\"extra_levels_everywhere\": 0"), std::string::npos);
  EXPECT_TRUE(read_hex_mesh((dir / "mesh.inp").string()).hanging.empty());
  for (Physics physics : {Physics::Heat, Physics::Elastic}) {
    const Outcome o = patch_test(dir, "mesh.inp", physics, true);
    ASSERT_TRUE(o.solved) << "ccx failed:\n" << o.log.substr(0, 4000);
    std::printf("patch locally refined %s: %zu nodes, max error %.3g of the range\n", physics_name(physics), o.nodes,
                o.error);
    EXPECT_LE(o.error, kAgreement);
  }
}

// The test can fail: the same adaptive files without their *EQUATION block (hexref's .inp before it had one)
// are far off, the hanging nodes being free to take any value.
class CalculixUnconstrained : public ::testing::TestWithParam<Case> {};

TEST_P(CalculixUnconstrained, HangingNodesWithoutEquationsAreWrong) {
  const Case c = GetParam();
  if (std::string why = skip_reason(c); !why.empty()) GTEST_SKIP() << why;
  const fs::path dir = mesh_case(c, "free");
  const std::string inp = read_text(dir / "mesh.inp");
  ASSERT_NE(inp.find("*EQUATION"), std::string::npos);
  write_text(dir / "free.inp", strip_equations(inp));
  fs::copy_file(dir / "mesh.inp.hanging.txt", dir / "free.inp.hanging.txt");  // the same mesh read back
  ASSERT_EQ(read_text(dir / "free.inp").find("*EQUATION"), std::string::npos);
  const Outcome o = patch_test(dir, "free.inp", c.physics, false);
  ASSERT_TRUE(o.solved) << "ccx failed:\n" << o.log.substr(0, 4000);
  std::printf("unconstrained %s: %zu nodes, max error %.3g of the range\n", name_of(c).c_str(), o.nodes, o.error);
  EXPECT_GT(o.error, 1e-3) << "the free hanging nodes' error should show";
}

const Case kUnconstrained[] = {{"torus", 4, Mode::Hanging, Physics::Heat},
                               {"torus", 4, Mode::Hanging, Physics::Elastic},
                               {"two-ellipsoids", 4, Mode::Hanging, Physics::Heat},
                               {"two-ellipsoids", 4, Mode::Hanging, Physics::Elastic},
                               {"torus", 5, Mode::Hanging, Physics::Heat},
                               {"two-ellipsoids", 5, Mode::Hanging, Physics::Heat}};
INSTANTIATE_TEST_SUITE_P(BundledExamples, CalculixUnconstrained, ::testing::ValuesIn(kUnconstrained), param_name);

}  // namespace
}  // namespace hexref::testing
