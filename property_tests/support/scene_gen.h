// RapidCheck generators for property tests: valid scenes (ellipsoids, tori, star-shaped surfaces, boxes,
// random rigid placements; disjoint and nested sets) and invalid ones (a face deleted, duplicated or flipped, a
// vertex pushed through the opposite side, NaN, overlapping objects), each with a readable showValue.
// Arithmetic: plain double constructions; vertices are rounded to multiples of 2^-20 so that translations by
// dyadic amounts and scalings by powers of two are exact (metamorphic properties rely on it).
#pragma once
#include <ostream>
#include <string>
#include <vector>

#include <rapidcheck.h>

#include "core/error.h"
#include "core/surface.h"
#include "input/load_input.h"
#include "pipeline/mesh_pipeline.h"

namespace hexref::props {

struct Shape {
  std::string description;  // e.g. "ellipsoid radii (0.4, 0.3, 0.2) subdiv 1, rotated ..., at (..)"
  SurfaceMesh mesh;
  double feature = 0;       // the thinnest feature (min radius, tube radius, half-side): meshing resolves it
};

struct Scene {
  std::vector<Shape> shapes;  // one file each
  int levels = 3;           // requested; mesh_scene raises it until a cell is <= feature / 1.5 (at most 6)
  SplitMode split = SplitMode::Adaptive;
};

enum class Defect { DeleteFace, DuplicateFace, FlipFace, PushVertexThrough, NaNCoordinate, Overlap };

struct BadScene {
  Scene scene;
  Defect defect = Defect::DeleteFace;
  std::string detail;
};

void showValue(const Shape& s, std::ostream& os);
void showValue(const Scene& s, std::ostream& os);
void showValue(const BadScene& s, std::ostream& os);
std::string defect_name(Defect d);
// The error kinds the defect must be refused with (empty for FlipFace: it must be repaired).
std::vector<ErrorKind> expected_kinds(Defect d);

// One shape of unit-ish size centred near the origin (before placement).
rc::Gen<Shape> gen_shape();
// The shape rotated by a random rotation and translated by t (rounded to the 2^-20 grid).
Shape placed(const Shape& s, double angle, Vec3 axis, Vec3 t);
rc::Gen<Scene> gen_single();   // one placed shape
rc::Gen<Scene> gen_disjoint(); // 2-3 shapes in separate slots of a grid (disjoint by construction; validated)
rc::Gen<Scene> gen_nested();   // a sphere-like shape inside a larger one
rc::Gen<Scene> gen_valid();    // any of the above, with random levels 3-4 and split mode
// Local refinement's scenes (issue 20): a defect the requested level may miss in the first slot (a torus whose
// tube is 0.12-0.3 of its radius, or two spheres 0.03-0.15 apart), and 1-2 ordinary shapes in the other slots;
// levels 4-5 (elements of about 0.28 and 0.14), adaptive. `feature` is not honoured: the point is that the levels do not resolve it.
rc::Gen<Scene> gen_defective();
rc::Gen<BadScene> gen_invalid();

// Validates and meshes (library: prepare_objects + run_mesh_pipeline). domain: empty (lo == hi) for the default
// bbox + 10% cubified.
struct Meshed {
  LoadedInput input;
  MeshResult result;
};
// smooth_steps < 0: the pipeline's default; 0: no smoothing, feature capture or local optimisation.
// merge_angle >= 0: S59 boundary merging on (--merge-angle).
// scaffold: the blocks to subdivide (null: the domain cuboid).
Meshed mesh_scene(const Scene& scene, CheckLevel check, const Box3* domain = nullptr, int smooth_steps = -1,
                  double merge_angle = -1, std::shared_ptr<const HexScaffold> scaffold = nullptr);
Box3 default_domain(const LoadedInput& input);
// A cube on the 2^-4 grid with a power-of-two side containing the default domain: its cells are dyadic.
Box3 dyadic_domain(const LoadedInput& input);
// The levels mesh_scene uses for a scene in a domain of longest side L.
int effective_levels(const Scene& scene, double L);
std::vector<std::pair<std::string, SurfaceMesh>> files_of(const Scene& scene);

}  // namespace hexref::props
