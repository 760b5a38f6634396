// SIGINT and SIGTERM stop `hexref mesh` cleanly (exit 130 / 143, nothing at any target path, no temporary left,
// a previous file intact), mid-pipeline and mid-write; SIGKILL while writing never leaves a partial file at the
// target. The runs are polled (CPU time, the temporary appearing), not slept on.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include "reliability/spawn.h"
#include "support/test_support.h"

namespace hexref::testing {
namespace {

namespace fs = std::filesystem;

constexpr const char* kPrevious = "previous mesh, must survive\n";

struct RunFiles {
  fs::path dir, surface, mesh, report, log;
};

RunFiles prepare(const std::string& name, const std::string& mesh_name) {
  RunFiles r;
  r.dir = scratch_dir(name);
  r.surface = r.dir / "sphere.off";
  r.mesh = r.dir / mesh_name;
  r.report = r.dir / "report.json";
  r.log = r.dir / "log.txt";
  EXPECT_EQ(run_hexref({"example", "icosphere", "-o", r.surface.string()}).exit_code, 0);
  write_text(r.mesh, kPrevious);
  return r;
}

std::string temp_of(const fs::path& target, pid_t pid) {
  return (target.parent_path() / ("." + target.filename().string() + ".tmp." + std::to_string(pid))).string();
}

// Everything as before the run: the previous mesh intact, no report, no temporary.
void expect_nothing_written(const RunFiles& r) {
  EXPECT_EQ(read_text(r.mesh), kPrevious);
  EXPECT_EQ(entries(r.dir), (std::vector<std::string>{"log.txt", r.mesh.filename().string(), "sphere.off"}));
}

// A long run (seconds), stopped by `signo` once it has used some CPU (it is then in the pipeline).
void stop_mid_run(int signo, int expected_exit, const std::string& error) {
  RunFiles r = prepare(signo == SIGINT ? "sigint-mid-run" : "sigterm-mid-run", "out.vtu");
  Child c = spawn_hexref({"mesh", r.surface.string(), "-o", r.mesh.string(), "--report", r.report.string(),
                          "--levels", "7"},
                         r.log);
  ASSERT_GT(c.pid, 0);
  const bool mid_run = poll_until(c.pid, [&] { return cpu_seconds(c.pid) >= 0.3; }, 60);
  ASSERT_TRUE(mid_run) << "the run ended before it could be interrupted: " << read_text(r.log);
  ASSERT_EQ(::kill(c.pid, signo), 0);
  EXPECT_EQ(wait_exit_code(c.pid), expected_exit) << read_text(r.log);
  EXPECT_NE(read_text(r.log).find("error [" + error + "]"), std::string::npos) << read_text(r.log);
  expect_nothing_written(r);
}

TEST(Signals, SigintMidRunStopsCleanly) { stop_mid_run(SIGINT, 130, "interrupted"); }
TEST(Signals, SigtermMidRunStopsCleanly) { stop_mid_run(SIGTERM, 143, "terminated"); }

// Starts a run whose mesh write takes a while (11 MB of legacy VTK) and returns once the mesh's temporary exists.
Child start_and_wait_for_write(const RunFiles& r) {
  Child c = spawn_hexref({"mesh", r.surface.string(), "-o", r.mesh.string(), "--report", r.report.string(),
                          "--levels", "6", "--smooth", "0", "--no-features"},
                         r.log);
  EXPECT_GT(c.pid, 0);
  const std::string temp = temp_of(r.mesh, c.pid);
  const bool writing = poll_until(c.pid, [&] { return fs::exists(temp); }, 120);
  EXPECT_TRUE(writing) << "never saw " << temp << ": " << read_text(r.log);
  return c;
}

TEST(Signals, SigintWhileWritingRemovesTheTemporaries) {
  RunFiles r = prepare("sigint-writing", "out.vtk");
  Child c = start_and_wait_for_write(r);
  ASSERT_EQ(::kill(c.pid, SIGINT), 0);
  // The stop is seen at the next buffer flush or, at the latest, before the outputs are renamed together.
  EXPECT_EQ(wait_exit_code(c.pid), 130) << read_text(r.log);
  expect_nothing_written(r);
}

TEST(Signals, SigkillWhileWritingNeverLeavesAPartialTarget) {
  RunFiles r = prepare("sigkill-writing", "out.vtk");
  Child c = start_and_wait_for_write(r);
  ASSERT_EQ(::kill(c.pid, SIGKILL), 0);
  EXPECT_EQ(wait_exit_code(c.pid), 128 + SIGKILL);
  // The temporary may stay (nothing runs after SIGKILL); the target is the previous file, never a partial one.
  EXPECT_EQ(read_text(r.mesh), kPrevious);
  EXPECT_FALSE(fs::exists(r.report));
}

TEST(TimeLimit, StopsCleanlyWithExit3) {
  RunFiles r = prepare("time-limit", "out.vtu");
  const CommandResult res = run_hexref({"mesh", r.surface.string(), "-o", r.mesh.string(), "--report",
                                        r.report.string(), "--levels", "7", "--time-limit", "0.3"});
  EXPECT_EQ(res.exit_code, 3) << res.output;
  EXPECT_NE(res.output.find("error [time-limit]"), std::string::npos) << res.output;
  write_text(r.log, res.output);
  expect_nothing_written(r);
}

TEST(TimeLimit, BadValuesAreRefused) {
  for (const char* v : {"0", "-1", "abc", "nan"}) {
    const CommandResult res = run_hexref({"mesh", "x.off", "-o", "x.vtu", "--time-limit", v});
    EXPECT_EQ(res.exit_code, 2) << v << ": " << res.output;
    EXPECT_NE(res.output.find("--time-limit"), std::string::npos) << res.output;
  }
}

}  // namespace
}  // namespace hexref::testing
