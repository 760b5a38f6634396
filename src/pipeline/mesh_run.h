// What `hexref mesh` does between reading its input and writing its files, as one library call (spec/library.md):
// the domain (S5), the resource guard before validation, validation and orientation (S2-S7), the scaffold choice and
// its fallback (S10-S22), the pipeline with its raise loop (mesh_pipeline.h) and the JSON report (spec/report.md).
// Options hold what the caller chose; what the run derives (the domain, the rounded tolerance, the levels after a
// raise, the scaffold used) is returned, never written back into them. Library code: no printing, no files.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/surface.h"
#include "input/load_input.h"
#include "pipeline/mesh_pipeline.h"
#include "pipeline/resource_estimate.h"
#include "pipeline/scaffold_stage.h"

namespace hexref {

// The input of a run: surfaces as read (validated by the run, after the resource guard, so that an over-ambitious
// tolerance is refused within a second), or objects validated already (a level set's contours, levelset/).
struct MeshSource {
  std::vector<std::pair<std::string, SurfaceMesh>> surfaces;  // (file name for messages, surface); or:
  LoadedInput objects;              // used when `surfaces` is empty
  std::vector<std::string> notes;   // how the input was read: the report's input.read
  nlohmann::json level_set;         // the report's level_set section (levelset/level_set_input.h); null: none
};

enum class ScaffoldChoice {
  Auto,     // Voronoi for two or more side-by-side (not nested) objects, else the cuboid; the cuboid when Voronoi fails
  Cuboid,   // the domain box (S22)
  Voronoi,  // the objects' Voronoi cells split radially into hexes (S10-S21); its failure is the run's error
};
const char* scaffold_choice_name(ScaffoldChoice choice);  // "auto" | "cuboid" | "voronoi"

struct MeshRunOptions {
  MeshOptions mesh;                 // levels or tolerance, split, smoothing, checks; mesh.max_memory: the guard's limit
  std::optional<Box3> domain;       // model units; none: the bounding box grown by `margin`, made a cube (S5)
  double margin = 0.1;              // per side, relative to the bounding box's longest side
  ScaffoldChoice scaffold = ScaffoldChoice::Auto;
  bool stop_after_scaffold = false;  // build the scaffold only (MeshRunResult::scaffold_only), no meshing
  int threads = 0;                  // worker threads for the run; 0: all cores. Output is identical for every count
  // Seconds; 0: none. Reported only: the deadline is process-wide and armed by the caller (core/cancel.h
  // arm_time_limit), so that it also covers reading; the run honours it at its cancellation points.
  double time_limit = 0;
};

// A stage name and the fraction of it done: 0 when the stage begins; NaN for a line of detail inside it (the Voronoi
// scaffold's site loop and block shaping). Called on the caller's thread.
using StageProgress = std::function<void(const std::string& stage, double fraction)>;

struct MeshRunResult {
  MeshResult mesh;                  // the mesh and everything measured (empty with stop_after_scaffold)
  std::optional<ScaffoldOnly> scaffold_only;  // with stop_after_scaffold
  nlohmann::json report;            // the JSON report (spec/report.md)
  LoadedInput input;                // the validated, oriented objects
  Box3 domain;                      // model units
  std::string scaffold;             // used: "cuboid" | "voronoi"
  std::string scaffold_fallback;    // auto only: why the Voronoi scaffold failed (then the cuboid was used); empty: it did not
  ResourceEstimate estimate;        // the guard's, before validation
  bool ok() const { return scaffold_only ? scaffold_only->ok : mesh.ok(); }  // every invariant holds
};

// Throws hexref::Error (spec/errors.md): the input's validation errors, BadOption, ResourceLimit over
// options.mesh.max_memory, ScaffoldFailed (asked for Voronoi by name), Interrupted / TimeLimit (core/cancel.h).
// Invariant failures are not thrown: they are in the result (ok() false) and the report.
MeshRunResult run_mesh(MeshSource source, const MeshRunOptions& options, const StageProgress& progress = {});

}  // namespace hexref
