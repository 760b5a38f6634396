#include "cli/option_values.h"

#include <cctype>
#include <cmath>
#include <cstdlib>

#include "core/error.h"

namespace hexref::cli {

Box3 parse_domain(const std::string& text) {
  auto bad = [&](const std::string& why) {
    return Error(ErrorKind::BadOption, "bad domain '" + text + "': " + why + " (expected x0,y0,z0,x1,y1,z1)");
  };
  double v[6];
  size_t pos = 0;
  // A seventh field stays inside the sixth and fails its parse.
  for (int i = 0; i < 6; ++i) {
    const size_t end = i < 5 ? text.find(',', pos) : text.size();
    if (end == std::string::npos) throw bad("expected 6 comma-separated numbers");
    const std::string field = text.substr(pos, end - pos);
    const char* s = field.c_str();
    char* stop = nullptr;
    v[i] = std::strtod(s, &stop);
    while (*stop == ' ' || *stop == '\t') ++stop;
    if (stop == s || *stop != '\0' || field.find_first_not_of(" \t") == std::string::npos)
      throw bad("'" + field + "' is not a number");
    if (!std::isfinite(v[i])) throw bad("'" + field + "' is not finite");
    pos = end + 1;
  }
  Box3 box{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}};
  for (int k = 0; k < 3; ++k)
    if (!(box.lo[k] < box.hi[k])) throw bad("lower corner must be below upper corner on every axis");
  return box;
}

std::optional<Box3> domain_option(const Args& args) {
  if (!args.has("--domain")) return std::nullopt;
  return parse_domain(*args.value("--domain"));
}

ToleranceRounding parse_rounding(const std::string& text) {
  if (text == "linear") return ToleranceRounding::Linear;
  if (text == "log") return ToleranceRounding::Log;
  if (text == "floor") return ToleranceRounding::Floor;
  throw Error(ErrorKind::BadOption, "--tolerance-rounding must be linear, log or floor, not '" + text + "'");
}

uint64_t parse_bytes(const std::string& text, const std::string& option) {
  size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (...) {
    used = 0;
  }
  std::string unit = text.substr(used);
  for (char& c : unit) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  double scale = 0;
  if (unit.empty() || unit == "B") scale = 1;
  else if (unit == "K" || unit == "KB" || unit == "KIB") scale = 1024.0;
  else if (unit == "M" || unit == "MB" || unit == "MIB") scale = 1024.0 * 1024;
  else if (unit == "G" || unit == "GB" || unit == "GIB") scale = 1024.0 * 1024 * 1024;
  else if (unit == "T" || unit == "TB" || unit == "TIB") scale = 1024.0 * 1024 * 1024 * 1024;
  if (used == 0 || scale == 0 || !(value > 0) || !std::isfinite(value * scale) || value * scale > 1.8e19)
    throw Error(ErrorKind::BadOption, option + " must be a size such as 4G, 512M or 1000000 (bytes), not '" + text + "'");
  return static_cast<uint64_t>(value * scale);
}

}  // namespace hexref::cli
