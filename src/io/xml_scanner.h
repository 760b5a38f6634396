// Just enough XML for VTK files (.vtu meshes, .vti volumes): start, end and empty-element tags with quoted
// attributes; comments, <?...?> and <!...> skipped; text between tags is not interpreted (the caller reads it
// from the positions). Names and values are views into the data, which must outlive the tags.
// Every failure is Error(Truncated) for markup cut short or Error(Garbage) for malformed markup, the message
// "file:line: ...". At most 64 attributes per tag; nothing is allocated beyond them.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace hexref {

struct XmlAttr {
  std::string_view key, value;
};

struct XmlTag {
  std::string_view name;
  std::vector<XmlAttr> attrs;
  bool closing = false, self_closing = false;
  size_t end = 0;  // just past '>'
  std::optional<std::string_view> attr(std::string_view key) const {
    for (const auto& a : attrs)
      if (a.key == key) return a.value;
    return std::nullopt;
  }
};

class XmlScanner {
 public:
  XmlScanner(const std::string& path, std::string_view data) : path_(path), data_(data) {}

  bool next(XmlTag& tag);  // the next tag at or after pos(); false at the end of the data
  size_t pos() const { return pos_; }
  void set_pos(size_t p) { pos_ = p; }
  std::string_view data() const { return data_; }
  [[noreturn]] void fail(ErrorKind kind, const std::string& msg) const;

 private:
  bool starts(std::string_view s) const { return data_.substr(pos_, s.size()) == s; }
  void skip_past(std::string_view s);
  void skip_space();
  std::string_view name();
  void parse_tag(XmlTag& tag);

  const std::string& path_;
  std::string_view data_;
  size_t pos_ = 0;
};

}  // namespace hexref
