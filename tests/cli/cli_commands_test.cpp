// The command surface: version and help succeed, and no command or an unknown one is a usage error.
#include "cli/cli_support.h"
#include "examples/generators.h"

namespace hexref::testing {
namespace {

TEST(CliCommands, VersionAndHelpExitZero) {
  const CommandResult v = run_hexref({"--version"});
  EXPECT_EQ(v.exit_code, 0) << v.output;
  EXPECT_EQ(v.output, std::string("hexref ") + HEXREF_VERSION + "\n");

  const CommandResult h = run_hexref({"--help"});
  EXPECT_EQ(h.exit_code, 0) << h.output;
  for (const char* command : {"info", "mesh", "example", "check", "tet2hex"})
    EXPECT_NE(h.output.find(std::string("  ") + command + " "), std::string::npos) << command;

  const CommandResult m = run_hexref({"mesh", "--help"});
  EXPECT_EQ(m.exit_code, 0) << m.output;
  for (const char* option : {"-o", "--levels", "--tolerance", "--split", "--report", "--picture", "--domain", "--threads"})
    EXPECT_NE(m.output.find(std::string("  ") + option + " "), std::string::npos) << option;

  for (const char* command : {"info", "example"}) {
    const CommandResult r = run_hexref({command, "--help"});
    EXPECT_EQ(r.exit_code, 0) << command << ": " << r.output;
    EXPECT_NE(r.output.find("usage: hexref " + std::string(command)), std::string::npos) << r.output;
  }
}

TEST(CliCommands, NoCommandAndUnknownCommandExitTwo) {
  const CommandResult none = run_hexref({});
  EXPECT_EQ(none.exit_code, 2) << none.output;
  EXPECT_NE(none.output.find("usage: hexref"), std::string::npos) << none.output;

  const CommandResult unknown = run_hexref({"frobnicate"});
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("[bad-option]"), std::string::npos) << unknown.output;
  EXPECT_NE(unknown.output.find("'frobnicate'"), std::string::npos) << unknown.output;
}

TEST(CliCommands, ExampleCommand) {
  const auto dir = scratch_dir("example-cmd");
  const CommandResult list = run_hexref({"example", "--list"});
  EXPECT_EQ(list.exit_code, 0);
  std::string names;
  for (const auto& n : examples::example_names()) names += n + "\n";
  EXPECT_EQ(list.output, names);
  const CommandResult bad = run_hexref({"example", "no-such-example", "-o", (dir / "x.off").string()});
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("[bad-option]"), std::string::npos) << bad.output;
  const CommandResult ext = run_hexref({"example", "torus", "-o", (dir / "x.vtu").string()});
  EXPECT_EQ(ext.exit_code, 2) << ext.output;
  EXPECT_NE(ext.output.find("[unsupported-format]"), std::string::npos) << ext.output;
  EXPECT_TRUE(listing(dir).empty());
  // Every surface format the example command writes reads back as the same object.
  for (const char* e : {".off", ".obj", ".stl", ".ply"}) {
    const auto f = dir / (std::string("torus") + e);
    ASSERT_EQ(run_hexref({"example", "torus", "-o", f.string()}).exit_code, 0) << e;
    const nlohmann::json j = run_json({"info", f.string(), "--json"});
    ASSERT_EQ(j["objects"].size(), 1u) << e;
    EXPECT_EQ(j["objects"][0]["triangles"].get<size_t>(), examples::example("torus").triangles.size()) << e;
    EXPECT_EQ(j["objects"][0]["genus"].get<int>(), 1) << e;
  }
}

}  // namespace
}  // namespace hexref::testing
