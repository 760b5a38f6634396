// What holds the worst hex (issue 21: where the optimisation cannot lift the minimum, say which limit holds): the
// hex of the smallest scaled Jacobian and, for each of its corners, why the position post-processing after
// smoothing (quality_optimisation.h) keeps it or how it may move. The rules are the optimiser's: a box vertex
// slides in its box face or along its box edge and a box corner stays; hanging nodes and their masters stay
// (on the box too, where pin_reasons names them by their constraint); an
// interface vertex moves on its surface, a crease vertex along its crease, a feature corner stays; every other
// vertex is free.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/hex_mesh.h"
#include "features/feature_detection.h"
#include "features/interface_quads.h"

namespace hexref {

struct WorstHex {
  int64_t hex = -1;  // -1: no hexes
  double scaled_jacobian = 1;
  int region = 0, level = 0;
  Vec3 centre{};
  std::array<uint32_t, 8> vertices{};
  // "box corner", "box edge", "box face", "hanging", "master", "corner", "crease", "interface", "free"
  std::array<const char*, 8> held_by{};
  std::string summary() const;  // e.g. "2 box face, 3 interface, 3 free"
};

// tags: per vertex, or empty (features off: interface vertices count as "interface").
WorstHex diagnose_worst_hex(const HexMesh& mesh, const Box3& domain, const InterfaceSet& iface,
                            const std::vector<FeatureTag>& tags);

}  // namespace hexref
