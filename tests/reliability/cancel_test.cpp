// Cooperative cancellation (core/cancel.h) and outputs committed together (io/atomic_file.h CommitGroup).
#include <gtest/gtest.h>

#include "core/cancel.h"
#include "core/error.h"
#include "examples/generators.h"
#include "input/domain.h"
#include "input/load_input.h"
#include "io/atomic_file.h"
#include "io/hex_mesh_io.h"
#include "pipeline/mesh_pipeline.h"
#include "reliability/spawn.h"
#include "support/test_support.h"

namespace hexref::testing {
namespace {

namespace fs = std::filesystem;

struct ClearStop {
  ~ClearStop() { clear_stop_request(); }
};

ErrorKind kind_of_stop() {
  try {
    check_cancelled();
  } catch (const Error& e) {
    return e.kind();
  }
  return ErrorKind::InvariantViolated;  // "did not throw"
}

TEST(Cancel, EachRequestBecomesItsNamedErrorAndExitCode) {
  ClearStop clear;
  EXPECT_NO_THROW(check_cancelled());
  request_stop(StopRequest::Interrupt);
  EXPECT_EQ(kind_of_stop(), ErrorKind::Interrupted);
  EXPECT_EQ(exit_code_for(ErrorKind::Interrupted), 130);
  request_stop(StopRequest::Terminate);  // the first request wins
  EXPECT_EQ(kind_of_stop(), ErrorKind::Interrupted);
  clear_stop_request();
  request_stop(StopRequest::Terminate);
  EXPECT_EQ(kind_of_stop(), ErrorKind::Terminated);
  EXPECT_EQ(exit_code_for(ErrorKind::Terminated), 143);
  clear_stop_request();
  request_stop(StopRequest::TimeLimit);
  EXPECT_EQ(kind_of_stop(), ErrorKind::TimeLimit);
  EXPECT_EQ(exit_code_for(ErrorKind::TimeLimit), 3);
}

TEST(Cancel, ThePipelineStopsAtItsCancellationPoints) {
  ClearStop clear;
  std::vector<std::pair<std::string, SurfaceMesh>> files;
  files.emplace_back("s.off", examples::icosphere({0, 0, 0}, 1, 2));
  const LoadedInput in = prepare_objects(std::move(files));
  const PipelineInput pin = make_pipeline_input(in, cube_around(domain_from_margin(in.objects, 0.1)));
  MeshOptions o;
  o.levels = 4;
  int stages = 0;
  // The stop arrives during the second stage; the pipeline must not reach a third.
  try {
    (void)run_mesh_pipeline(pin, o, [&](const std::string&) {
      if (++stages == 2) request_stop(StopRequest::Interrupt);
    });
    ADD_FAILURE() << "the pipeline ignored the stop";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Interrupted);
  }
  EXPECT_EQ(stages, 2);
}

TEST(Cancel, TheTimeLimitAlarmRequestsAStop) {
  ClearStop clear;
  arm_time_limit(0.01);
  const pid_t self = ::getpid();
  const bool stopped = poll_until(self, [] { return stop_request() == StopRequest::TimeLimit; }, 10);
  arm_time_limit(0);
  EXPECT_TRUE(stopped);
}

TEST(CommitGroup, NothingAppearsUntilTheGroupCommits) {
  const fs::path dir = scratch_dir("commit-group");
  const std::string a = (dir / "a.txt").string(), b = (dir / "b.hex").string();
  write_text(a, "old a");
  {
    CommitGroup group;
    write_file_atomically(a, [](std::FILE* f) { std::fputs("new a", f); });
    write_file_atomically(b, [](std::FILE* f) { std::fputs("new b", f); });
    EXPECT_EQ(read_text(a), "old a");
    EXPECT_FALSE(fs::exists(b));
    group.commit();
  }
  EXPECT_EQ(read_text(a), "new a");
  EXPECT_EQ(read_text(b), "new b");
  EXPECT_EQ(entries(dir), (std::vector<std::string>{"a.txt", "b.hex"}));
}

TEST(CommitGroup, AnErrorOrAStopBeforeCommitLeavesEveryTargetAsItWas) {
  ClearStop clear;
  const fs::path dir = scratch_dir("commit-group-abort");
  const std::string a = (dir / "a.txt").string(), b = (dir / "b.txt").string();
  write_text(a, "old a");
  try {
    CommitGroup group;
    write_file_atomically(a, [](std::FILE* f) { std::fputs("new a", f); });
    write_file_atomically(b, [](std::FILE* f) {
      std::fputs("half of b", f);
      throw Error(ErrorKind::WriteFailed, "disk full");
    });
    group.commit();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::WriteFailed);
  }
  EXPECT_EQ(read_text(a), "old a");
  EXPECT_EQ(entries(dir), std::vector<std::string>{"a.txt"});
  try {
    CommitGroup group;
    write_file_atomically(a, [](std::FILE* f) { std::fputs("new a", f); });
    request_stop(StopRequest::Terminate);  // after the writes, before the commit
    group.commit();
    ADD_FAILURE() << "commit ignored the stop";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Terminated);
  }
  EXPECT_EQ(read_text(a), "old a");
  EXPECT_EQ(entries(dir), std::vector<std::string>{"a.txt"});
}

TEST(CommitGroup, AStopWhileWritingAMeshRemovesItsTemporary) {
  ClearStop clear;
  const fs::path dir = scratch_dir("commit-group-mesh");
  HexMesh m;
  for (int i = 0; i < 40000; ++i) m.vertices.push_back({double(i), 0, 0});  // several buffer flushes of text
  request_stop(StopRequest::Interrupt);
  EXPECT_THROW(write_hex_mesh((dir / "m.vtk").string(), m), Error);
  EXPECT_TRUE(entries(dir).empty());
}

}  // namespace
}  // namespace hexref::testing
