// Every bad-input class of spec/errors.md that the CLI can reach: exit code 2, the kind's name, the file (or
// option) named, and nothing written: the output folder holds exactly what it held before, byte for byte.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>

#include "cli/cli_support.h"
#include "examples/generators.h"

namespace hexref::testing {
namespace {

namespace fs = std::filesystem;

const std::string kSentinel = "an existing file that a failing run must leave alone\n";

struct Failure {
  std::string kind;   // "open-surface"
  std::string names;  // what the message must mention (file path or option)
};

// Runs `hexref mesh <inputs> -o out/<target> --report ... --picture ...` with `target` already present in the
// output folder, and checks the failure and that the folder is unchanged (no mesh, report, picture, temporary).
void expect_mesh_fails(const fs::path& out_dir, const std::vector<std::string>& inputs, const std::vector<std::string>& extra,
                       const Failure& f, const std::string& target = "mesh.vtu") {
  write_text(out_dir / target, kSentinel);
  std::vector<std::string> args = {"mesh"};
  args.insert(args.end(), inputs.begin(), inputs.end());
  for (const std::string& a : {std::string("-o"), (out_dir / target).string(), std::string("--report"),
                               (out_dir / "report.json").string(), std::string("--picture"),
                               (out_dir / "picture.png").string(), std::string("--quiet")})
    args.push_back(a);
  args.insert(args.end(), extra.begin(), extra.end());
  const CommandResult r = run_hexref(args);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("error [" + f.kind + "]"), std::string::npos) << "expected [" << f.kind << "]:\n" << r.output;
  EXPECT_NE(r.output.find(f.names), std::string::npos) << "expected '" << f.names << "' in:\n" << r.output;
  EXPECT_EQ(listing(out_dir), std::set<std::string>{target}) << r.output;
  EXPECT_EQ(read_text(out_dir / target), kSentinel);
}

// The same input through `hexref info`: the same kind, the file named.
void expect_info_fails(const std::vector<std::string>& inputs, const Failure& f) {
  std::vector<std::string> args = {"info"};
  args.insert(args.end(), inputs.begin(), inputs.end());
  const CommandResult r = run_hexref(args);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("error [" + f.kind + "]"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(f.names), std::string::npos) << r.output;
}

class CliBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    in_ = scratch_dir("bad-" + name + "/in");
    out_ = scratch_dir("bad-" + name + "/out");
  }
  // Writes `text` as the input file and expects both commands to refuse it.
  void check_text(const std::string& file, const std::string& text, const std::string& kind) {
    const fs::path p = in_ / file;
    write_text(p, text);
    check_files({p.string()}, kind, p.string());
  }
  // `detail`: the element the message must name.
  void check_surface(const std::string& file, const SurfaceMesh& m, const std::string& kind, const std::string& detail) {
    const fs::path p = in_ / file;
    write_surface(p.string(), m);
    check_files({p.string()}, kind, p.string());
    const CommandResult r = run_hexref({"info", p.string()});
    EXPECT_NE(r.output.find(detail), std::string::npos) << "expected '" << detail << "' in:\n" << r.output;
  }
  void check_files(const std::vector<std::string>& files, const std::string& kind, const std::string& named,
                   const std::vector<std::string>& extra = {"--levels", "3"}) {
    expect_info_fails(files, {kind, named});
    expect_mesh_fails(out_, files, extra, {kind, named});
  }
  fs::path in_, out_;
};

const std::string kTetOff = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

TEST_F(CliBadInput, MissingFileIsUnreadable) {
  const fs::path p = in_ / "no-such-file.off";
  check_files({p.string()}, "unreadable", p.string());
}

TEST_F(CliBadInput, DirectoryIsUnreadable) {
  const fs::path p = in_ / "folder.off";
  fs::create_directory(p);
  check_files({p.string()}, "unreadable", p.string());
}

TEST_F(CliBadInput, EmptyFileAndFileWithoutTrianglesAreEmptyInput) {
  check_text("empty.off", "", "empty-input");
  check_text("zero.off", "OFF\n0 0 0\n", "empty-input");
  check_text("empty.stl", "", "empty-input");
}

