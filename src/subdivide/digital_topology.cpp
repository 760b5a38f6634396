#include "subdivide/digital_topology.h"

#include <algorithm>
#include <cstdlib>
#include <vector>

namespace hexref {

namespace {

int offset(int id, int axis) { return (axis == 0 ? id % 3 : axis == 1 ? (id / 3) % 3 : id / 9) - 1; }

bool adjacent(int a, int b, Adjacency adjacency) {
  int d = 0, m = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const int e = std::abs(offset(a, axis) - offset(b, axis));
    if (e > 1) return false;
    d += e;
    m = std::max(m, e);
  }
  return adjacency == Adjacency::Six ? d == 1 : m == 1;
}

Neighbourhood complement(const Neighbourhood& x) {
  Neighbourhood y;
  for (int i = 0; i < 27; ++i) y[i] = !x[i];
  return y;
}

}  // namespace

int components_around(const Neighbourhood& member, Adjacency adjacency, bool must_touch_centre) {
  std::array<int, 27> label;
  label.fill(-1);
  int count = 0;
  for (int start = 0; start < 27; ++start) {
    if (start == kNeighbourhoodCentre || !member[start] || label[start] >= 0) continue;
    std::vector<int> stack{start};
    label[start] = count;
    bool touches = false;
    while (!stack.empty()) {
      const int a = stack.back();
      stack.pop_back();
      touches |= adjacent(a, kNeighbourhoodCentre, Adjacency::Six);
      for (int b = 0; b < 27; ++b)
        if (b != kNeighbourhoodCentre && member[b] && label[b] < 0 && adjacent(a, b, adjacency)) {
          label[b] = count;
          stack.push_back(b);
        }
    }
    if (!must_touch_centre || touches) ++count;
  }
  return count;
}

Neighbourhood in_18_neighbourhood(const Neighbourhood& member) {
  Neighbourhood y;
  for (int i = 0; i < 27; ++i) {
    int nonzero = 0;
    for (int axis = 0; axis < 3; ++axis) nonzero += offset(i, axis) != 0;
    y[i] = member[i] && nonzero <= 2;
  }
  return y;
}

bool simple_26_6(const Neighbourhood& x) {
  return components_around(x, Adjacency::TwentySix, false) == 1 &&
         components_around(in_18_neighbourhood(complement(x)), Adjacency::Six, true) == 1;
}

bool simple_point(const Neighbourhood& x) { return simple_26_6(x) && simple_26_6(complement(x)); }

bool joins_once(const Neighbourhood& target) {
  return components_around(target, Adjacency::TwentySix, false) == 1 &&
         components_around(in_18_neighbourhood(target), Adjacency::Six, true) >= 1;
}

}  // namespace hexref
