// The radial hex scaffold of the simplified diagram (paper S20-S21): each convex cell is split into one hexahedron
// per cell vertex, from the vertex, its edge midpoints, its face centroids (vertex averages) and the cell centre
// (subdivide/midpoint_subdivision.h). Points are shared between cells by their exact coordinates, so a face
// shared by two cells gives the same quads on both sides (no hanging nodes by construction, checked after).
//
// The centre: the site (the paper's critical point) when all 8 corner determinants of every hex of the cell are
// positive and it satisfies the caller's extra constraints (the star test as half-spaces: the patch seen from
// inside its object); else the cell's vertex average; else the vertex average of the kernel K(C): the cell cut by
// the half-space each centre corner needs and by the extra constraints (spec/scaffold.md). With `either_side`, each
// candidate may instead satisfy all the constraints reversed (every own triangle back-facing: the patch seen from
// outside its object; a ray still crosses it at most once), and the kernel with the reversed constraints is tried
// last. The first that passes, exactly, is used.
//
// Arithmetic: every decision exact. Face centroids and centre candidates are rounded to the nearest double before
// use (exact vertex averages of rational vertices grow without bound): a shared face gets the same rounded
// centroid from both cells, box faces keep theirs exactly on the box, and every hex is then checked exactly.
// to_hex_mesh rounds the remaining rational points (cell vertices, edge midpoints) for output only.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/hex_mesh.h"
#include "scaffold/site_diagram.h"

namespace hexref::scaffold {

enum class CentreKind : int8_t { Site, VertexAverage, Kernel };
const char* centre_kind_name(CentreKind kind);

struct ExactScaffold {
  std::vector<QPoint> points;
  std::vector<Hex> hexes;
  std::vector<int32_t> cell;            // per hex: the diagram cell (= site index) it came from
  std::vector<QPoint> centres;          // per cell
  std::vector<CentreKind> centre_kind;  // per cell
  std::vector<int8_t> centre_view;      // per cell: +1 the centre satisfies the constraints, -1 all of them reversed
};

// The radial hexes of one cell around `centre`, as points (local numbering) and hexes; throws InvariantViolated
// when a cell vertex is not on exactly 3 faces.
struct CellHexes {
  std::vector<QPoint> points;
  std::vector<Hex> hexes;
};
CellHexes radial_hexes(const ConvexPolytope& cell, const QPoint& centre);
QPoint rounded(const QPoint& p);  // to the nearest double per coordinate, exactly representable
bool all_corners_positive(const CellHexes& hexes);  // exact

// When no centre candidate gives positive corners for a cell: with `failed_cells`, the cell is listed there and
// left out (the caller inserts a site into it and rebuilds); without, Error(ScaffoldFailed) names the cell.
// `constraints` (optional, per cell): half-spaces value < 0 the centre must satisfy strictly (or, with
// `either_side`, all of them reversed: value > 0).
ExactScaffold radial_scaffold(const SiteDiagram& diagram, const std::vector<Site>& sites,
                              const std::vector<std::vector<QPlane>>* constraints = nullptr,
                              std::vector<int>* failed_cells = nullptr, bool either_side = false);

// The centre kernel K(C) of `cell` (see radial_scaffold above) cut by `extra` (value < 0 wanted): the closed
// polytope of centres keeping every centre corner non-negative; its interior holds the valid centres. `site` orders
// the clips (the half-spaces it violates first, so an empty kernel shows early). Exact.
ConvexPolytope centre_kernel(const ConvexPolytope& cell, const std::vector<QPlane>& extra, const QPoint& site);

HexMesh to_hex_mesh(const ExactScaffold& scaffold);

}  // namespace hexref::scaffold
