// Paper S38 ("recursively subdivided till they fall into the basic cases") done where it is needed (issue 20):
// the boundary cells that need more levels than the requested tolerance gives (an object whose interface has
// the wrong topology, a cell two surfaces pass through, a piece no centre makes positive) go deeper, the others
// stay. The cell tree's cut-cell rule (cell_tree.h) carries a deeper level along the connected band of boundary
// cells it starts in, so in practice a request deepens the surface components it touches, and the surfaces
// further than a cell from them keep the requested level (spec/subdivision.md "Local refinement").
//
// Arithmetic: which objects meet a cell is the exact triangle-box test (SurfaceIndex); the spots' boxes are
// compared coordinate by coordinate (no arithmetic).
#pragma once
#include <vector>

#include "core/vec3.h"
#include "octree/surface_index.h"
#include "subdivide/cell_tree.h"

namespace hexref {

struct RefinementRequests {
  struct Spot {
    Box3 box;       // a cell's closed box
    int extra = 0;  // levels below the requested ones for the boundary cells meeting it
  };
  int everywhere = 0;          // extra levels of every boundary cell (the whole run deeper, as before issue 20)
  std::vector<int> object;     // per object (0-based): extra levels of the boundary cells meeting its surface
  std::vector<Spot> spots;

  int deepest() const;                  // the most extra levels asked anywhere
  bool local() const { return deepest() > everywhere; }
  int object_extra(int k) const;        // at least `everywhere`
  // Extra levels every object has move to `everywhere` (so a single object's raise is the whole run's).
  void normalise();
};

// CellTree's depth function for a run of `levels` requested levels on `lattice` (levels + requests.deepest()).
CellTree::DepthFunction boundary_depth_function(const RefinementRequests& requests, const SurfaceIndex& surfaces,
                                                const Lattice& lattice, int levels);

}  // namespace hexref
