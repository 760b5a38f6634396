// Paper step S5: the bounding rectilinear domain Omega.
// Arithmetic: doubles; the grown box is nudged outward (nextafter) where rounding would otherwise leave it
// touching the input, so that the strict containment checked by check_inside_domain holds.
#pragma once
#include <optional>
#include <vector>

#include "core/surface.h"
#include "core/vec3.h"

namespace hexref {

// The bounding box of all vertices grown by margin * (the box's longest side) on every side. The margin is
// relative to the LONGEST side, not per axis, so that a flat input (one side zero) still gets a thick
// domain. (The default margin is the CLI's business.) Throws BadOption unless margin is finite and > 0,
// EmptyInput when there is no vertex.
Box3 domain_from_margin(const std::vector<SurfaceObject>& objects, double margin);
Box3 domain_from_margin(const std::vector<const SurfaceMesh*>& surfaces, double margin);

// The cube of side b.longest_side() centred on b (S5 `cubify`); each side is widened where rounding of
// mid +- side/2 would otherwise cut into b, so b stays inside. Shared by `hexref mesh` and `hexref tet2hex`.
Box3 cube_around(const Box3& b);

// The domain of a run (S5): `given` when there is one, else cube_around(domain_from_margin(..., margin)). The one
// rule for `hexref mesh` (its resource guard on the surfaces as read, its run on the validated objects) and
// `hexref tet2hex`.
Box3 choose_domain(const std::vector<const SurfaceMesh*>& surfaces, const std::optional<Box3>& given, double margin);
Box3 choose_domain(const std::vector<SurfaceObject>& objects, const std::optional<Box3>& given, double margin);

}  // namespace hexref
