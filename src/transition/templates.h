// Transition templates (beyond the paper, spec/transitions.md): the conforming all-hex fillings of a leaf cell next
// to finer leaves, for 2-refinement (the paper's power-of-two levels). A leaf is meshed as a 2x2x2 block by the
// final split; a face towards finer leaves must show their 4x4 element faces, an edge touched by finer leaves their
// 4 segments. Three canonical templates cover the configurations the placement (placement.h) allows:
//   plain: nothing refined, the 2x2x2 split (8 hexes);
//   edge:  the x-edge at y = z = max refined (14 hexes);
//   face:  the face z = max refined, with its 4 edges (32 hexes).
// Every face of a template shows one of three patterns, a function of the face's own refinement only, so that two
// cells sharing a face split it alike: P0 (2x2), P1 (one refined edge: the 2D 2-refinement strip, 8 quads), P4
// (4x4). Other configurations get their placement by symmetry (one of the 48 of the cube).
// Arithmetic: integers; template coordinates are in eighths of the cell (0..8), every boundary point on even ones
// (quarters of the cell: lattice points of the finer neighbours).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace hexref::transition {

using Point8 = std::array<int, 3>;                 // eighths of the cell, 0..8 per axis
using TemplateHex = std::array<Point8, 8>;        // VTK order, positively oriented

enum class TemplateKind : uint8_t { Plain = 0, Edge = 1, Face = 2 };
inline constexpr int kTemplateKinds = 3;
const char* template_name(TemplateKind k);

// The canonical template's hexes (built once; deterministic order).
const std::vector<TemplateHex>& canonical_template(TemplateKind k);

// A symmetry of the cube [0,8]^3: new[i] = flip[i] ? 8 - old[perm[i]] : old[perm[i]].
struct CubeSymmetry {
  std::array<int, 3> perm{0, 1, 2};
  std::array<bool, 3> flip{false, false, false};
  Point8 apply(const Point8& p) const;
  bool reflects() const;  // determinant -1: the hexes' vertex order must be mirrored
};
const std::vector<CubeSymmetry>& cube_symmetries();  // all 48, identity first

// A cell's refinement: faces 2*axis + side, edges 4*axis + 2*side((axis+1)%3) + side((axis+2)%3).
struct Refinement {
  uint8_t faces = 0;
  uint16_t edges = 0;
  friend bool operator==(const Refinement&, const Refinement&) = default;
};
inline int face_index(int axis, int side) { return 2 * axis + side; }
inline int edge_index(int axis, int side_b, int side_c) { return 4 * axis + 2 * side_b + side_c; }
uint16_t edges_of_face(int face);  // the 4 edges on a face
Refinement canonical_refinement(TemplateKind k);
Refinement transform(const Refinement& r, const CubeSymmetry& s);

// The template and symmetry that realise `r`, or false when no template does (the placement refines the cell).
bool match_template(const Refinement& r, TemplateKind& kind, CubeSymmetry& symmetry);

// A template placed by a symmetry: its hexes, oriented positively.
std::vector<TemplateHex> placed_template(TemplateKind k, const CubeSymmetry& s);

// The expected boundary pattern of face f of a cell with refinement r: quads in eighths, each as 4 corner points
// (for tests and the conformity check of spec/transitions.md). Pattern P0, P1 or P4 by the face's refined edges.
std::vector<std::array<Point8, 4>> face_pattern(const Refinement& r, int face);

}  // namespace hexref::transition
