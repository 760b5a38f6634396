// The mesh as written is the mesh that was checked: every writer, on meshes with awkward coordinates (1e-16
// beside 1, 17-digit mantissas, negative zero, 1e+100 and 1e-100 scales), gives a file that read back passes
// the same invariants (check_mesh, the checker of `hexref check`) as the mesh in memory. .inp rounds what does
// not fit CalculiX's 20 characters, and refuses where the rounding would break a hex.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <random>
#include <sstream>

#include "core/error.h"
#include "invariants/check_mesh.h"
#include "io/hex_mesh_io.h"
#include "support/test_support.h"

namespace hexref::testing {
namespace {

// One coarse hex beside 8 fine ones (a 2:1 face with 4 edge and 1 face hanging node), the box spanned by
// xs/ys/zs (3 values each: low, the coarse/fine interface, high), every coordinate as `scale` times the given
// value. The fine block's centre vertex is nudged by a long-mantissa offset so that not every hex is a box.
HexMesh two_to_one(std::array<double, 3> xs, std::array<double, 2> ys, std::array<double, 2> zs, double scale) {
  HexMesh m;
  for (double* v : {&xs[0], &xs[1], &xs[2], &ys[0], &ys[1], &zs[0], &zs[1]}) *v *= scale;
  const double xm = 0.5 * (xs[1] + xs[2]), ym = 0.5 * (ys[0] + ys[1]), zm = 0.5 * (zs[0] + zs[1]);
  const std::array<double, 3> X = {xs[1], xm, xs[2]}, Y = {ys[0], ym, ys[1]}, Z = {zs[0], zm, zs[1]};
  auto fine = [&](int i, int j, int k) { return uint32_t((k * 3 + j) * 3 + i); };
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) m.vertices.push_back({X[size_t(i)], Y[size_t(j)], Z[size_t(k)]});
  m.vertices[fine(1, 1, 1)] += Vec3{1.2345678901234567e-3, -7.654321098765432e-4, 3.0000000000000004e-4} * (xs[2] - xs[1]);
  const uint32_t c0 = uint32_t(m.vertices.size());  // the coarse hex's 4 corners at x = xs[0]
  for (double z : {zs[0], zs[1]})
    for (double y : {ys[0], ys[1]}) m.vertices.push_back({xs[0], y, z});
  auto coarse = [&](int j, int k) { return c0 + uint32_t(k * 2 + j); };
  m.hexes.push_back({coarse(0, 0), fine(0, 0, 0), fine(0, 2, 0), coarse(1, 0), coarse(0, 1), fine(0, 0, 2), fine(0, 2, 2), coarse(1, 1)});
  m.region.push_back(0);
  m.level.push_back(1);
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) {
        m.hexes.push_back({fine(i, j, k), fine(i + 1, j, k), fine(i + 1, j + 1, k), fine(i, j + 1, k), fine(i, j, k + 1),
                           fine(i + 1, j, k + 1), fine(i + 1, j + 1, k + 1), fine(i, j + 1, k + 1)});
        m.region.push_back(1 + (i + j + k) % 2);
        m.level.push_back(2);
      }
  // Hanging on the coarse face x = xs[1]: its 4 edge midpoints and its centre.
  const uint32_t a = fine(0, 0, 0), b = fine(0, 2, 0), c = fine(0, 2, 2), d = fine(0, 0, 2);
  m.hanging.push_back({fine(0, 1, 0), 2, {a, b, 0, 0}});
  m.hanging.push_back({fine(0, 2, 1), 2, {b, c, 0, 0}});
  m.hanging.push_back({fine(0, 1, 2), 2, {c, d, 0, 0}});
  m.hanging.push_back({fine(0, 0, 1), 2, {d, a, 0, 0}});
  m.hanging.push_back({fine(0, 1, 1), 4, {a, b, c, d}});
  return m;
}

struct Awkward {
  const char* name;
  HexMesh mesh;
};

