// The installed package's smoke test (tests/package/consumer_test.cmake): a 2x2x2 block of unit hexes made in code
// passes the oracle; the same block with one hex turned inside out fails I-JAC; an octahedron meshed by hexref passes
// the oracle with its surface. C++17, only <hexref/hexref.h>. Exit 0 when every verdict is the expected one.
#include <hexref/hexref.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <utility>

namespace api = hexref::api;

namespace {

int failures = 0;

void expect(bool ok, const std::string& what) {
  std::printf("%s: %s\n", ok ? "ok" : "FAILED", what.c_str());
  if (!ok) ++failures;
}

// (n+1)^3 grid points, n^3 unit hexes in VTK order.
api::HexMesh block(int n) {
  api::HexMesh m;
  auto id = [n](int i, int j, int k) { return std::int64_t(i + (n + 1) * (j + (n + 1) * k)); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) m.points.push_back({double(i), double(j), double(k)});
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        m.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k), id(i, j, k + 1),
                           id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)});
  return m;
}

const api::InvariantVerdict* verdict(const api::CheckReport& r, const std::string& id) {
  for (const auto& v : r.invariants)
    if (v.id == id) return &v;
  return nullptr;
}

api::Surface octahedron() {
  api::Surface s;
  s.name = "octahedron";
  s.points = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  s.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  return s;
}

}  // namespace

int main() {
  expect(std::strcmp(api::version(), HEXREF_VERSION_STRING) == 0,
         std::string("library ") + api::version() + " matches the headers' " + HEXREF_VERSION_STRING);

  const api::CheckReport good = api::check(block(2));
  expect(good.ok, "a 2x2x2 block passes the oracle");
  expect(good.json.find("\"ok\": true") != std::string::npos, "its JSON report says ok");

  api::HexMesh bad = block(2);
  api::Hex& h = bad.hexes[3];
  for (int k = 0; k < 4; ++k) std::swap(h[k], h[k + 4]);  // front and far faces exchanged: inside out
  const api::CheckReport inverted = api::check(bad);
  const api::InvariantVerdict* jac = verdict(inverted, "I-JAC");
  expect(!inverted.ok, "the block with an inverted hex fails the oracle");
  expect(jac && jac->fails && jac->violations == 1, "I-JAC names exactly one hex");

  bool refused = false;
  try {
    api::HexMesh garbage = block(1);
    garbage.hexes[0][0] = -1;
    api::check(garbage);
  } catch (const api::Error& e) {
    refused = e.kind() == "garbage";
  }
  expect(refused, "a negative vertex index is refused as garbage");

  api::MeshOptions options;
  options.levels = 3;
  options.smooth = 2;
  const api::MeshOutput meshed = api::mesh({octahedron()}, options);
  expect(meshed.ok && !meshed.mesh.hexes.empty(), "hexref meshes an octahedron (" +
                                                      std::to_string(meshed.mesh.hexes.size()) + " hexes)");
  expect(meshed.mesh.regions.size() == meshed.mesh.hexes.size(), "every hex has a region");
  const api::CheckReport conforms = api::check(meshed.mesh, {octahedron()});
  expect(conforms.ok, "its mesh passes the oracle against the octahedron");
  return failures == 0 ? 0 : 1;
}
