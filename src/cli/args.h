// A small, strict command-line parser: every option is declared, unknown ones and missing values are
// named errors (BadOption, exit 2). Options may repeat when declared so (values kept in order).
#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace hexref::cli {

struct OptionSpec {
  std::string name;      // "--levels"
  bool takes_value = true;
  std::string help;      // one line for --help
  bool repeatable = false;
};

class Args {
 public:
  Args(const std::vector<std::string>& argv, const std::vector<OptionSpec>& specs);
  const std::vector<std::string>& positional() const { return positional_; }
  bool has(const std::string& name) const { return values_.count(name) > 0; }
  std::optional<std::string> value(const std::string& name) const;
  const std::vector<std::string>& values(const std::string& name) const;
  double number(const std::string& name, double fallback) const;
  int integer(const std::string& name, int fallback) const;

 private:
  std::vector<std::string> positional_;
  std::map<std::string, std::vector<std::string>> values_;
};

std::string help_text(const std::string& usage, const std::vector<OptionSpec>& specs);

}  // namespace hexref::cli
