// Paper S4 end to end up to the normal input path: a scalar volume and one or more isovalues -> one closed
// surface per isovalue (contour.h), component handling for real scans (keep the largest, drop small ones), the
// "known topology" check, then the surfaces go through prepare_objects (input/load_input.h) like files.
// Several isovalues give nested objects: {value >= iso2} lies inside {value >= iso1} for iso1 < iso2.
// Arithmetic: integer counts; volumes are double sums (reported and used to drop components only).
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/surface.h"
#include "input/load_input.h"
#include "levelset/contour.h"
#include "levelset/scalar_volume.h"

namespace hexref {

struct LevelSetOptions {
  std::vector<double> isos;
  std::optional<double> pad_value;      // default: default_pad_value()
  int pad_layers = 1;                   // padding ramp width in samples (contour.h)
  // Default: MC33 for one isovalue, tetrahedra for several (their surfaces cannot cross; spec/levelset.md).
  std::optional<ContourMethod> method;
  bool keep_largest = false;            // per isovalue: only the component with the most triangles
  int64_t min_component_triangles = 0;  // drop components with fewer triangles
  double min_component_volume = 0;      // drop components enclosing less volume (model units^3)
  // Known topology: empty (no check), one value for every isovalue, or one per isovalue (in --iso order).
  std::vector<int64_t> expect_genus, expect_components;
};

struct SurfaceSummary {
  int64_t triangles = 0, vertices = 0, components = 0;
  int64_t euler = 0;  // summed over components
  int64_t genus = 0;  // summed over components, (2 - chi) / 2 each
  double volume = 0;  // enclosed volume summed over components (outer shells positive, inner shells negative)
  int64_t largest_component_triangles = 0;
};

struct IsoSurface {
  double iso = 0;
  std::string label;       // "<source>@iso=<value>", the "file" name of its objects
  SurfaceMesh mesh;        // after component handling
  ContourStats contour;
  SurfaceSummary extracted;  // all components
  SurfaceSummary kept;       // after --keep-largest / --min-component-*
};

SurfaceSummary summarize_surface(const std::string& label, const SurfaceMesh& mesh);
ContourMethod contour_method(const LevelSetOptions& options);

// Contours every isovalue (distinct, finite; BadOption otherwise) and applies the component options.
// Throws EmptyInput when an isovalue gives no surface (or none is kept).
std::vector<IsoSurface> extract_level_sets(const ScalarVolume& volume, const LevelSetOptions& options);

// TopologyMismatch naming the isovalue and what was found, when a kept surface differs from the expectation.
void check_expected_topology(const std::vector<IsoSurface>& surfaces, const LevelSetOptions& options);

// The surfaces as prepare_objects input (moves the meshes out).
LoadedInput prepare_level_sets(std::vector<IsoSurface>& surfaces);

nlohmann::json level_set_json(const ScalarVolume& volume, const LevelSetOptions& options,
                              const std::vector<IsoSurface>& surfaces, double pad);

}  // namespace hexref
