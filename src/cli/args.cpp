#include "cli/args.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "cli/commands.h"
#include "core/error.h"

namespace hexref::cli {

bool ends_with_png(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".png";
}

Args::Args(const std::vector<std::string>& argv, const std::vector<OptionSpec>& specs) {
  for (size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a.size() < 2 || a[0] != '-' || (a[1] != '-' && a != "-o")) {
      positional_.push_back(a);
      continue;
    }
    std::string name = a, inline_value;
    bool has_inline = false;
    if (const size_t eq = a.find('='); eq != std::string::npos) {
      name = a.substr(0, eq);
      inline_value = a.substr(eq + 1);
      has_inline = true;
    }
    const OptionSpec* spec = nullptr;
    for (const auto& s : specs)
      if (s.name == name) spec = &s;
    if (!spec) throw Error(ErrorKind::BadOption, "unknown option '" + name + "' (see --help)");
    if (!spec->repeatable && values_.count(name)) throw Error(ErrorKind::BadOption, "option " + name + " given twice");
    if (!spec->takes_value) {
      if (has_inline) throw Error(ErrorKind::BadOption, "option " + name + " takes no value");
      values_[name].push_back("");
      continue;
    }
    if (!has_inline) {
      if (i + 1 >= argv.size()) throw Error(ErrorKind::BadOption, "option " + name + " needs a value");
      inline_value = argv[++i];
    }
    values_[name].push_back(inline_value);
  }
}

std::optional<std::string> Args::value(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second.back();
}

const std::vector<std::string>& Args::values(const std::string& name) const {
  static const std::vector<std::string> none;
  auto it = values_.find(name);
  return it == values_.end() ? none : it->second;
}

double Args::number(const std::string& name, double fallback) const {
  auto v = value(name);
  if (!v) return fallback;
  char* end = nullptr;
  errno = 0;
  const double d = std::strtod(v->c_str(), &end);
  if (v->empty() || *end != '\0' || errno == ERANGE || !std::isfinite(d))
    throw Error(ErrorKind::BadOption, "option " + name + " needs a finite number, not '" + *v + "'");
  return d;
}

int Args::integer(const std::string& name, int fallback) const {
  auto v = value(name);
  if (!v) return fallback;
  char* end = nullptr;
  errno = 0;
  const long n = std::strtol(v->c_str(), &end, 10);
  if (v->empty() || *end != '\0' || errno == ERANGE || n < -1000000000L || n > 1000000000L)
    throw Error(ErrorKind::BadOption, "option " + name + " needs an integer, not '" + *v + "'");
  return static_cast<int>(n);
}

std::string help_text(const std::string& usage, const std::vector<OptionSpec>& specs) {
  std::string s = "usage: " + usage + "\n\noptions:\n";
  for (const auto& o : specs) {
    std::string left = "  " + o.name + (o.takes_value ? " X" : "");
    if (left.size() < 26) left.resize(26, ' ');
    s += left + " " + o.help + "\n";
  }
  return s;
}

}  // namespace hexref::cli
