// hexref: the command-line front end (thin: parsing, printing, exit codes). Exit codes: 0 ok, 1 an invariant
// does not hold, 2 bad input or usage, 3 refused for resources.
#include <cstdio>
#include <new>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/terminal_progress.h"
#include "core/error.h"

namespace {

const char* kUsage =
    "usage: hexref <command> [options]\n\n"
    "commands:\n"
    "  info FILE... [--json]          objects, genus, exact volume, validation and repairs\n"
    "  mesh FILE... -o OUT [options]  the all-hex mesh of the domain box (see hexref mesh --help)\n"
    "  example NAME -o FILE           write a bundled example surface (hexref example --list)\n"
    "  check MESH [--surface F...]    the invariants of any hex mesh (the oracle)\n"
    "  tet2hex FILE... -o OUT         the TetGen tet-to-hex baseline (S89)\n"
    "  compare A B [--surface F...]   two hex meshes of the same input side by side\n\n"
    "  --version, --help\n";

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  const std::string command = args.front();
  args.erase(args.begin());
  const hexref::cli::TerminalProgress progress_line(args);  // stages' progress, on a terminal only
  try {
    if (command == "--version" || command == "version") {
      std::printf("hexref %s\n", HEXREF_VERSION);
      return 0;
    }
    if (command == "--help" || command == "help" || command == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (command == "info") return hexref::cli::cmd_info(args);
    if (command == "mesh") return hexref::cli::cmd_mesh(args);
    if (command == "example") return hexref::cli::cmd_example(args);
    if (command == "check") return hexref::cli::cmd_check(args);
    if (command == "tet2hex") return hexref::cli::cmd_tet2hex(args);
    if (command == "compare") return hexref::cli::cmd_compare(args);
    std::fprintf(stderr, "hexref: error [bad-option]: unknown command '%s'\n\n%s", command.c_str(), kUsage);
    return 2;
  } catch (const hexref::Error& e) {
    std::fprintf(stderr, "hexref: error [%s]: %s\n", hexref::error_kind_name(e.kind()), e.what());
    return e.exit_code();
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "hexref: error [resource-limit]: out of memory\n");
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hexref: internal error: %s\n", e.what());
    return 1;
  }
}
