// The shared public test meshes (when present) all read; fandisk has its known triangle count.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/surface_readers.h"
#include "support/test_support.h"

namespace hexref {
namespace {

TEST(SharedMeshes, AllRead) {
  std::filesystem::path dir = hexref::testing::shared_meshes_dir();
  if (dir.empty()) GTEST_SKIP() << "no shared meshes folder";
  int read_count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    std::string ext = entry.path().extension().string();
    if (ext != ".off" && ext != ".obj" && ext != ".stl" && ext != ".ply") continue;
    SCOPED_TRACE(entry.path().string());
    ReadNotes notes;
    SurfaceMesh m = read_surface(entry.path().string(), notes);  // an Error here fails the test
    EXPECT_GT(m.triangles.size(), 0u);
    if (entry.path().filename() == "fandisk.obj") EXPECT_EQ(m.triangles.size(), 12946u);
    ++read_count;
  }
  EXPECT_GT(read_count, 0);
}

}  // namespace
}  // namespace hexref
