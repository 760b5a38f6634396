// Shared helpers for the hex-mesh I/O tests: mesh builders, exact comparison, expecting a named error.
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string>

#include "core/error.h"
#include "core/hex_mesh.h"
#include "io/hex_mesh_io.h"

namespace hexref::testing {

// An n x n x n grid of (slightly perturbed) cubes in VTK order, with region (i+j+k)%3 and level (7i+j)%4.
// Coordinates are chosen to need all 17 digits (thirds, tiny offsets, a negative zero, a subnormal).
inline HexMesh grid_mesh(int n, bool tags = true) {
  HexMesh m;
  auto id = [n](int i, int j, int k) { return uint32_t((k * (n + 1) + j) * (n + 1) + i); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        m.vertices.push_back({i / 3.0 + 1e-9 * std::sin(i + 2.0 * j), j * 0.1 - 1e-12 * k, k / 7.0 + 1e-300 * i});
  m.vertices[0].x = -0.0;
  m.vertices[0].y = 4.9e-324;  // the smallest subnormal
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        m.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k), id(i, j, k + 1),
                           id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)});
        if (tags) {
          m.region.push_back((i + j + k) % 3);
          m.level.push_back((7 * i + j) % 4);
        }
      }
  return m;
}

// A grid with a few hanging nodes of both kinds (I/O does not check geometry, only indices).
inline HexMesh hanging_mesh() {
  HexMesh m = grid_mesh(2);
  m.hanging.push_back({4, 2, {3, 5, 0, 0}});
  m.hanging.push_back({13, 4, {1, 7, 19, 25}});
  m.hanging.push_back({26, 2, {0, 1, 0, 0}});
  return m;
}

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

inline void expect_same_mesh(const HexMesh& want, const HexMesh& got, const std::string& what) {
  ASSERT_EQ(want.vertices.size(), got.vertices.size()) << what;
  for (size_t i = 0; i < want.vertices.size(); ++i)
    for (int k = 0; k < 3; ++k)
      ASSERT_TRUE(same_bits(want.vertices[i][k], got.vertices[i][k]))
          << what << ": vertex " << i << "[" << k << "] " << want.vertices[i][k] << " vs " << got.vertices[i][k];
  ASSERT_EQ(want.hexes, got.hexes) << what;
  EXPECT_EQ(want.region, got.region) << what;
  EXPECT_EQ(want.level, got.level) << what;
  ASSERT_EQ(want.hanging.size(), got.hanging.size()) << what;
  for (size_t i = 0; i < want.hanging.size(); ++i) {
    EXPECT_EQ(want.hanging[i].vertex, got.hanging[i].vertex) << what;
    ASSERT_EQ(want.hanging[i].kind, got.hanging[i].kind) << what;
    for (int k = 0; k < want.hanging[i].kind; ++k) EXPECT_EQ(want.hanging[i].masters[k], got.hanging[i].masters[k]) << what;
  }
}

// Runs `f`, which must throw hexref::Error of `kind`; returns the error (for message / element checks).
inline Error expect_error(ErrorKind kind, const std::function<void()>& f, const std::string& what) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(error_kind_name(kind), std::string(error_kind_name(e.kind()))) << what << ": " << e.what();
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": not a hexref::Error: " << e.what();
    return Error(ErrorKind::InvariantViolated, "wrong exception");
  }
  ADD_FAILURE() << what << ": no error";
  return Error(ErrorKind::InvariantViolated, "no error");
}

// Python scripts of the cross-reading tests run with Debian's interpreter, which has python3-meshio / python3-vtk9.
inline constexpr const char* kPython = "/usr/bin/python3";

inline bool have_python_module(const std::string& module) {
  return std::system((std::string(kPython) + " -c 'import " + module + "' >/dev/null 2>&1").c_str()) == 0;
}

// Runs a python script with arguments; returns stdout+stderr, fails the test on a non-zero exit.
inline std::string run_python(const std::filesystem::path& dir, const std::string& script,
                              const std::vector<std::string>& args) {
  std::filesystem::path file = dir / "script.py";
  {
    std::FILE* f = std::fopen(file.c_str(), "w");
    if (f) std::fputs(script.c_str(), f), std::fclose(f);
  }
  std::string cmd = std::string(kPython) + " '" + file.string() + "'";
  for (const auto& a : args) cmd += " '" + a + "'";
  cmd += " 2>&1";
  std::string out;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return out;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
  int status = ::pclose(pipe);
  EXPECT_EQ(status, 0) << cmd << "\n" << out;
  return out;
}

inline std::vector<std::string> folder_entries(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace hexref::testing
