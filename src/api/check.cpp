// include/hexref/check.h on the oracle (invariants/check_mesh.h) and its report (report/oracle_json.h): the same code
// as `hexref check --json` and `hexref compare --json`.
#include "hexref/check.h"

#include "api/boundary.h"
#include "input/load_input.h"
#include "invariants/check_mesh.h"
#include "report/oracle_json.h"
#include "tet2hex/mesh_summary.h"

namespace hexref::api {

namespace {

CheckMeshOptions internal_options(const CheckOptions& o) {
  CheckMeshOptions c;
  c.tolerance = o.tolerance;
  c.surface_tolerance = o.surface_tolerance;
  if (o.domain) c.domain = api_detail::box_of(*o.domain);
  c.allow_cavities = o.allow_cavities;
  c.strict = o.strict;
  return c;
}

}  // namespace

CheckReport check(const HexMesh& mesh, const std::vector<Surface>& surfaces, const CheckOptions& options) {
  return api_detail::guarded([&] {
    const hexref::HexMesh m = api_detail::to_internal(mesh);
    const bool with_surfaces = !surfaces.empty();
    SurfaceExpectation expectation;
    if (with_surfaces) expectation = surface_expectation(prepare_objects(api_detail::named_surfaces(surfaces)));
    const CheckMeshResult result = check_mesh(m, with_surfaces ? &expectation : nullptr, internal_options(options));
    CheckReport report;
    report.ok = result.ok();
    for (const InvariantReport& r : result.invariants)
      report.invariants.push_back({r.id, r.description, severity_name(r.severity), r.ok(), r.fails(result.strict),
                                   r.checked, r.violations});
    report.json = check_json(options.name, m, result, with_surfaces).dump(2);
    return report;
  });
}

CompareReport compare(const HexMesh& a, const HexMesh& b, const std::vector<Surface>& surfaces,
                      const std::string& name_a, const std::string& name_b) {
  return api_detail::guarded([&] {
    const bool with_surfaces = !surfaces.empty();
    LoadedInput input;
    if (with_surfaces) input = prepare_objects(api_detail::named_surfaces(surfaces));
    const MeshSummary sa = summarize_mesh(api_detail::to_internal(a), with_surfaces ? &input : nullptr);
    const MeshSummary sb = summarize_mesh(api_detail::to_internal(b), with_surfaces ? &input : nullptr);
    return CompareReport{sa.check.ok() && sb.check.ok(), compare_json(name_a, sa, name_b, sb, with_surfaces).dump(2)};
  });
}

}  // namespace hexref::api
