// InvariantReport: what one check_* function found. Pure data, shared by tests, the pipeline and the CLI.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace hexref {

struct InvariantExample {
  int64_t element = -1;     // the offending entity (hex, vertex, face, triangle ... as the invariant says)
  std::string detail;       // human-readable: ids, positions
};

// What a violation means: an error fails the check; a warning is reported and fails only when the caller is
// strict (`hexref check --strict`; the pipeline and the library's callers are strict by default).
enum class Severity { Error, Warning };
inline const char* severity_name(Severity s) { return s == Severity::Warning ? "warning" : "error"; }

struct InvariantReport {
  std::string id;            // e.g. "I-JAC" (spec/invariants.md)
  std::string description;
  int64_t checked = 0;       // entities examined
  int64_t violations = 0;
  std::vector<InvariantExample> examples;  // at most kMaxExamples
  Severity severity = Severity::Error;

  static constexpr size_t kMaxExamples = 8;
  bool ok() const { return violations == 0; }  // the invariant holds (whatever its severity)
  bool fails(bool strict) const { return !ok() && (strict || severity == Severity::Error); }
  void add_violation(int64_t element, std::string detail) {
    ++violations;
    if (examples.size() < kMaxExamples) examples.push_back({element, std::move(detail)});
  }
};

}  // namespace hexref
