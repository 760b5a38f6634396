// The lattice of the cuboid scaffold (paper S22, S31): every vertex made by tri-linear splitting of the
// domain box is a lattice point x0 + (i,j,k) * h with integers 0 <= i,j,k <= 2^levels.
// Lattice points are keyed by their integer coordinates, so no vertex is ever created twice (S31).
//
// Arithmetic: positions are lo + i*h in doubles, one formula everywhere, so a lattice point has one
// position whoever computes it; the rounding is monotone in i, so lattice boxes never invert.
#pragma once
#include <cstdint>

#include "core/vec3.h"

namespace hexref {

struct LatticeIndex {
  uint32_t i = 0, j = 0, k = 0;
  friend bool operator==(const LatticeIndex&, const LatticeIndex&) = default;
};

class Lattice {
 public:
  Lattice() = default;
  Lattice(const Box3& domain, int levels) : domain_(domain), levels_(levels), n_(1u << levels) {
    h_ = {domain.size().x / n_, domain.size().y / n_, domain.size().z / n_};
  }
  int levels() const { return levels_; }
  uint32_t n() const { return n_; }
  const Box3& domain() const { return domain_; }
  double coordinate(int axis, uint32_t index) const {
    if (index == n_) return domain_.hi[axis];  // the far side is the domain's own bound, exactly
    return domain_.lo[axis] + index * h_[axis];
  }
  Vec3 point(LatticeIndex p) const { return {coordinate(0, p.i), coordinate(1, p.j), coordinate(2, p.k)}; }
  // 21 bits per axis: levels <= 20.
  static uint64_t key(LatticeIndex p) { return (uint64_t(p.i) << 42) | (uint64_t(p.j) << 21) | uint64_t(p.k); }
  static constexpr int kMaxLevels = 20;

 private:
  Box3 domain_;
  int levels_ = 0;
  uint32_t n_ = 1;
  Vec3 h_;
};

}  // namespace hexref
