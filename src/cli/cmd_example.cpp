#include <cstdio>

#include "cli/args.h"
#include "cli/commands.h"
#include "core/error.h"
#include "examples/generators.h"
#include "io/surface_writers.h"

namespace hexref::cli {

namespace {
const std::vector<OptionSpec> kExampleOptions = {
    {"-o", true, "output surface file (.off .obj .stl .ply)"},
    {"--list", false, "list the bundled examples"},
    {"--help", false, "this help"},
};
}  // namespace

int cmd_example(const std::vector<std::string>& argv) {
  const Args args(argv, kExampleOptions);
  if (args.has("--help")) {
    std::fputs(help_text("hexref example NAME -o FILE", kExampleOptions).c_str(), stdout);
    return 0;
  }
  if (args.has("--list")) {
    for (const auto& n : examples::example_names()) std::printf("%s\n", n.c_str());
    return 0;
  }
  if (args.positional().size() != 1) throw Error(ErrorKind::BadOption, "hexref example takes one NAME");
  if (!args.has("-o")) throw Error(ErrorKind::BadOption, "hexref example needs -o FILE");
  write_surface(*args.value("-o"), examples::example(args.positional()[0]));
  return 0;
}

}  // namespace hexref::cli
