#include "scaffold/scaffold_checks.h"

#include <algorithm>
#include <map>
#include <string>

#include "core/hex_mesh.h"
#include "quality/jacobian.h"

namespace hexref::scaffold {

namespace {

bool valid_ids(const ExactScaffold& s, const Hex& h) {
  for (uint32_t v : h)
    if (v >= s.points.size()) return false;
  return true;
}

bool on_box_face(const ExactScaffold& s, const std::array<uint32_t, 4>& face, const Box3& box) {
  for (int axis = 0; axis < 3; ++axis)
    for (double bound : {box.lo[axis], box.hi[axis]}) {
      bool all = true;
      for (uint32_t v : face) {
        const QPoint& p = s.points[v];
        all &= (axis == 0 ? p.x : (axis == 1 ? p.y : p.z)) == mpq_class(bound);
      }
      if (all) return true;
    }
  return false;
}

}  // namespace

InvariantReport check_scaffold_hexes(const ExactScaffold& s) {
  InvariantReport r;
  r.id = "I-SCAF-HEX8";
  r.description = "every scaffold hex names 8 distinct existing points";
  for (size_t h = 0; h < s.hexes.size(); ++h) {
    ++r.checked;
    Hex sorted = s.hexes[h];
    std::sort(sorted.begin(), sorted.end());
    if (!valid_ids(s, s.hexes[h]) || std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      r.add_violation(static_cast<int64_t>(h), "hex " + std::to_string(h) + " repeats or misses a point");
  }
  return r;
}

InvariantReport check_scaffold_conformity(const ExactScaffold& s, const Box3& box) {
  InvariantReport r;
  r.id = "I-SCAF-CONF";
  r.description = "every scaffold face is shared by two hexes with opposite orientation or lies on the box; no duplicate points";
  struct Use {
    size_t hex;
    std::array<uint32_t, 4> loop;
  };
  std::map<std::array<uint32_t, 4>, std::vector<Use>> faces;
  for (size_t h = 0; h < s.hexes.size(); ++h) {
    if (!valid_ids(s, s.hexes[h])) continue;  // I-SCAF-HEX8 reports it
    for (const auto& f : kHexFaces) {
      std::array<uint32_t, 4> loop;
      for (int i = 0; i < 4; ++i) loop[i] = s.hexes[h][f[i]];
      auto key = loop;
      std::sort(key.begin(), key.end());
      faces[key].push_back({h, loop});
    }
  }
  // Opposite orientation: the second loop is the first reversed, up to rotation.
  auto opposite = [](const std::array<uint32_t, 4>& a, const std::array<uint32_t, 4>& b) {
    for (int shift = 0; shift < 4; ++shift) {
      bool same = true;
      for (int i = 0; i < 4; ++i) same &= a[i] == b[(shift + 4 - i) % 4];
      if (same) return true;
    }
    return false;
  };
  for (const auto& [key, uses] : faces) {
    ++r.checked;
    const bool ok = uses.size() == 2 ? opposite(uses[0].loop, uses[1].loop)
                                     : uses.size() == 1 && on_box_face(s, uses[0].loop, box);
    if (!ok)
      r.add_violation(static_cast<int64_t>(uses[0].hex),
                      "face (" + std::to_string(key[0]) + "," + std::to_string(key[1]) + "," + std::to_string(key[2]) +
                          "," + std::to_string(key[3]) + ") used by " + std::to_string(uses.size()) + " hexes" +
                          (uses.size() == 1 ? ", not on the box" : (uses.size() == 2 ? " with the same orientation" : "")));
  }
  std::vector<uint32_t> order(s.points.size());
  for (uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return lex_less(s.points[a], s.points[b]); });
  for (size_t i = 1; i < order.size(); ++i)
    if (s.points[order[i]] == s.points[order[i - 1]])
      r.add_violation(order[i], "points " + std::to_string(order[i - 1]) + " and " + std::to_string(order[i]) + " coincide");
  return r;
}

InvariantReport check_scaffold_jacobians(const ExactScaffold& s) {
  InvariantReport r;
  r.id = "I-SCAF-JAC";
  r.description = "every corner determinant of every scaffold hex is positive (exact)";
  for (size_t h = 0; h < s.hexes.size(); ++h) {
    if (!valid_ids(s, s.hexes[h])) continue;
    const Hex& x = s.hexes[h];
    for (int i = 0; i < 8; ++i) {
      ++r.checked;
      const auto& n = kCornerNeighbours[i];
      if (orient(s.points[x[i]], s.points[x[n[0]]], s.points[x[n[1]]], s.points[x[n[2]]]) != Sign::Positive) {
        r.add_violation(static_cast<int64_t>(h), "hex " + std::to_string(h) + " corner " + std::to_string(i));
        break;
      }
    }
  }
  return r;
}

InvariantReport check_block_corners(const HexMesh& blocks) {
  InvariantReport r{"I-JAC", "every corner determinant of every scaffold block rounded to doubles is positive (exact)", 0, 0, {}};
  for (size_t h = 0; h < blocks.hexes.size(); ++h) {
    ++r.checked;
    if (!corners_positive_exact(hex_points(blocks, h)))
      r.add_violation(static_cast<int64_t>(h), "block " + std::to_string(h) + ": a corner determinant <= 0");
  }
  return r;
}

mpq_class trilinear_volume(const std::array<QPoint, 8>& x) {
  static const mpq_class node[3] = {0, mpq_class(1, 2), 1};
  static const mpq_class weight[3] = {mpq_class(1, 6), mpq_class(4, 6), mpq_class(1, 6)};
  mpq_class total = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) {
        const mpq_class &u = node[i], &v = node[j], &w = node[k];
        const mpq_class u1 = 1 - u, v1 = 1 - v, w1 = 1 - w;
        const QPoint du = (v1 * w1) * (x[1] - x[0]) + (v * w1) * (x[2] - x[3]) + (v1 * w) * (x[5] - x[4]) + (v * w) * (x[6] - x[7]);
        const QPoint dv = (u1 * w1) * (x[3] - x[0]) + (u * w1) * (x[2] - x[1]) + (u1 * w) * (x[7] - x[4]) + (u * w) * (x[6] - x[5]);
        const QPoint dw = (u1 * v1) * (x[4] - x[0]) + (u * v1) * (x[5] - x[1]) + (u * v) * (x[6] - x[2]) + (u1 * v) * (x[7] - x[3]);
        total += weight[i] * weight[j] * weight[k] * dot(du, cross(dv, dw));
      }
  return total;
}

InvariantReport check_scaffold_volume(const ExactScaffold& s, const Box3& box) {
  InvariantReport r;
  r.id = "I-SCAF-VOL";
  r.description = "the exact tri-linear volumes of the scaffold hexes sum to the box volume";
  mpq_class sum = 0;
  for (const Hex& h : s.hexes) {
    if (!valid_ids(s, h)) continue;
    std::array<QPoint, 8> corners;
    for (int i = 0; i < 8; ++i) corners[i] = s.points[h[i]];
    sum += trilinear_volume(corners);
    ++r.checked;
  }
  const mpq_class expected = (mpq_class(box.hi.x) - box.lo.x) * (mpq_class(box.hi.y) - box.lo.y) * (mpq_class(box.hi.z) - box.lo.z);
  if (sum != expected)
    r.add_violation(-1, "sum " + std::to_string(sum.get_d()) + " != box volume " + std::to_string(expected.get_d()) +
                            " (difference " + std::to_string(mpq_class(sum - expected).get_d()) + ")");
  return r;
}

}  // namespace hexref::scaffold
