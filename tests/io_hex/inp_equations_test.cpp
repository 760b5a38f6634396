// .inp carries the hanging nodes as *EQUATION constraints (DOFs 1, 2, 3, 11), each over nodes that do not hang:
// chained constraints are substituted, so no dependent DOF is used twice (CalculiX/Abaqus eliminate it once).
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <sstream>

#include "core/error.h"
#include "io/hex_mesh_io.h"
#include "support/test_support.h"

namespace hexref::testing {
namespace {

struct Term {
  int64_t node;
  int dof;
  double coefficient;
};
using Equation = std::vector<Term>;

// The equations of the file's *EQUATION block, in order.
std::vector<Equation> equations_of(const std::string& inp) {
  std::istringstream in(inp);
  std::vector<Equation> eqs;
  bool inside = false;
  size_t expected = 0;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] == '*') {
      inside = line.rfind("*EQUATION", 0) == 0;
      continue;
    }
    if (!inside) continue;
    std::vector<std::string> f;
    std::istringstream fields(line);
    for (std::string s; std::getline(fields, s, ',');) f.push_back(s);
    if (eqs.empty() || eqs.back().size() == expected) {
      EXPECT_EQ(f.size(), 1u) << "a term count: " << line;
      expected = std::stoul(f[0]);
      eqs.emplace_back();
      continue;
    }
    EXPECT_EQ(f.size() % 3, 0u) << line;
    EXPECT_LE(f.size(), 12u) << "at most 4 terms per line: " << line;
    for (size_t i = 0; i + 2 < f.size(); i += 3) eqs.back().push_back({std::stoll(f[i]), std::stoi(f[i + 1]), std::stod(f[i + 2])});
  }
  return eqs;
}

// A unit cube (vertices 0-7) with extra vertices 8.. that only the hanging list uses (I/O checks indices only).
HexMesh cube_with(size_t extra, std::vector<HangingNode> hanging) {
  HexMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (size_t i = 0; i < extra; ++i) m.vertices.push_back({0.5, 0.5, double(i) / 8});
  m.hexes = {{0, 1, 2, 3, 4, 5, 6, 7}};
  m.hanging = std::move(hanging);
  return m;
}

std::string written(const HexMesh& m, const std::string& name) {
  const auto dir = scratch_dir("inp-eq-" + name);
  write_hex_mesh((dir / "m.inp").string(), m);
  return read_text(dir / "m.inp");
}

// Per dependent node: its terms for DOF 1 (node -> coefficient); checks the 4 DOFs agree and that no
// dependent is used twice or on an independent side.
std::map<int64_t, std::map<int64_t, double>> by_dependent(const std::vector<Equation>& eqs) {
  std::map<int64_t, std::map<int64_t, double>> out;
  std::set<std::pair<int64_t, int>> dependents, independents;
  std::map<int, int> per_dof;
  for (const Equation& e : eqs) {
    EXPECT_GE(e.size(), 2u);
    EXPECT_EQ(e[0].coefficient, 1.0);
    EXPECT_TRUE(dependents.insert({e[0].node, e[0].dof}).second) << "node " << e[0].node << " dependent twice";
    ++per_dof[e[0].dof];
    double sum = 0;
    for (size_t i = 1; i < e.size(); ++i) {
      EXPECT_EQ(e[i].dof, e[0].dof);
      independents.insert({e[i].node, e[i].dof});
      sum += e[i].coefficient;
      if (e[0].dof == 1) out[e[0].node][e[i].node] = e[i].coefficient;
    }
    EXPECT_EQ(sum, -1.0) << "the weights of a constraint sum to 1";
  }
  for (const auto& d : dependents) EXPECT_FALSE(independents.count(d)) << "node " << d.first << " is dependent and independent";
  EXPECT_EQ(per_dof, (std::map<int, int>{{1, int(out.size())}, {2, int(out.size())}, {3, int(out.size())}, {11, int(out.size())}}));
  return out;
}

TEST(InpEquations, EdgeAndFaceNodesOverTheirMasters) {
  // Node 9 (vertex 8): midpoint of 1-2; node 10: centre of face 1-2-3-4 (1-based).
  const auto eqs = equations_of(written(cube_with(2, {{8, 2, {0, 1, 0, 0}}, {9, 4, {0, 1, 2, 3}}}), "plain"));
  ASSERT_EQ(eqs.size(), 8u);
  const auto dep = by_dependent(eqs);
  EXPECT_EQ(dep.at(9), (std::map<int64_t, double>{{1, -0.5}, {2, -0.5}}));
  EXPECT_EQ(dep.at(10), (std::map<int64_t, double>{{1, -0.25}, {2, -0.25}, {3, -0.25}, {4, -0.25}}));
}

TEST(InpEquations, ChainedMastersAreSubstituted) {
  // Vertex 8 on the edge 0-9, vertex 9 itself the midpoint of 1-2; vertex 10 the centre of 0, 1, 9, 3.
  const HexMesh m = cube_with(3, {{8, 2, {0, 9, 0, 0}}, {9, 2, {1, 2, 0, 0}}, {10, 4, {0, 1, 9, 3}}});
  const auto dep = by_dependent(equations_of(written(m, "chain")));
  ASSERT_EQ(dep.size(), 3u);
  EXPECT_EQ(dep.at(9), (std::map<int64_t, double>{{1, -0.5}, {2, -0.25}, {3, -0.25}}));
  EXPECT_EQ(dep.at(10), (std::map<int64_t, double>{{2, -0.5}, {3, -0.5}}));
  EXPECT_EQ(dep.at(11), (std::map<int64_t, double>{{1, -0.25}, {2, -0.375}, {3, -0.125}, {4, -0.25}}));
  // The sidecar keeps the list as it is.
  const auto dir = scratch_dir("inp-eq-chain-read");
  write_hex_mesh((dir / "m.inp").string(), m);
  EXPECT_EQ(read_hex_mesh((dir / "m.inp").string()).hanging.size(), 3u);
}

TEST(InpEquations, RepeatedEntriesOnceConflictingOrCyclicRefused) {
  EXPECT_EQ(equations_of(written(cube_with(1, {{8, 2, {0, 1, 0, 0}}, {8, 2, {0, 1, 0, 0}}}), "repeat")).size(), 4u);
  const auto dir = scratch_dir("inp-eq-refused");
  for (const auto& [name, hanging] : std::vector<std::pair<std::string, std::vector<HangingNode>>>{
           {"conflict", {{8, 2, {0, 1, 0, 0}}, {8, 2, {0, 2, 0, 0}}}},
           {"cycle", {{8, 2, {0, 9, 0, 0}}, {9, 2, {8, 1, 0, 0}}}},
           {"self", {{8, 2, {8, 1, 0, 0}}}}}) {
    const std::string path = (dir / (name + ".inp")).string();
    try {
      write_hex_mesh(path, cube_with(2, hanging));
      ADD_FAILURE() << name << ": written";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::InvariantViolated) << name << ": " << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(path)) << name;
  }
}

TEST(InpEquations, OtherFormatsCarryThemOnlyInTheSidecar) {
  for (const char* f : {"vtu", "vtk", "msh", "mesh"}) EXPECT_FALSE(hex_format_carries_hanging(f)) << f;
  for (const char* f : {"inp", "hex"}) EXPECT_TRUE(hex_format_carries_hanging(f)) << f;
  EXPECT_EQ(hanging_sidecar_path("a/b.vtu"), "a/b.vtu.hanging.txt");
  EXPECT_EQ(written(cube_with(0, {}), "none").find("*EQUATION"), std::string::npos);
}

}  // namespace
}  // namespace hexref::testing