std::vector<Awkward> awkward_meshes() {
  return {
      // The node: 1.0408340855860843e-16 (22 characters) beside 1; -0; 17-digit values; a 1e-300 offset.
      {"tiny-beside-one", two_to_one({-0.0, 1.0408340855860843e-16, 1.0000000000000002}, {-1.2345678901234567e-05, 0.70000000000000007},
                                     {-0.012345678901234567, 3.3333333333333335 + 1e-300}, 1)},
      {"huge", two_to_one({-3.0000000000000004, -1.2345678901234567, 2.7182818284590451}, {-0.33333333333333331, 1.4142135623730951},
                          {-2.2250738585072014, 0.99999999999999989}, 1.2345678901234567e+100)},
      {"minute", two_to_one({-3.0000000000000004, -1.2345678901234567, 2.7182818284590451}, {-0.33333333333333331, 1.4142135623730951},
                            {-2.2250738585072014, 0.99999999999999989}, 9.8765432109876543e-101)},
  };
}

struct Writer {
  const char* ext;
  int msh_version;
};
const Writer kWriters[] = {{"vtu", 41}, {"vtk", 41}, {"msh", 41}, {"msh", 22}, {"inp", 41}, {"mesh", 41}, {"hex", 41}};

std::string label(const Writer& w) { return std::string(w.ext) + (std::string(w.ext) == "msh" ? std::to_string(w.msh_version) : ""); }

// Invariant id -> holds, for comparing verdicts.
std::vector<std::pair<std::string, bool>> verdicts(const HexMesh& m) {
  std::vector<std::pair<std::string, bool>> v;
  for (const InvariantReport& r : check_mesh(m, nullptr, CheckMeshOptions{}).invariants) v.push_back({r.id, r.ok()});
  return v;
}

std::string failures(const HexMesh& m) {
  std::string s;
  for (const InvariantReport& r : check_mesh(m, nullptr, CheckMeshOptions{}).invariants)
    if (!r.ok()) s += r.id + ": " + (r.examples.empty() ? r.description : r.examples[0].detail) + "\n";
  return s;
}

TEST(WrittenCoordinates, EveryWriterPassesTheSameInvariantsReadBack) {
  for (const Awkward& a : awkward_meshes()) {
    SCOPED_TRACE(a.name);
    const auto want = verdicts(a.mesh);
    ASSERT_EQ(failures(a.mesh), "") << "the test mesh itself must pass";
    ASSERT_GE(want.size(), 5u);  // I-HEXV, I-JAC, I-DUP, I-UNREF, conformity, volume, I-HANG
    for (const Writer& w : kWriters) {
      SCOPED_TRACE(label(w));
      const auto dir = scratch_dir(std::string("written-") + a.name + "-" + label(w));
      const std::string path = (dir / ("m." + std::string(w.ext))).string();
      HexWriteOptions o;
      o.msh_version = w.msh_version;
      write_hex_mesh(path, a.mesh, o);
      const HexMesh back = read_hex_mesh(path);
      ASSERT_EQ(back.hexes, a.mesh.hexes);
      ASSERT_EQ(back.hanging.size(), a.mesh.hanging.size());
      EXPECT_EQ(verdicts(back), want) << failures(back);
      // Every writer but .inp keeps every bit; .inp keeps 13 significant digits at least.
      for (size_t i = 0; i < back.vertices.size(); ++i)
        for (int k = 0; k < 3; ++k) {
          const double x = a.mesh.vertices[i][k], y = back.vertices[i][k];
          if (std::string(w.ext) == "inp") EXPECT_LE(std::abs(x - y), 5e-13 * std::abs(x)) << i << " " << k;
          else EXPECT_EQ(std::memcmp(&x, &y, sizeof x), 0) << i << " " << k << ": " << x << " read back as " << y;
        }
    }
  }
}

