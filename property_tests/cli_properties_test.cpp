// Invalid input through the CLI: exit code 2, the error kind named on stderr, and no output file (a few fixed
// cases of the defects the library property draws at random).
#include <gtest/gtest.h>

#include <cmath>

#include "examples/generators.h"
#include "io/surface_writers.h"
#include "support/test_support.h"

namespace hexref {
namespace {

TEST(CliProperties, InvalidInputIsExitTwoAndWritesNothing) {
  const auto dir = testing::scratch_dir("props-cli");
  struct Bad {
    std::string name, kind;
    std::vector<SurfaceMesh> files;
  };
  std::vector<Bad> cases;
  SurfaceMesh s = examples::icosphere({0.01, 0.02, 0.03}, 1, 1);
  SurfaceMesh open = s;
  open.triangles.pop_back();
  cases.push_back({"deleted", "open-surface", {open}});
  SurfaceMesh pushed = s;
  pushed.vertices[0] = -2.0 * pushed.vertices[0];
  cases.push_back({"pushed", "self-intersection", {pushed}});
  SurfaceMesh nan = s;
  nan.vertices[3].z = std::nan("");
  cases.push_back({"nan", "non-finite-coordinate", {nan}});
  cases.push_back({"overlap", "objects-intersect", {s, examples::icosphere({0.5, 0.1, 0.0}, 1, 1)}});
  for (const Bad& c : cases) {
    std::vector<std::string> args = {"mesh"};
    for (size_t i = 0; i < c.files.size(); ++i) {
      const auto f = dir / (c.name + std::to_string(i) + ".off");
      write_surface(f.string(), c.files[i]);
      args.push_back(f.string());
    }
    for (const std::string command : {"mesh", "tet2hex"}) {
      args[0] = command;
      const auto out = dir / (c.name + "-" + command + ".vtu");
      std::vector<std::string> a = args;
      a.insert(a.end(), {"-o", out.string()});
      if (command == std::string("mesh")) a.insert(a.end(), {"--levels", "3", "--quiet"});
      const auto r = testing::run_hexref(a);
      EXPECT_EQ(r.exit_code, 2) << c.name << " " << command << ": " << r.output;
      EXPECT_NE(r.output.find("[" + c.kind + "]"), std::string::npos) << c.name << " " << command << ": " << r.output;
      EXPECT_FALSE(std::filesystem::exists(out)) << out;
    }
  }
}

}  // namespace
}  // namespace hexref
