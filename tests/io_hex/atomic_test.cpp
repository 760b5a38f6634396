// Atomic writing: failures leave the target byte-identical and no temporary behind.
#include <stdexcept>

#include "io/atomic_file.h"
#include "io_hex/io_hex_support.h"
#include "support/test_support.h"

namespace hexref::testing {
namespace {

TEST(AtomicFile, WritesAndReplaces) {
  auto dir = scratch_dir("atomic-ok");
  std::string path = (dir / "out.txt").string();
  write_file_atomically(path, [](std::FILE* f) { std::fputs("first", f); });
  write_file_atomically(path, [](std::FILE* f) { std::fputs("second", f); });
  EXPECT_EQ(read_text(path), "second");
  EXPECT_EQ(folder_entries(dir), std::vector<std::string>{"out.txt"});
}

TEST(AtomicFile, ThrowingWriterLeavesTargetUntouched) {
  auto dir = scratch_dir("atomic-throw");
  std::string path = (dir / "out.txt").string();
  write_text(path, "original bytes\n");
  EXPECT_THROW(write_file_atomically(path,
                                     [](std::FILE* f) {
                                       std::fputs("partial", f);
                                       throw std::runtime_error("writer failed");
                                     }),
               std::runtime_error);
  EXPECT_EQ(read_text(path), "original bytes\n");
  EXPECT_EQ(folder_entries(dir), std::vector<std::string>{"out.txt"});
}

TEST(AtomicFile, HexrefErrorFromWriterPropagates) {
  auto dir = scratch_dir("atomic-error");
  std::string path = (dir / "out.txt").string();
  expect_error(ErrorKind::InvariantViolated,
               [&] { write_file_atomically(path, [](std::FILE*) { throw Error(ErrorKind::InvariantViolated, "x"); }); },
               "writer's Error");
  EXPECT_TRUE(folder_entries(dir).empty());
}

TEST(AtomicFile, MissingFolderIsWriteFailed) {
  auto dir = scratch_dir("atomic-missing");
  std::string path = (dir / "no" / "such" / "out.vtu").string();
  Error e = expect_error(ErrorKind::WriteFailed, [&] { write_file_atomically(path, [](std::FILE*) {}); }, "missing folder");
  EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  expect_error(ErrorKind::WriteFailed, [&] { write_hex_mesh(path, grid_mesh(1)); }, "write_hex_mesh into missing folder");
  EXPECT_TRUE(folder_entries(dir).empty());
}

TEST(AtomicFile, TargetIsAFolderIsWriteFailed) {
  auto dir = scratch_dir("atomic-folder");
  std::filesystem::create_directory(dir / "target.vtu");
  expect_error(ErrorKind::WriteFailed, [&] { write_hex_mesh((dir / "target.vtu").string(), grid_mesh(1)); }, "onto folder");
  EXPECT_EQ(folder_entries(dir), std::vector<std::string>{"target.vtu"});
}

TEST(AtomicFile, TempNameIsHiddenInSameFolder) {
  EXPECT_EQ(atomic_temp_path("/a/b/mesh.vtu"), "/a/b/.mesh.vtu.tmp." + std::to_string(::getpid()));
  EXPECT_EQ(atomic_temp_path("mesh.vtu"), ".mesh.vtu.tmp." + std::to_string(::getpid()));
}

TEST(HexWrite, InvalidMeshIsRefusedAndNothingIsWritten) {
  auto dir = scratch_dir("write-invalid");
  for (const char* ext : {"hex", "vtu", "vtk", "msh", "inp", "mesh"}) {
    std::string path = (dir / (std::string("m.") + ext)).string();
    write_text(path, "keep me");
    HexMesh bad_index = grid_mesh(1);
    bad_index.hexes[0][3] = 99;
    Error e = expect_error(ErrorKind::InvariantViolated, [&] { write_hex_mesh(path, bad_index); }, ext);
    EXPECT_EQ(e.elements(), std::vector<int64_t>{0}) << ext;
    HexMesh nan = grid_mesh(1);
    nan.vertices[2].y = std::nan("");
    expect_error(ErrorKind::InvariantViolated, [&] { write_hex_mesh(path, nan); }, ext);
    HexMesh bad_region = grid_mesh(1);
    bad_region.region.push_back(1);
    expect_error(ErrorKind::InvariantViolated, [&] { write_hex_mesh(path, bad_region); }, ext);
    HexMesh bad_hanging = hanging_mesh();
    bad_hanging.hanging[1].masters[3] = 1000;
    expect_error(ErrorKind::InvariantViolated, [&] { write_hex_mesh(path, bad_hanging); }, ext);
    EXPECT_EQ(read_text(path), "keep me") << ext;
  }
  EXPECT_EQ(folder_entries(dir).size(), 6u);
}

TEST(HexWrite, MeshAndSidecarAreBothKeptWhenWriteFails) {
  auto dir = scratch_dir("write-sidecar-fail");
  std::string path = (dir / "m.vtk").string();
  write_hex_mesh(path, hanging_mesh());
  std::string mesh_before = read_text(path), side_before = read_text(path + ".hanging.txt");
  HexMesh bad = hanging_mesh();
  bad.hexes[3][0] = 12345;
  expect_error(ErrorKind::InvariantViolated, [&] { write_hex_mesh(path, bad); }, "bad mesh");
  EXPECT_EQ(read_text(path), mesh_before);
  EXPECT_EQ(read_text(path + ".hanging.txt"), side_before);
  EXPECT_EQ(folder_entries(dir).size(), 2u);
}

}  // namespace
}  // namespace hexref::testing
