// Helpers for the CLI tests: small surfaces written to real files, folder listings, JSON from `hexref`.
#pragma once
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/surface.h"
#include "io/surface_writers.h"
#include "support/test_support.h"

namespace hexref::testing {

inline SurfaceMesh make_mesh(std::vector<Vec3> v, std::vector<Tri> t) { return SurfaceMesh{std::move(v), std::move(t)}; }

// Outward unit-corner tetrahedron scaled by s around `o` (s < 0 mirrors it; orientation is then fixed up).
inline SurfaceMesh corner_tet(Vec3 o, double s) {
  SurfaceMesh m = make_mesh({o, o + Vec3{s, 0, 0}, o + Vec3{0, s, 0}, o + Vec3{0, 0, s}},
                            {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}});
  if (s < 0)  // a mirror image reverses orientation
    for (Tri& t : m.triangles) std::swap(t[1], t[2]);
  return m;
}

// Every name in a folder (hidden temporaries included).
inline std::set<std::string> listing(const std::filesystem::path& dir) {
  std::set<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

// The JSON a successful `hexref ... --json` printed (stdout only holds it on success).
inline nlohmann::json run_json(const std::vector<std::string>& args) {
  const CommandResult r = run_hexref(args);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  try {
    return nlohmann::json::parse(r.output);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not JSON (" << e.what() << "):\n" << r.output.substr(0, 2000);
    return nlohmann::json::object();
  }
}

// A GMP rational "p/q" or "p" as long double (both parts fit a long double's range for these inputs).
inline long double rational_to_ld(const std::string& s) {
  const size_t slash = s.find('/');
  const long double p = std::strtold(s.substr(0, slash).c_str(), nullptr);
  return slash == std::string::npos ? p : p / std::strtold(s.substr(slash + 1).c_str(), nullptr);
}

}  // namespace hexref::testing
