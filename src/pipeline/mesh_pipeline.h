// The pipeline of `hexref mesh` from the cuboid or a hex scaffold's blocks (paper 3.3; PipelineInput::scaffold):
// octree (S23-S26), tolerance (S27),
// recursive tri-linear splitting (S29-S33, S40), vertex classification (S34), the final split with the
// boundary-cell case table (S35-S38), feature detection and centroid smoothing with the exact Jacobian gate
// (S42-S57, spec/smoothing.md), then the invariants after the stages (spec/invariants.md).
// Library code: no printing; progress goes to an optional callback.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/hex_mesh.h"
#include "core/invariant_report.h"
#include "core/surface.h"
#include "decimate/boundary_merge.h"
#include "input/load_input.h"
#include "features/crease_distance.h"
#include "smooth/worst_hex.h"
#include "features/feature_capture.h"
#include "features/feature_detection.h"
#include "invariants/mesh_invariants.h"
#include "pipeline/resource_estimate.h"
#include "quality/jacobian.h"
#include "smooth/centroid_smoothing.h"
#include "smooth/crease_fit.h"
#include "smooth/distance_fit.h"
#include "smooth/quality_optimisation.h"
#include "pillow/pillowing.h"
#include "subdivide/cell_tree.h"
#include "subdivide/final_split.h"
#include "subdivide/local_refinement.h"
#include "subdivide/thin_parts.h"
#include "subdivide/tolerance.h"
#include "subdivide/vertex_classification.h"
#include "transition/placement.h"