TEST_F(CliBadInput, TruncatedOffPlyStl) {
  check_text("short.off", kTetOff.substr(0, kTetOff.find("3 0 1 3")), "truncated");
  check_text("short.ply",
             "ply\nformat ascii 1.0\nelement vertex 4\nproperty double x\nproperty double y\nproperty double z\n"
             "element face 4\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n",
             "truncated");
  // Binary STL: 80-byte header, count 12, but only one 50-byte record.
  std::string stl(80, '\0');
  const uint32_t count = 12;
  stl.append(reinterpret_cast<const char*>(&count), 4);
  stl.append(50, '\0');
  check_text("short.stl", stl, "truncated");
}

TEST_F(CliBadInput, GarbageToken) {
  std::string text = kTetOff;
  text.replace(text.find("0 1 0"), 5, "0 1 x7");
  check_text("garbage.off", text, "garbage");
  // An index out of range is garbage too.
  text = kTetOff;
  text.replace(text.find("3 1 2 3"), 7, "3 1 2 9");
  check_text("index.off", text, "garbage");
}

TEST_F(CliBadInput, UnsupportedInputExtension) { check_text("surface.xyz", kTetOff, "unsupported-format"); }

TEST_F(CliBadInput, NanCoordinate) {
  std::string text = kTetOff;
  text.replace(text.find("0 1 0"), 5, "0 1 nan");
  check_text("nan.off", text, "non-finite-coordinate");
  // A coordinate that overflows a double is infinite in the binary formats' sense too.
  SurfaceMesh m = corner_tet({0, 0, 0}, 1);
  m.vertices[2].y = std::numeric_limits<double>::infinity();
  check_surface("inf.ply", m, "non-finite-coordinate", "vertex 2");
}

TEST_F(CliBadInput, ZeroAreaTriangleInAClosedSurface) {
  // The tetrahedron's bottom face split at the midpoint m of edge ab, closed by the flat triangle (a, m, b):
  // every edge is used twice, consistently, so only the exact zero-area test can refuse it.
  const SurfaceMesh m = make_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.5, 0, 0}},
                                  {{0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {0, 2, 4}, {4, 2, 1}, {0, 4, 1}});
  check_surface("flat.off", m, "degenerate-triangle", "triangle 5 ");
}

TEST_F(CliBadInput, RepeatedIndexIsDegenerate) {
  std::string text = kTetOff;
  text.replace(text.find("4 4 0"), 5, "4 5 0");
  check_text("repeated.off", text + "3 1 1 2\n", "degenerate-triangle");
}

TEST_F(CliBadInput, OpenSurface) {
  SurfaceMesh m = corner_tet({0, 0, 0}, 1);
  m.triangles.pop_back();
  check_surface("open.off", m, "open-surface", "triangle ");
}

TEST_F(CliBadInput, NonManifoldEdge) {
  // Two tetrahedra sharing the edge (0, 1): that edge has four triangles.
  SurfaceMesh m = corner_tet({0, 0, 0}, 1);
  m.vertices.push_back({0, -1, 0});
  m.vertices.push_back({0, 0, -1});
  m.triangles.push_back({0, 1, 4});
  m.triangles.push_back({0, 5, 1});
  m.triangles.push_back({0, 4, 5});
  m.triangles.push_back({1, 5, 4});
  check_surface("edge.off", m, "non-manifold-edge", "edge (0, 1)");
}

TEST_F(CliBadInput, NonManifoldVertexTwoTetrahedraSharingAVertex) {
  SurfaceMesh m = examples::merge({corner_tet({0, 0, 0}, 1), corner_tet({0, 0, 0}, -1)});
  // Weld the second apex onto the first: one vertex, two fans.
  for (Tri& t : m.triangles)
    for (uint32_t& v : t)
      if (v == 4) v = 0;
  m.vertices[4] = {7, 7, 7};  // now unreferenced; the reader drops it
  check_surface("vertex.off", m, "non-manifold-vertex", "vertex 0 ");
}

TEST_F(CliBadInput, ProjectivePlaneIsNonOrientable) {
  // The 6-vertex RP^2 with made-up coordinates. It cannot be embedded, so it also self-intersects; but a
  // non-orientable complex has no sides, so orientability is decided first and is what is reported.
  const SurfaceMesh m = make_mesh({{0, 0, 0}, {1, 0.1, 0.2}, {0.3, 1, 0.1}, {0.2, 0.4, 1}, {-0.7, 0.5, 0.3}, {0.6, -0.8, 0.5}},
                                  {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}, {0, 5, 1},
                                   {1, 2, 4}, {2, 3, 5}, {3, 4, 1}, {4, 5, 2}, {5, 1, 3}});
  check_surface("rp2.off", m, "non-orientable", "triangles ");
}

