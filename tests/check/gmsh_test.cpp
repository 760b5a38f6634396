// `hexref check` on another mesher's output: Gmsh's all-hex subdivision of a sphere (a domain that is not a box).
// With Mesh.SecondOrderLinear=1 it must pass; without it Gmsh 4.8 inverts the boundary hexes and I-JAC must say so.
// Skipped when gmsh is not installed (Debian package gmsh).
#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>

#include "examples/generators.h"
#include "io/surface_writers.h"
#include "support/test_support.h"

namespace hexref {
namespace {

bool have_gmsh() { return std::system("command -v gmsh > /dev/null 2>&1") == 0; }

std::string gmsh_sphere(const std::filesystem::path& dir, bool second_order_linear) {
  write_surface((dir / "s.stl").string(), examples::icosphere({0.013, 0.021, 0.007}, 1.0, 3));
  testing::write_text(dir / "s.geo",
                      "Merge \"s.stl\";\nCreateTopology;\nSurface Loop(1) = Surface{:};\nVolume(1) = {1};\n"
                      "Physical Volume(\"object_1\", 2) = {1};\n");
  const std::string out = (dir / (second_order_linear ? "good.msh" : "bad.msh")).string();
  const std::string cmd = "cd '" + dir.string() + "' && gmsh s.geo -3 -setnumber Mesh.SubdivisionAlgorithm 2 " +
                          (second_order_linear ? "-setnumber Mesh.SecondOrderLinear 1 " : "") +
                          "-setnumber Mesh.MeshSizeMax 0.3 -format msh41 -o '" + out + "' > gmsh.log 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << testing::read_text(dir / "gmsh.log");
  return out;
}

TEST(CheckGmsh, AllHexSphereWithSecondOrderLinearPasses) {
  if (!have_gmsh()) GTEST_SKIP() << "gmsh is not installed";
  const auto dir = testing::scratch_dir("gmsh-good");
  const auto r = testing::run_hexref({"check", gmsh_sphere(dir, true)});
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

// With the surface: the mesh's boundary is the sphere's interface (the domain is the object alone), so the
// regions, the interface topology (a sphere: Euler 2) and the two-sided distance are checked too.
TEST(CheckGmsh, AllHexSphereAgainstItsSurfacePasses) {
  if (!have_gmsh()) GTEST_SKIP() << "gmsh is not installed";
  const auto dir = testing::scratch_dir("gmsh-surface");
  const std::string mesh = gmsh_sphere(dir, true);
  const auto r = testing::run_hexref({"check", mesh, "--surface", (dir / "s.stl").string()});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("I-IFACE  ok"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("I-DIST   ok"), std::string::npos) << r.output;
}

// The same mesh against a sphere moved by a third of its radius: the distance check must fail.
TEST(CheckGmsh, AllHexSphereAgainstAMovedSurfaceFails) {
  if (!have_gmsh()) GTEST_SKIP() << "gmsh is not installed";
  const auto dir = testing::scratch_dir("gmsh-moved");
  const std::string mesh = gmsh_sphere(dir, true);
  write_surface((dir / "moved.stl").string(), examples::icosphere({0.35, 0.021, 0.007}, 1.0, 3));
  const auto r = testing::run_hexref({"check", mesh, "--surface", (dir / "moved.stl").string()});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("I-DIST   FAILED"), std::string::npos) << r.output;
}

TEST(CheckGmsh, AllHexSphereWithoutItIsCaughtInverted) {
  if (!have_gmsh()) GTEST_SKIP() << "gmsh is not installed";
  const auto dir = testing::scratch_dir("gmsh-bad");
  const auto r = testing::run_hexref({"check", gmsh_sphere(dir, false)});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("I-JAC    FAILED"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace hexref
