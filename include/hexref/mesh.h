// hexref's all-hex mesher (the Bajaj-Karlapalem method): the box around closed triangle surfaces filled with hexes,
// each tagged with its region, interfaces following the surfaces within the rounded tolerance. The same run as
// `hexref mesh` (spec/library.md): domain, resource guard, validation, scaffold and its fallback, subdivision,
// smoothing, the invariants and the JSON report of `hexref mesh --report` (spec/report.md). Deterministic: the same
// input and options give the same mesh, for every thread count.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hexref/types.h"

namespace hexref::api {

enum class ToleranceRounding { Linear, Log, Floor };  // to a power of two of the domain's longest side
enum class Split { Adaptive, Uniform };
// Adaptive leaves next to finer ones: conforming templates or hanging nodes; Auto: templates on the cuboid, hanging
// nodes on a Voronoi scaffold (and Scaffold::Auto takes the cuboid).
enum class Transitions { Auto, Hanging, Templates };
enum class Scaffold { Auto, Cuboid, Voronoi };  // auto: Voronoi for 2+ side-by-side objects, cuboid when it fails
enum class Checks { Cheap, Full };              // which invariants run after meshing
enum class Pillow { Off, Both, Inside, Outside };  // the sides of the interfaces that get a layer (spec/pillowing.md)

// The defaults are `hexref mesh`'s (see `hexref mesh --help` for each option's meaning).
struct MeshOptions {
  int levels = 6;                // subdivision levels; ignored when tolerance > 0
  double tolerance = 0;          // model units, rounded to longest side * 2^-levels
  ToleranceRounding tolerance_rounding = ToleranceRounding::Linear;
  std::optional<std::array<Point, 2>> domain;  // {lo, hi}; none: the bounding box grown by margin, made a cube
  double margin = 0.1;           // relative to the bounding box's longest side
  Split split = Split::Adaptive;
  Transitions transitions = Transitions::Auto;
  Scaffold scaffold = Scaffold::Auto;
  Checks check = Checks::Cheap;
  int smooth = 10;               // centroid smoothing steps with the exact Jacobian gate
  double smooth_quality = 0.3;
  int optimise = 4;
  double optimise_target = 0.5;
  int distance_fit = 4;
  int crease_fit = 16;
  int lift = 60;                 // rounds of the minimum's lift after the crease fit (0: off)
  bool features = true;
  bool feature_capture = true;
  double feature_cos = 0.9;      // normals whose cosine is below this make a feature (25.84 degrees)
  double corner_cos = 0.7;       // a feature is a corner when a normal is within acos(this) of the crease axis
  double merge_angle = -1;       // degrees; < 0: no boundary cell merging
  bool merge_interior = false;
  double cut_clamp = 0.25;
  int extra_levels = 2;          // how many levels deeper a boundary cell may go than the requested levels
  Pillow pillow = Pillow::Off;   // a layer of hexes along the interfaces, `--pillow`
  bool local_refinement = true;  // only the surfaces concerned go deeper (false: the whole mesh)
  bool split_tunnels = false;
  bool topology_raise = true;
  bool thin_part_repair = true;
  double snap_factor = 1.0;
  int threads = 0;               // 0: all cores
  std::uint64_t max_memory = 0;  // bytes; refused (Error "resource-limit") when the estimate exceeds it; 0: no limit
};

struct MeshOutput {
  HexMesh mesh;      // regions filled; hanging nodes listed (none with Split::Uniform or Transitions::Templates)
  bool ok = false;   // every invariant checked after meshing holds
  std::string report_json;  // the report of `hexref mesh --report` (its input.read is empty: no files were read)
};

// Each Surface is one input file's worth of closed components (objects are numbered in order). Throws Error for
// invalid surfaces (open, self-intersecting, ...), bad options and refused resources; failed invariants are not
// thrown (ok is false, the report names them).
HEXREF_API MeshOutput mesh(const std::vector<Surface>& surfaces, const MeshOptions& options = {});

}  // namespace hexref::api