TEST_F(CliBadInput, SelfIntersectingSurface) {
  SurfaceMesh m = examples::box({0, 0, 0}, {1, 1, 1}, 2);
  int moved = 0;
  for (Vec3& p : m.vertices)
    if (p.x == 0.5 && p.y == 0.5 && p.z == 1) p.z = -0.5, ++moved;  // top centre pushed through the bottom
  ASSERT_EQ(moved, 1);
  check_surface("dented.off", m, "self-intersection", "triangles ");
}

TEST_F(CliBadInput, TwoIntersectingObjects) {
  const fs::path a = in_ / "a.off", b = in_ / "b.off";
  write_surface(a.string(), examples::icosphere({0, 0, 0}, 1, 1));
  write_surface(b.string(), examples::icosphere({0.9, 0.1, 0.05}, 1, 1));
  check_files({a.string(), b.string()}, "objects-intersect", b.string());
  // In one file: the same refusal.
  write_surface((in_ / "both.off").string(),
                examples::merge({examples::icosphere({0, 0, 0}, 1, 1), examples::icosphere({0.9, 0.1, 0.05}, 1, 1)}));
  check_files({(in_ / "both.off").string()}, "objects-intersect", (in_ / "both.off").string());
}

TEST_F(CliBadInput, TwoTouchingObjects) {
  // Boxes sharing the plane x = 1 (touching counts as intersecting: the region between would be empty).
  const fs::path a = in_ / "left.off", b = in_ / "right.off";
  write_surface(a.string(), examples::box({0, 0, 0}, {1, 1, 1}, 1));
  write_surface(b.string(), examples::box({1, 0.25, 0.25}, {2, 0.75, 0.75}, 1));
  check_files({a.string(), b.string()}, "objects-intersect", b.string());
  // Touching in one point only.
  const fs::path c = in_ / "tips.off";
  write_surface(c.string(), examples::merge({corner_tet({0, 0, 0}, 1), corner_tet({0, 0, 0}, -1)}));
  check_files({c.string()}, "objects-intersect", c.string());
}

TEST_F(CliBadInput, ObjectOutsideUserDomain) {
  const fs::path p = in_ / "sphere.off";
  write_surface(p.string(), examples::icosphere({0.5, 0.5, 0.5}, 0.6, 1));
  expect_mesh_fails(out_, {p.string()}, {"--domain", "0,0,0,1,1,1", "--levels", "3"}, {"outside-domain", p.string()});
  // Touching the domain's face is outside too ("strictly inside").
  const fs::path q = in_ / "touching.off";
  write_surface(q.string(), examples::box({0.25, 0.25, 0.25}, {1, 0.75, 0.75}, 1));
  expect_mesh_fails(out_, {q.string()}, {"--domain", "0,0,0,1,1,1", "--levels", "3"}, {"outside-domain", q.string()});
}

// Options: a valid input, a bad option; the option is named.
class CliBadOption : public CliBadInput {};

TEST_F(CliBadOption, EachBadOptionIsRefusedBeforeAnyWork) {
  const fs::path p = in_ / "sphere.off";
  write_surface(p.string(), examples::icosphere({0.013, 0.021, 0.007}, 1, 1));
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--no-such-option"}, "--no-such-option"},
      {{"--levels"}, "--levels"},  // missing value at the end
      {{"--levels", "0"}, "--levels"},
      {{"--levels", "99"}, "--levels"},
      {{"--levels", "3x"}, "--levels"},
      {{"--tolerance", "-1"}, "--tolerance"},
      {{"--tolerance", "0"}, "--tolerance"},
      {{"--tolerance", "abc"}, "--tolerance"},
      {{"--tolerance", "nan"}, "--tolerance"},
      {{"--tolerance", "0.1", "--levels", "3"}, "--tolerance"},
      {{"--split", "foo"}, "--split"},
      {{"--smooth", "-1"}, "--smooth"},
      {{"--merge-angle", "95"}, "--merge-angle"},
      {{"--check", "most"}, "--check"},
      {{"--threads", "0"}, "--threads"},
      {{"--msh-version", "3"}, "--msh-version"},
      {{"--tolerance-rounding", "up"}, "up"},
      {{"--domain", "0,0,0,1,1"}, "domain"},
      {{"--levels", "3", "--levels", "4"}, "--levels"},
  };
  for (const auto& [extra, named] : cases) {
    SCOPED_TRACE(extra.front() + (extra.size() > 1 ? " " + extra[1] : ""));
    expect_mesh_fails(out_, {p.string()}, extra, {"bad-option", named});
  }
}

