// Every parallel stage gives the same bytes on the std::thread backend (the one ThreadSanitizer builds use) as on
// TBB: one `hexref mesh --threads 2` with smoothing, optimisation, features and full checks, once per backend
// (HEXREF_PARALLEL_BACKEND), and `hexref check` of the result.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "pipeline/pipeline_support.h"

namespace hexref::testing {
namespace {

namespace fs = std::filesystem;

struct BackendRun {
  std::string mesh, report_without_timings, check_output;
};

BackendRun run_with_backend(const fs::path& dir, const fs::path& in, const std::string& backend) {
  ::setenv("HEXREF_PARALLEL_BACKEND", backend.c_str(), 1);
  const fs::path out = dir / (backend + ".hex");
  MeshRun run = mesh_run({in.string()}, out,
                         {"--levels", "4", "--threads", "2", "--smooth", "3", "--optimise", "2", "--check", "full"});
  const CommandResult check = run_hexref({"check", out.string()});
  ::unsetenv("HEXREF_PARALLEL_BACKEND");
  EXPECT_EQ(run.result.exit_code, 0) << backend << ": " << run.result.output;
  EXPECT_EQ(check.exit_code, 0) << backend << ": " << check.output;
  run.report.erase("timings_s");
  std::string check_output = check.output;  // without the file name, which differs
  const std::string name = out.string();
  for (size_t at; (at = check_output.find(name)) != std::string::npos;) check_output.replace(at, name.size(), "OUT");
  return {read_text(out), run.report.dump(), check_output};
}

TEST(ParallelBackends, StdThreadsAndTbbGiveIdenticalMeshes) {
  const fs::path dir = scratch_dir("parallel-backends");
  // Two objects with sharp features (sharp-box) would be cheaper to mesh but the ellipsoids touch every stage
  // with real work at 4 levels: boundary cells, smoothing moves, optimisation sweeps, interface distances.
  const fs::path in = example_file(dir, "two-ellipsoids");
  const BackendRun with_std = run_with_backend(dir, in, "std-threads");
  ASSERT_FALSE(with_std.mesh.empty());
#ifdef HEXREF_PARALLEL_STD_THREADS
  GTEST_SKIP() << "ThreadSanitizer build: the TBB backend is not run (its reports would be false positives)";
#else
  const BackendRun with_tbb = run_with_backend(dir, in, "tbb");
  EXPECT_TRUE(with_std.mesh == with_tbb.mesh) << "the .hex files differ";
  EXPECT_EQ(with_std.report_without_timings, with_tbb.report_without_timings);
  EXPECT_EQ(with_std.check_output, with_tbb.check_output);
#endif
}

TEST(ParallelBackends, UnknownBackendIsANamedError) {
  const fs::path dir = scratch_dir("parallel-backend-bad");
  const fs::path in = example_file(dir, "icosphere");
  ::setenv("HEXREF_PARALLEL_BACKEND", "openmp", 1);
  const MeshRun run = mesh_run({in.string()}, dir / "out.hex", {"--levels", "3"});
  ::unsetenv("HEXREF_PARALLEL_BACKEND");
  EXPECT_EQ(run.result.exit_code, 2) << run.result.output;
  EXPECT_NE(run.result.output.find("HEXREF_PARALLEL_BACKEND"), std::string::npos) << run.result.output;
  EXPECT_FALSE(fs::exists(dir / "out.hex"));
}

}  // namespace
}  // namespace hexref::testing
