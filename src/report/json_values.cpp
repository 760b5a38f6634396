#include "report/json_values.h"

namespace hexref {

nlohmann::json vec3_json(const Vec3& p) { return {p.x, p.y, p.z}; }

nlohmann::json objects_json(const LoadedInput& input, const std::vector<std::string>& read_notes) {
  nlohmann::json objects = nlohmann::json::array();
  for (size_t k = 0; k < input.objects.size(); ++k) {
    const auto& t = input.info[k].topology;
    const auto& o = input.info[k].orientation;
    objects.push_back({{"id", k + 1},
                       {"file", input.objects[k].file},
                       {"component", input.objects[k].component},
                       {"triangles", t.triangles},
                       {"vertices", t.vertices},
                       {"edges", t.edges},
                       {"euler", t.euler},
                       {"genus", t.genus},
                       {"volume", t.signed_volume},
                       {"volume_exact", t.signed_volume_exact.get_str()},
                       {"bbox", {vec3_json(t.bbox.lo), vec3_json(t.bbox.hi)}},
                       {"nesting_depth", o.nesting_depth},
                       {"repairs",
                        {{"triangles_flipped_for_consistency", o.triangles_flipped_for_consistency},
                         {"flipped_outward", o.flipped_globally}}}});
  }
  return {{"read", read_notes}, {"objects", objects}, {"checks_passed", input.validation.checks_passed}};
}

nlohmann::json validity_json(const JacobianSummary& q) {
  return {{"valid", q.valid},
          {"invalid_corner", q.invalid_corner},
          {"invalid_interior", q.invalid_interior},
          {"degenerate", q.degenerate},
          {"min_distortion", q.min_distortion}};
}

nlohmann::json invariant_json(const InvariantReport& r) {
  nlohmann::json examples = nlohmann::json::array();
  for (const auto& e : r.examples) examples.push_back({{"element", e.element}, {"detail", e.detail}});
  return {{"id", r.id}, {"description", r.description}, {"ok", r.ok()}, {"severity", severity_name(r.severity)},
          {"checked", r.checked}, {"violations", r.violations}, {"examples", examples}};
}

}  // namespace hexref
