// Benchmark of the hex certificate (not a test): reads hex meshes and times, on one thread, the exact corner
// test, hex_certified_valid and the full certify_hex over every hex. Prints one markdown row per mesh.
// Usage: bench_certificate MESH...   (tools/bench-certificate makes the meshes and prints the table)
#include <chrono>
#include <cstdio>
#include <exception>

#include "exact/hex_validity.h"
#include "io/hex_mesh_io.h"
#include "quality/jacobian.h"

namespace {

template <class F>
double seconds_of(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace hexref;
  std::printf("| mesh | hexes | corners Mhex/s | certified_valid Mhex/s | certify_hex Mhex/s | centre bound Mhex/s | centre bound decides | not valid | invalid inside | exact fallbacks | sub-cubes/hex |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (int i = 1; i < argc; ++i) {
    try {
      const HexMesh mesh = read_hex_mesh(argv[i]);
      const size_t n = mesh.hexes.size();
      std::vector<HexPoints> hexes(n);
      for (size_t e = 0; e < n; ++e) hexes[e] = hex_points(mesh, e);
      int64_t corners = 0, centre = 0, valid = 0, not_valid = 0, inside = 0, fallbacks = 0, cubes = 0;
      const double t_corners = seconds_of([&] { for (const auto& x : hexes) corners += corners_positive_exact(x); });
      const double t_valid = seconds_of([&] { for (const auto& x : hexes) valid += exact::hex_certified_valid(x); });
      const double t_centre =
          seconds_of([&] { for (const auto& x : hexes) centre += exact::centre_bound_proves_valid(x); });
      const double t_full = seconds_of([&] {
        for (const auto& x : hexes) {
          const exact::HexCertificate c = exact::certify_hex(x);
          not_valid += c.validity != exact::HexValidity::Valid;
          inside += c.validity == exact::HexValidity::InvalidInterior;
          fallbacks += c.exact_fallback;
          cubes += c.cubes;
        }
      });
      std::printf("| %s | %zu | %.2f | %.2f | %.2f | %.2f | %.1f %% | %lld | %lld | %lld | %.3f |\n", argv[i], n,
                  n / t_corners / 1e6, n / t_valid / 1e6, n / t_full / 1e6, n / t_centre / 1e6,
                  n ? 100.0 * centre / n : 0.0, (long long)not_valid, (long long)inside, (long long)fallbacks,
                  n ? double(cubes) / n : 0.0);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: %s\n", argv[i], e.what());
      return 2;
    }
  }
  return 0;
}
