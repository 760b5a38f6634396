#include "subdivide/mc33_cases.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/hex_mesh.h"

namespace hexref {

namespace {

constexpr std::array<std::array<int, 3>, 8> kCornerXYZ = {
    {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};

int hamming(int a, int b) {
  int d = 0;
  for (int i = 0; i < 3; ++i) d += kCornerXYZ[a][i] != kCornerXYZ[b][i];
  return d;
}

int case_of_set(const std::vector<int>& s) {
  const int m = static_cast<int>(s.size());
  int edges = 0;
  std::vector<int> degree(m, 0);
  for (int i = 0; i < m; ++i)
    for (int j = i + 1; j < m; ++j)
      if (hamming(s[i], s[j]) == 1) { ++edges; ++degree[i]; ++degree[j]; }
  switch (m) {
    case 0: return 0;
    case 1: return 1;
    case 2: return hamming(s[0], s[1]) + 1;  // 2 edge, 3 face diagonal, 4 body diagonal
    case 3: return edges == 2 ? 5 : (edges == 1 ? 6 : 7);
    default: break;
  }
  int max_degree = 0;
  for (int d : degree) max_degree = std::max(max_degree, d);
  if (edges == 4) return 8;
  if (edges == 3 && max_degree == 3) return 9;
  if (edges == 3) {
    // A path a-b-c-d along three different axes: its handedness separates 11 from 14.
    int end = 0;
    while (degree[end] != 1) ++end;
    std::vector<int> path{s[end]};
    std::vector<bool> used(m, false);
    used[end] = true;
    for (int step = 0; step < 3; ++step)
      for (int j = 0; j < m; ++j)
        if (!used[j] && hamming(path.back(), s[j]) == 1) { used[j] = true; path.push_back(s[j]); break; }
    int d[3][3];
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 3; ++i) d[k][i] = kCornerXYZ[path[k + 1]][i] - kCornerXYZ[path[k]][i];
    const int det = d[0][0] * (d[1][1] * d[2][2] - d[1][2] * d[2][1]) - d[0][1] * (d[1][0] * d[2][2] - d[1][2] * d[2][0]) +
                    d[0][2] * (d[1][0] * d[2][1] - d[1][1] * d[2][0]);
    return det > 0 ? 11 : 14;
  }
  if (edges == 2 && max_degree == 1) return 10;
  if (edges == 2) return 12;
  if (edges == 0) return 13;
  return -1;  // one edge and two lone corners: its complement is classified instead
}

double trilinear(const std::array<double, 8>& f, double x, double y, double z) {
  const double c00 = f[0] * (1 - x) + f[1] * x, c10 = f[3] * (1 - x) + f[2] * x;
  const double c01 = f[4] * (1 - x) + f[5] * x, c11 = f[7] * (1 - x) + f[6] * x;
  const double c0 = c00 * (1 - y) + c10 * y, c1 = c01 * (1 - y) + c11 * y;
  return c0 * (1 - z) + c1 * z;
}

// Components of one sign of the sampled interpolant that contain corners, against the pieces of that sign.
bool interior_joins_pieces(const std::array<double, 8>& f, const CellCut& cut) {
  constexpr int n = 9;
  for (int side = 0; side < 2; ++side) {
    const bool want_inside = side == 0;
    int pieces = 0;
    for (const CellPiece& p : cut.pieces) pieces += p.inside == want_inside;
    if (pieces < 2) continue;
    std::vector<int> label(n * n * n, -1);
    auto in_side = [&](int i, int j, int k) {
      const double v = trilinear(f, i / double(n - 1), j / double(n - 1), k / double(n - 1));
      return want_inside ? v < 0 : v >= 0;
    };
    int components = 0;
    for (int c = 0; c < 8; ++c) {
      const int i0 = kCornerXYZ[c][0] * (n - 1), j0 = kCornerXYZ[c][1] * (n - 1), k0 = kCornerXYZ[c][2] * (n - 1);
      const int start = (k0 * n + j0) * n + i0;
      if (!in_side(i0, j0, k0) || label[start] >= 0) continue;
      ++components;
      std::vector<int> stack{start};
      label[start] = components;
      while (!stack.empty()) {
        const int id = stack.back();
        stack.pop_back();
        const int i = id % n, j = (id / n) % n, k = id / (n * n);
        const int nb[6][3] = {{i - 1, j, k}, {i + 1, j, k}, {i, j - 1, k}, {i, j + 1, k}, {i, j, k - 1}, {i, j, k + 1}};
        for (const auto& q : nb) {
          if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[0] >= n || q[1] >= n || q[2] >= n) continue;
          const int qid = (q[2] * n + q[1]) * n + q[0];
          if (label[qid] < 0 && in_side(q[0], q[1], q[2])) { label[qid] = components; stack.push_back(qid); }
        }
      }
    }
    if (components < pieces) return true;
  }
  return false;
}

std::string subcase_name(int base, int ambiguous, int joined, bool tunnel) {
  const std::string b = std::to_string(base);
  const std::string t = tunnel ? ".2" : ".1";
  switch (base) {
    case 3: return b + (joined ? ".2" : ".1");
    case 4: return b + ".1" + t;
    case 6: return joined ? b + ".2" : b + ".1" + t;
    case 7:
      if (joined == 3) return b + ".4" + t;
      return b + "." + std::to_string(joined + 1);
    case 10: return (joined == 1) ? b + ".2" : b + ".1" + t;
    case 12: return joined == 2 ? b + ".3" : (joined == 1 ? b + ".2" : b + ".1" + t);
    case 13:
      if (ambiguous != 6) return b;
      if (joined == 0 || joined == 6) return b + ".1";
      if (joined == 1 || joined == 5) return b + ".2";
      if (joined == 2 || joined == 4) return b + ".3";
      return tunnel ? b + ".5.2" : b + ".4";  // 13.5.1 (disks) is not told apart from 13.4
    default: return b;
  }
}

}  // namespace

int mc33_base_case(const std::array<bool, 8>& inside) {
  std::vector<int> in, out;
  for (int c = 0; c < 8; ++c) (inside[c] ? in : out).push_back(c);
  if (in.size() < out.size()) return case_of_set(in);
  if (out.size() < in.size()) return case_of_set(out);
  const int a = case_of_set(in);
  return a >= 0 ? a : case_of_set(out);
}

Mc33Case classify_mc33(const std::array<bool, 8>& inside, const std::array<double, 8>& value, const CellCut& cut) {
  Mc33Case mc;
  mc.base = mc33_base_case(inside);
  int n_in = 0;
  for (bool b : inside) n_in += b;
  const bool minority_inside = n_in <= 4;
  for (int f = 0; f < 6; ++f) {
    if (cut.face_joined[f] < 0) continue;
    ++mc.ambiguous_faces;
    const bool inside_joined = cut.face_joined[f] == 1;
    mc.joined_faces += (inside_joined == minority_inside);
  }
  std::array<double, 8> f;
  for (int c = 0; c < 8; ++c) f[c] = (inside[c] ? -1 : 1) * std::max(std::abs(value[c]), 1e-300);
  mc.tunnel = interior_joins_pieces(f, cut);
  mc.name = subcase_name(mc.base, mc.ambiguous_faces, mc.joined_faces, mc.tunnel);
  return mc;
}

}  // namespace hexref
