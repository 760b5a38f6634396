// The text forms of option values that are more than a number: each parser names the option in its BadOption error.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "cli/args.h"
#include "core/vec3.h"
#include "subdivide/tolerance.h"

namespace hexref::cli {

// "x0,y0,z0,x1,y1,z1" (spaces around numbers allowed). Throws BadOption on bad syntax, non-finite values, or
// unless x0 < x1, y0 < y1 and z0 < z1.
Box3 parse_domain(const std::string& text);
// --domain parsed when given.
std::optional<Box3> domain_option(const Args& args);
// "linear" | "log" | "floor" (--tolerance-rounding).
ToleranceRounding parse_rounding(const std::string& text);
// "4G", "512M", "2.5GiB", "1000000" (bytes).
uint64_t parse_bytes(const std::string& text, const std::string& option);

}  // namespace hexref::cli
