#include "io/xml_scanner.h"

#include "io/text_parse.h"

namespace hexref {

namespace {

bool is_name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == ':' ||
         c == '-' || c == '.';
}

}  // namespace

bool XmlScanner::next(XmlTag& tag) {
  for (;;) {
    size_t lt = data_.find('<', pos_);
    if (lt == std::string_view::npos) return false;
    pos_ = lt;
    if (starts("<!--")) {
      skip_past("-->");
    } else if (starts("<?")) {
      skip_past("?>");
    } else if (starts("<!")) {
      skip_past(">");
    } else {
      parse_tag(tag);
      return true;
    }
  }
}

void XmlScanner::fail(ErrorKind kind, const std::string& msg) const {
  throw Error(kind, path_ + ":" + std::to_string(line_of(data_, pos_)) + ": " + msg, path_);
}

void XmlScanner::skip_past(std::string_view s) {
  size_t p = data_.find(s, pos_);
  if (p == std::string_view::npos) fail(ErrorKind::Truncated, "unterminated XML markup");
  pos_ = p + s.size();
}

void XmlScanner::skip_space() {
  while (pos_ < data_.size() && (data_[pos_] == ' ' || data_[pos_] == '\t' || data_[pos_] == '\n' || data_[pos_] == '\r'))
    ++pos_;
}

std::string_view XmlScanner::name() {
  size_t start = pos_;
  while (pos_ < data_.size() && is_name_char(data_[pos_])) ++pos_;
  if (pos_ == start) {
    if (pos_ >= data_.size()) fail(ErrorKind::Truncated, "unterminated XML tag");
    fail(ErrorKind::Garbage, "malformed XML tag");
  }
  return data_.substr(start, pos_ - start);
}

void XmlScanner::parse_tag(XmlTag& tag) {
  tag = XmlTag{};
  ++pos_;  // '<'
  if (pos_ < data_.size() && data_[pos_] == '/') {
    tag.closing = true;
    ++pos_;
  }
  tag.name = name();
  for (;;) {
    skip_space();
    if (pos_ >= data_.size()) fail(ErrorKind::Truncated, "unterminated XML tag");
    char c = data_[pos_];
    if (c == '>') {
      ++pos_;
      break;
    }
    if (c == '/' && pos_ + 1 < data_.size() && data_[pos_ + 1] == '>') {
      tag.self_closing = true;
      pos_ += 2;
      break;
    }
    if (tag.closing) fail(ErrorKind::Garbage, "malformed closing tag");
    XmlAttr a;
    a.key = name();
    skip_space();
    if (pos_ >= data_.size()) fail(ErrorKind::Truncated, "unterminated XML tag");
    if (data_[pos_] != '=') fail(ErrorKind::Garbage, "expected '=' after attribute " + quote_token(a.key));
    ++pos_;
    skip_space();
    if (pos_ >= data_.size()) fail(ErrorKind::Truncated, "unterminated XML tag");
    char q = data_[pos_];
    if (q != '"' && q != '\'') fail(ErrorKind::Garbage, "attribute value must be quoted");
    size_t close = data_.find(q, pos_ + 1);
    if (close == std::string_view::npos) fail(ErrorKind::Truncated, "unterminated attribute value");
    a.value = data_.substr(pos_ + 1, close - pos_ - 1);
    pos_ = close + 1;
    if (tag.attrs.size() > 64) fail(ErrorKind::Garbage, "too many attributes");
    tag.attrs.push_back(a);
  }
  tag.end = pos_;
}

}  // namespace hexref