TEST_F(CliBadOption, UnsupportedOutputExtension) {
  const fs::path p = in_ / "sphere.off";
  write_surface(p.string(), examples::icosphere({0.013, 0.021, 0.007}, 1, 1));
  expect_mesh_fails(out_, {p.string()}, {"--levels", "3"}, {"unsupported-format", (out_ / "mesh.stl").string()}, "mesh.stl");
}

TEST_F(CliBadOption, MeshWithoutOutputOrInput) {
  const fs::path p = in_ / "sphere.off";
  write_surface(p.string(), examples::icosphere({0.013, 0.021, 0.007}, 1, 1));
  CommandResult r = run_hexref({"mesh", p.string()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("[bad-option]"), std::string::npos) << r.output;
  expect_mesh_fails(out_, {}, {}, {"bad-option", "no input"});
}

// An output that cannot be written is refused before meshing: otherwise the outputs written before it (the
// report is written first) would be left behind by a run that exits 2.
TEST_F(CliBadOption, UnwritableOutputsAreRefusedBeforeAnyWork) {
  const fs::path p = in_ / "sphere.off";
  write_surface(p.string(), examples::icosphere({0.013, 0.021, 0.007}, 1, 1));
  const std::string missing = (out_ / "no-such-folder").string();
  const std::string mesh = (out_ / "m.vtu").string(), report = (out_ / "r.json").string(),
                    picture = (out_ / "p.png").string();
  const std::vector<std::pair<std::vector<std::string>, Failure>> cases = {
      {{"-o", missing + "/m.vtu", "--report", report, "--picture", picture}, {"write-failed", missing + "/m.vtu"}},
      {{"-o", mesh, "--report", missing + "/r.json", "--picture", picture}, {"write-failed", missing + "/r.json"}},
      {{"-o", mesh, "--report", report, "--picture", missing + "/p.png"}, {"write-failed", missing + "/p.png"}},
      {{"-o", (out_ / "existing-folder.vtu").string(), "--report", report}, {"write-failed", "existing-folder.vtu"}},
      {{"-o", mesh, "--picture", (out_ / "p.jpg").string()}, {"unsupported-format", "p.jpg"}},
      {{"-o", mesh, "--report", mesh}, {"bad-option", "already an output"}},
  };
  fs::create_directory(out_ / "existing-folder.vtu");
  for (const auto& [outputs, f] : cases) {
    SCOPED_TRACE(f.names);
    std::vector<std::string> args = {"mesh", p.string(), "--levels", "3", "--quiet"};
    args.insert(args.end(), outputs.begin(), outputs.end());
    const CommandResult r = run_hexref(args);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("error [" + f.kind + "]"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(f.names), std::string::npos) << r.output;
    EXPECT_EQ(listing(out_), std::set<std::string>{"existing-folder.vtu"}) << r.output;
    EXPECT_TRUE(fs::is_empty(out_ / "existing-folder.vtu"));
  }
}

// A failing run where the mesh would have been written must not replace an existing mesh, report or picture.
TEST_F(CliBadInput, ExistingOutputsSurviveAFailingRun) {
  const fs::path p = in_ / "open.off";
  SurfaceMesh m = corner_tet({0, 0, 0}, 1);
  m.triangles.pop_back();
  write_surface(p.string(), m);
  for (const char* name : {"report.json", "picture.png"}) write_text(out_ / name, std::string(name) + kSentinel);
  write_text(out_ / "mesh.vtu", kSentinel);
  const CommandResult r = run_hexref({"mesh", p.string(), "-o", (out_ / "mesh.vtu").string(), "--report",
                                      (out_ / "report.json").string(), "--picture", (out_ / "picture.png").string()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(listing(out_), (std::set<std::string>{"mesh.vtu", "report.json", "picture.png"}));
  EXPECT_EQ(read_text(out_ / "mesh.vtu"), kSentinel);
  for (const char* name : {"report.json", "picture.png"}) EXPECT_EQ(read_text(out_ / name), std::string(name) + kSentinel);
}

}  // namespace
}  // namespace hexref::testing
