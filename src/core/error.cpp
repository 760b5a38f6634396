#include "core/error.h"

namespace hexref {

const char* error_kind_name(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::Unreadable: return "unreadable";
    case ErrorKind::EmptyInput: return "empty-input";
    case ErrorKind::Truncated: return "truncated";
    case ErrorKind::Garbage: return "garbage";
    case ErrorKind::UnsupportedFormat: return "unsupported-format";
    case ErrorKind::NonFinite: return "non-finite-coordinate";
    case ErrorKind::DegenerateTriangle: return "degenerate-triangle";
    case ErrorKind::OpenSurface: return "open-surface";
    case ErrorKind::NonManifoldEdge: return "non-manifold-edge";
    case ErrorKind::NonManifoldVertex: return "non-manifold-vertex";
    case ErrorKind::NonOrientable: return "non-orientable";
    case ErrorKind::SelfIntersection: return "self-intersection";
    case ErrorKind::ObjectsIntersect: return "objects-intersect";
    case ErrorKind::OutsideDomain: return "outside-domain";
    case ErrorKind::BadOption: return "bad-option";
    case ErrorKind::ResourceLimit: return "resource-limit";
    case ErrorKind::TimeLimit: return "time-limit";
    case ErrorKind::Interrupted: return "interrupted";
    case ErrorKind::Terminated: return "terminated";
    case ErrorKind::InvariantViolated: return "invariant-violated";
    case ErrorKind::WriteFailed: return "write-failed";
    case ErrorKind::TetgenFailed: return "tetgen-failed";
    case ErrorKind::ScaffoldFailed: return "scaffold-failed";
    case ErrorKind::TopologyMismatch: return "topology-mismatch";
  }
  return "unknown";
}

int exit_code_for(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::ResourceLimit: return 3;
    case ErrorKind::TimeLimit: return 3;
    case ErrorKind::Interrupted: return 130;
    case ErrorKind::Terminated: return 143;
    case ErrorKind::InvariantViolated: return 1;
    default: return 2;
  }
}

Error::Error(ErrorKind kind, std::string message, std::string file, std::vector<int64_t> elements)
    : std::runtime_error(std::move(message)), kind_(kind), file_(std::move(file)), elements_(std::move(elements)) {}

}  // namespace hexref
