// Built-in analytic level sets (paper S4 "a level set of known topology"), for examples, tests and the CLI's
// `--level-set`: sphere, torus, a set of disjoint ellipsoids, two blobs, a gyroid cell. Each field is positive
// inside (inside: value >= iso) and comes with its box, its analytic volume and its known topology.
// Arithmetic: doubles (the samples are what the contourer decides on exactly).
#pragma once
#include <functional>
#include <string>

#include "core/vec3.h"
#include "levelset/scalar_volume.h"

namespace hexref {

struct AnalyticLevelSet {
  std::string name;         // canonical description, e.g. "torus:R=1,r=0.35"
  std::function<double(const Vec3&)> field;
  Box3 box;                 // sampled region
  double iso = 0;
  double volume = 0;        // analytic volume of {field >= iso} inside the box
  int components = 0;       // of the surface {field = iso} closed against the box
  int genus = 0;            // summed over the components
};

// spec: NAME[:key=value,...]. Names and keys (defaults):
//   sphere:r=1             torus:R=1,r=0.35             two-blobs:r=0.6,d=1.5 (two spheres, centres d apart)
//   ellipsoids:n=3,a=0.5,b=0.3,c=0.2 (n disjoint ellipsoids in a row)       gyroid:cells=1,t=0 (one cube of
//   side 2 pi * cells, inside sin x cos y + sin y cos z + sin z cos x >= t, closed against the box; its
//   topology is not tabulated: components = genus = -1)
// Throws BadOption for an unknown name or key, or a parameter out of range.
AnalyticLevelSet make_level_set(const std::string& spec);
std::string level_set_names();  // for --help

// Samples the field on a grid of `resolution` samples along the box's longest side (equal spacing on all axes;
// at least 4). Throws BadOption for a resolution outside [4, 1024].
ScalarVolume sample_level_set(const AnalyticLevelSet& ls, int resolution);

}  // namespace hexref