namespace hexref {

enum class CheckLevel { Cheap, Full };

struct MeshOptions {
  double tolerance = 0;  // model units; 0 = use levels
  int levels = 6;
  ToleranceRounding rounding = ToleranceRounding::Linear;
  SplitMode split = SplitMode::Adaptive;
  TransitionMode transitions = TransitionMode::Auto;  // adaptive only: templates fill leaves next to finer ones
  FinalSplitOptions final_split;
  int extra_levels = 2;      // S38: how many levels deeper a boundary cell may go (two surfaces in it, topology)
  PillowOptions pillow;          // issue 21: a layer of hexes on both sides of every interface (off by default)
  bool local_refinement = true;  // deepen only the surface bands concerned (local_refinement.h); false: the whole run
  bool split_tunnels = false;  // S38 literal: go one level deeper while tunnel cells remain (costly)
  bool topology_raise = true;  // go one level deeper while an interface's topology differs from its surface's
  bool thin_part_repair = true;  // then, at the deepest level, snap corners into parts thinner than a cell (thin_parts.h)
  double snap_factor = 1.0;  // corners within snap_factor * tolerance_rounded may be snapped (1: the BOUNDARY band)
  FeatureOptions features;  // S42-S45
  SmoothOptions smooth;      // S46-S57 (steps = 0: no smoothing)
  OptimiseOptions optimise;  // S57+: local optimisation of the worst hexes after smoothing (sweeps = 0: off)
  DistanceFitOptions distance_fit;  // then interface vertices beyond the tolerance pulled in (passes = 0: off)
  CreaseFitOptions crease_fit;      // then interface vertices pulled onto the input's creases (passes = 0: off)
  LiftOptions lift;                 // then the minimum's lift (rounds = 0: off; target from optimise)
  BoundaryMergeOptions boundary_merge;  // S59, last (max_angle_degrees < 0: off); min_quality set from smooth
  CheckLevel check = CheckLevel::Cheap;
  uint64_t max_memory = 0;   // bytes; each attempt (also a raised one) is refused over it (resource_estimate.h); 0: none
};

struct PipelineInput {
  std::vector<SurfaceObject> objects;   // validated and oriented
  std::vector<int> nesting_depth;       // per object
  std::vector<int64_t> euler;           // per object, of the input surface
  std::vector<double> volume;           // per object, exact signed volume rounded to double
  Box3 domain;
  // The blocks the subdivision starts from (S20-S21, e.g. the Voronoi scaffold rounded to doubles; conforming,
  // positive, outer faces on the domain box). Null: the domain cuboid (S22).
  std::shared_ptr<const HexScaffold> scaffold;
};

struct StageTiming {
  std::string stage;
  double seconds = 0;
};

struct RegionVolume {
  int region = 0;
  double mesh = 0;      // sum of its hex volumes
  double exact = 0;     // exact volume of the input region (object minus its children; exterior: box minus objects)
};

// Parts thinner than a cell at the deepest level (thin_parts.h), and the snapping repairs tried.
struct ThinRepairAttempt {
  int levels = 0;               // of the lattice it was made on
  bool walls = true;            // snapped into walls (else out into gaps)
  int64_t snapped = 0;          // corners snapped
  std::vector<int64_t> euler;   // per object: the Euler characteristic of the repaired interface
  int64_t inverted_pieces = 0;
  bool kept = false;            // every interface then had its surface's topology: this mesh is the result
};
struct ThinPartsResult : ThinParts {
  bool diagnosed = false;  // I-IFACE failed at the deepest level, so the thin edges were looked for
  std::vector<ThinRepairAttempt> attempts;  // in the order made (a failed deepest level first, see mesh_pipeline.cpp)
  bool repaired = false;   // an attempt was kept
};

struct MeshResult {
  HexMesh mesh;
  RoundedTolerance tolerance;   // the levels of the coarsest boundary cells (requested, or deeper where all went)
  int levels_raised = 0;        // the most levels any boundary cell went below the requested ones
  int requested_levels = 0;     // from --levels or --tolerance
  int finest_levels = 0;        // the levels of the finest boundary cells
  RefinementRequests refinement;  // where boundary cells went deeper (local_refinement.h)
  int scaffold_blocks = 1;      // the blocks subdivided (the cuboid: 1)
  int block_levels = 0;         // the lattice levels per block (the cuboid: tolerance.levels)
  std::string raise_reason;  // why the last raise happened
  std::string raise_skipped;  // why a wanted raise did not happen (empty: none wanted, or it happened)
  ThinPartsResult thin_parts;  // filled when an interface's topology still differed at the deepest level
  Box3 domain;
  std::vector<int> parent_region;  // per object
  CellTreeStats tree;
  ResourceEstimate tree_estimate;  // the resource model from the last attempt's tree (resource_estimate.h)
  ClassificationStats classification;
  FinalSplitStats final_split;
  transition::TransitionStats transitions;  // --transitions templates: templates placed, leaves refined to reach them
  FeatureStats features;
  CaptureStats capture;
  SmoothStats smoothing;
  OptimiseStats optimisation;
  DistanceFitStats distance_fit;
  CreaseFitStats crease_fit;
  LiftStats lift;
  PillowStats pillow;
  BoundaryMergeStats boundary_merge;
  JacobianSummary quality;  // of the output mesh (histogram included)
  std::vector<InvariantReport> invariants;
  std::vector<InterfaceTopology> interfaces;
  std::vector<RegionVolume> region_volumes;
  double max_distance_mesh_to_surface = 0;
  double max_distance_surface_to_mesh = 0;
  CreaseDistance crease_distance;  // the input's creases to the interface edges (features/crease_distance.h)
  WorstHex worst_hex;              // the hex of the smallest scaled Jacobian and what holds its corners
  int64_t inverted = 0;
  double min_scaled_jacobian = 0;
  double mean_scaled_jacobian = 0;
  double max_condition = 0;
  std::vector<StageTiming> timings;
  bool ok() const {
    for (const auto& r : invariants)
      if (!r.ok()) return false;
    return true;
  }
};

// The ranges a run accepts; Error(BadOption) naming the `hexref mesh` option otherwise. run_mesh_pipeline checks them.
void check_mesh_options(const MeshOptions& options);

// The tolerance a run starts from (S27): options.tolerance rounded in options.rounding, else options.levels, on a domain
// whose longest side is `longest_side`. The one place that turns the user's choice into levels.
RoundedTolerance requested_tolerance(const MeshOptions& options, double longest_side);

// The pipeline's input from validated, oriented objects (input/load_input.h) and a domain box.
PipelineInput make_pipeline_input(const LoadedInput& input, const Box3& domain);

using ProgressCallback = std::function<void(const std::string& stage)>;

MeshResult run_mesh_pipeline(const PipelineInput& input, const MeshOptions& options, const ProgressCallback& progress);

}  // namespace hexref
