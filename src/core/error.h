// Error: the one exception type for bad input, bad options and refused resources.
// Each error has a named kind (see spec/errors.md), the file and the element indices it concerns.
// Library code throws it; only the CLI turns it into a message and an exit code.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace hexref {

enum class ErrorKind {
  // Reading (exit 2)
  Unreadable, EmptyInput, Truncated, Garbage, UnsupportedFormat, NonFinite,
  // Surface validation (exit 2)
  DegenerateTriangle, OpenSurface, NonManifoldEdge, NonManifoldVertex, NonOrientable,
  SelfIntersection, ObjectsIntersect, OutsideDomain,
  // Usage (exit 2)
  BadOption,
  // Resources (exit 3): over --max-memory (estimated before allocating), out of memory, --time-limit passed
  ResourceLimit, TimeLimit,
  // Stopped by a signal (exit 130 for SIGINT, 143 for SIGTERM: 128 + the signal, as shells report it)
  Interrupted, Terminated,
  // Internal failure of a stage (exit 1): an invariant that the construction should guarantee did not hold
  InvariantViolated,
  // I/O on output (exit 2)
  WriteFailed,
  // The TetGen baseline (S89) failed or died on this input (exit 2)
  TetgenFailed,
  // The Voronoi scaffold (S10-S21) could not reach its acceptance test within its bounds on this input (exit 2)
  ScaffoldFailed,
  // A level set's extracted surface has other components or genus than --expect-components / --expect-genus (exit 2)
  TopologyMismatch,
};

const char* error_kind_name(ErrorKind kind);  // e.g. "non-manifold-edge"
int exit_code_for(ErrorKind kind);            // 1, 2, 3, 130 or 143

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, std::string message, std::string file = {}, std::vector<int64_t> elements = {});
  ErrorKind kind() const { return kind_; }
  const std::string& file() const { return file_; }
  const std::vector<int64_t>& elements() const { return elements_; }
  int exit_code() const { return exit_code_for(kind_); }

 private:
  ErrorKind kind_;
  std::string file_;
  std::vector<int64_t> elements_;
};

}  // namespace hexref
