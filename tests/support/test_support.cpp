#include "support/test_support.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace hexref::testing {

std::filesystem::path source_dir() { return HEXREF_SOURCE_DIR; }

std::filesystem::path shared_meshes_dir() {
  // HEXREF_SHARED_DATA=0 runs the suites as on a fresh clone (CI), e.g. to measure what CI runs.
  if (const char* use = std::getenv("HEXREF_SHARED_DATA"); use && std::string(use) == "0") return {};
  std::filesystem::path p = source_dir().parent_path() / "shared" / "data" / "meshes";
  return std::filesystem::is_directory(p) ? p : std::filesystem::path();
}

std::filesystem::path scratch_dir(const std::string& name) {
  std::filesystem::path p = std::filesystem::temp_directory_path() /
                            ("hexref-test-" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

static std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

CommandResult run_hexref(const std::vector<std::string>& args) {
  std::string cmd = shell_quote(HEXREF_BINARY);
  for (const auto& a : args) cmd += " " + shell_quote(a);
  cmd += " 2>&1";
  CommandResult result;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return result;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) result.output.append(buf, n);
  int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

}  // namespace hexref::testing