// Every real on an .inp data line is at most 20 characters (CalculiX's field width).
TEST(WrittenCoordinates, InpFieldsFitTwentyCharacters) {
  for (const Awkward& a : awkward_meshes()) {
    const auto dir = scratch_dir(std::string("inp-fields-") + a.name);
    write_hex_mesh((dir / "m.inp").string(), a.mesh);
    std::istringstream in(read_text(dir / "m.inp"));
    size_t longest = 0, fields = 0;
    bool heading = false;  // the title line under *HEADING is text, not data
    for (std::string line; std::getline(in, line);) {
      if (!line.empty() && line[0] == '*') heading = line.rfind("*HEADING", 0) == 0;
      if (line.empty() || line[0] == '*' || heading) continue;
      std::istringstream f(line);
      for (std::string field; std::getline(f, field, ',');) {
        field.erase(0, field.find_first_not_of(' '));
        longest = std::max(longest, field.size());
        ++fields;
      }
    }
    EXPECT_GT(fields, 100u) << a.name;
    EXPECT_LE(longest, kInpRealWidth) << a.name;
  }
}

TEST(WrittenCoordinates, InpRealIsShortestWhenItFitsElseTheMostDigits) {
  EXPECT_EQ(inp_real(-0.0), "-0");
  EXPECT_EQ(inp_real(1), "1");
  EXPECT_EQ(inp_real(-0.5), "-0.5");
  EXPECT_EQ(inp_real(0.1), "0.1");
  EXPECT_EQ(inp_real(4.9e-324), "5e-324");
  EXPECT_EQ(inp_real(1.0408340855860843e-16), "1.04083408558608e-16");  // the node, 22 -> 20
  EXPECT_EQ(inp_real(-1.7976931348623157e308), "-1.797693134862e+308");  // rounding up would overflow
  EXPECT_THROW(inp_real(NAN), Error);
  std::mt19937_64 rng(19);
  std::uniform_int_distribution<uint64_t> bits;
  for (int i = 0; i < 200000; ++i) {
    const uint64_t b = bits(rng);
    double v;
    std::memcpy(&v, &b, sizeof v);
    if (!std::isfinite(v)) continue;
    const std::string s = inp_real(v);
    ASSERT_LE(s.size(), kInpRealWidth) << s;
    double back = 0;
    ASSERT_EQ(std::from_chars(s.data(), s.data() + s.size(), back).ec, std::errc()) << s;
    char shortest[64];
    const auto r = std::to_chars(shortest, shortest + 64, v);
    if (size_t(r.ptr - shortest) <= kInpRealWidth) ASSERT_EQ(s, std::string(shortest, r.ptr));
    else ASSERT_LE(std::abs(back - v), 5e-13 * std::abs(v)) << s << " for " << shortest;  // 13 digits at least
  }
}

// A sliver whose thickness is below the 20-character resolution: rounding would flatten it, so .inp refuses
// with a named error (and writes nothing) where .vtu keeps it exactly.
TEST(WrittenCoordinates, InpRefusesARoundingThatBreaksAHex) {
  const double x0 = -1.2345678901234567e-05, x1 = std::nextafter(std::nextafter(x0, 1.0), 1.0);
  HexMesh m;
  m.vertices = {{x0, 0, 0}, {x1, 0, 0}, {x1, 1, 0}, {x0, 1, 0}, {x0, 0, 1}, {x1, 0, 1}, {x1, 1, 1}, {x0, 1, 1}};
  m.hexes = {{0, 1, 2, 3, 4, 5, 6, 7}};
  ASSERT_EQ(failures(m), "");
  const auto dir = scratch_dir("inp-refuse");
  write_hex_mesh((dir / "m.vtu").string(), m);
  try {
    write_hex_mesh((dir / "m.inp").string(), m);
    FAIL() << "the flattened hex was written";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::InvariantViolated) << e.what();
    EXPECT_NE(std::string(e.what()).find("makes hex 1 invalid"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "m.inp"));

  // Two hexes a rounding apart: their facing vertices would become one.
  HexMesh two = m;
  for (Vec3& p : two.vertices) p.x = p.x == x0 ? x0 - 1 : x0;
  for (const Vec3& p : m.vertices) two.vertices.push_back({p.x == x0 ? x1 : x1 + 1, p.y, p.z});
  two.hexes.push_back({8, 9, 10, 11, 12, 13, 14, 15});
  try {
    write_hex_mesh((dir / "two.inp").string(), two);
    FAIL() << "coinciding nodes were written";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::InvariantViolated) << e.what();
    EXPECT_NE(std::string(e.what()).find("coincide"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hexref::testing
