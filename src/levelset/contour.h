// Paper S4: contouring a sampled level set into a closed, oriented 2-manifold triangle surface, with the
// boundary-cell case machinery of src/subdivide (the same face decisions and cap polygons as S35-S38).
//
// Decisions (spec/levelset.md):
// - Inside is value >= iso (symbolic rule: a sample equal to the isovalue is inside), so every cube edge is
//   cut at most once and no cut point needs the exact value at a sample.
// - Samples outside the volume count as outside: the grid is padded with layers ramping from the border sample
//   to `pad` (< iso) at the last layer, so the surface closes against the volume's box (a volume cut at its border
//   gets a cap in the padding; more layers spread the caps of several isovalues apart).
// - Face ambiguities: the asymptotic decider (exact) of subdivide/boundary_cell.h, the same on both cells of a
//   face, so the surface is closed and manifold. Interior ambiguities (MC33 tunnel cases, as classified by
//   subdivide/mc33_cases.h) are counted; a tunnel is rendered as two separate caps (see the spec).
// - Cut points: t = (iso - v0) / (v1 - v0) along the edge, squeezed to delta + (1 - 2 delta) t with
//   delta = 2^-12, so a cut point is strictly inside its edge (never on a sample), and two isovalues cut one edge
//   at different points (the map is strictly monotone).
// - Cap polygons: 3 corners -> one triangle; 4 -> two triangles over the shorter diagonal; more -> a fan
//   around their centroid (a new vertex strictly inside the cell). No three cut points of one cell are
//   collinear, so no triangle is degenerate.
// Arithmetic: the inside test and the face decider are exact on the samples; cut points and centroids are
// doubles.
#pragma once
#include <cstdint>
#include <map>
#include <string>

#include "core/surface.h"
#include "levelset/scalar_volume.h"

namespace hexref {

struct ContourStats {
  int64_t cells_cut = 0;          // cells with corners on both sides
  int64_t ambiguous_faces = 0;    // cell faces decided by the asymptotic decider (each counted once per cell)
  int64_t tunnel_cells = 0;       // MC33 interior ambiguity: the trilinear interpolant joins two caps' sides
  int64_t centroid_vertices = 0;  // vertices added for cap polygons of 5 or more corners
  int64_t samples_at_iso = 0;     // samples exactly equal to the isovalue (counted as inside)
  std::map<int, int64_t> base_cases;  // MC33 base case (0..14) -> cells
};

constexpr double kCutMargin = 0x1p-12;

// The pad value used when none is given: the volume's smallest sample when it is below the isovalue, else
// the isovalue minus 1 (minus |iso| when that is larger, so the pad stays below the isovalue in doubles).
double default_pad_value(const ScalarVolume& v, double lowest_iso);

// How cells are contoured.
// Mc33: the cube cases above (face decisions of the trilinear interpolant).
// Tetrahedra: each cube split into the 6 tetrahedra around its main diagonal (Freudenthal; the face diagonals
// match between neighbours) and each tetrahedron contoured with the linear interpolant. Within a tetrahedron the
// level sets of two isovalues are parallel planes, so surfaces of different isovalues never cross: the default
// for several isovalues (spec/levelset.md).
enum class ContourMethod { Mc33, Tetrahedra };

struct ContourOptions {
  double pad = 0;       // value outside the volume (< iso)
  int pad_layers = 1;   // the samples ramp linearly from the border sample to `pad` over this many layers
  ContourMethod method = ContourMethod::Mc33;
};

SurfaceMesh contour_volume(const ScalarVolume& v, double iso, const ContourOptions& options, ContourStats* stats = nullptr);
inline SurfaceMesh contour_volume(const ScalarVolume& v, double iso, double pad, ContourStats* stats = nullptr) {
  return contour_volume(v, iso, ContourOptions{pad, 1, ContourMethod::Mc33}, stats);
}

}  // namespace hexref
