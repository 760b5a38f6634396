// Sample decoding, zlib/gzip inflation, base64 and the small parsing helpers of the volume readers.
#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "core/error.h"
#include "io/text_parse.h"
#include "levelset/volume_reader_detail.h"

namespace hexref {

namespace volume_detail {

void fail(ErrorKind kind, const std::string& file, const std::string& what) {
  throw Error(kind, file + ": " + what, file);
}

std::string trim(const std::string& s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::vector<std::string> split_words(const std::string& s) {
  std::vector<std::string> words;
  std::string w;
  for (char c : s) {
    if (std::isspace(static_cast<unsigned char>(c))) {
      if (!w.empty()) words.push_back(w);
      w.clear();
    } else {
      w += c;
    }
  }
  if (!w.empty()) words.push_back(w);
  return words;
}

double parse_double(const std::string& word, const std::string& file, const std::string& field) {
  double d = 0;
  if (!hexref::parse_double(word, d) || !std::isfinite(d))
    fail(ErrorKind::Garbage, file, field + ": '" + word + "' is not a finite number");
  return d;
}

int64_t parse_count(const std::string& word, const std::string& file, const std::string& field) {
  int64_t n = 0;
  if (!parse_int(word, n) || n < 1) fail(ErrorKind::Garbage, file, field + ": '" + word + "' is not a positive integer");
  return n;
}

std::array<double, 3> parse_three(const std::string& value, const std::string& file, const std::string& field) {
  std::string v = value;
  for (char& c : v)
    if (c == ',' || c == '(' || c == ')') c = ' ';
  const std::vector<std::string> w = split_words(v);
  if (w.size() != 3) fail(ErrorKind::Garbage, file, field + " needs 3 numbers, got '" + trim(value) + "'");
  return {parse_double(w[0], file, field), parse_double(w[1], file, field), parse_double(w[2], file, field)};
}

std::string sibling_path(const std::string& header, const std::string& name) {
  const std::filesystem::path p(name);
  if (p.is_absolute()) return name;
  return (std::filesystem::path(header).parent_path() / p).string();
}

void finish_volume(ScalarVolume& v, const std::string& file) {
  constexpr int64_t kMaxSamples = int64_t(1) << 32;
  for (int a = 0; a < 3; ++a)
    if (v.dims[a] < 1) fail(ErrorKind::EmptyInput, file, "the grid has no sample along axis " + std::to_string(a));
  if (v.dims[0] > kMaxSamples / v.dims[1] || v.dims[0] * v.dims[1] > kMaxSamples / v.dims[2])
    fail(ErrorKind::Garbage, file, "grid sizes too large");
  if (!is_finite(v.origin)) fail(ErrorKind::Garbage, file, "origin is not finite");
  for (int a = 0; a < 3; ++a)
    if (!(v.spacing[a] > 0) || !std::isfinite(v.spacing[a]))
      fail(ErrorKind::Garbage, file, "spacing along axis " + std::to_string(a) + " must be positive and finite");
  if (static_cast<int64_t>(v.values.size()) != v.count())
    fail(ErrorKind::Garbage, file, "has " + std::to_string(v.values.size()) + " samples, the grid needs " +
                                       std::to_string(v.count()));
  for (size_t i = 0; i < v.values.size(); ++i)
    if (!std::isfinite(v.values[i]))
      throw Error(ErrorKind::NonFinite, file + ": sample " + std::to_string(i) + " is not finite", file,
                  {static_cast<int64_t>(i)});
  if (v.source.empty()) v.source = file;
}

std::vector<double> parse_ascii_values(const std::string& text, size_t offset, size_t end, int64_t count,
                                       const std::string& file, bool allow_trailing) {
  std::vector<double> out;
  out.reserve(static_cast<size_t>(std::min<int64_t>(count, static_cast<int64_t>(end - offset) / 2 + 1)));
  size_t i = offset;
  while (true) {
    while (i < end && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    if (i >= end) break;
    if (static_cast<int64_t>(out.size()) == count) {
      if (allow_trailing) break;
      fail(ErrorKind::Garbage, file, "more than the " + std::to_string(count) + " values the grid needs");
    }
    size_t j = i;
    while (j < end && !std::isspace(static_cast<unsigned char>(text[j]))) ++j;
    double d = 0;  // nan, inf and overflow parse: finish_volume reports the sample NonFinite
    if (!hexref::parse_double(std::string_view(text).substr(i, j - i), d))
      fail(ErrorKind::Garbage, file, "value " + std::to_string(out.size()) + " '" + text.substr(i, std::min<size_t>(j - i, 20)) +
                                         "' is not a number");
    out.push_back(d);
    i = j;
  }
  if (static_cast<int64_t>(out.size()) < count)
    fail(ErrorKind::Truncated, file, "has " + std::to_string(out.size()) + " values, the grid needs " + std::to_string(count));
  return out;
}

}  // namespace volume_detail

using volume_detail::fail;

std::vector<double> decode_samples(const std::string& bytes, size_t offset, ScalarType type, bool big_endian,
                                   int64_t count, const std::string& file) {
  const int64_t size = scalar_size(type);
  const int64_t have = offset <= bytes.size() ? static_cast<int64_t>(bytes.size() - offset) : 0;
  if (have / size < count)
    fail(ErrorKind::Truncated, file, "has " + std::to_string(have) + " data bytes, the grid needs " +
                                         std::to_string(count * size));
  std::vector<double> out(static_cast<size_t>(count));
  const char* p = bytes.data() + offset;
  for (int64_t i = 0; i < count; ++i, p += size) out[size_t(i)] = load_scalar(type, p, big_endian);
  return out;
}

std::string inflate_bytes(const std::string& compressed, int64_t expected, const std::string& file) {
  z_stream z{};
  if (inflateInit2(&z, 15 + 32) != Z_OK) fail(ErrorKind::ResourceLimit, file, "zlib could not start");
  std::string out;
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(compressed.data()));
  z.avail_in = static_cast<uInt>(compressed.size());
  char buf[1 << 16];
  int rc = Z_OK;
  while (rc != Z_STREAM_END) {
    z.next_out = reinterpret_cast<Bytef*>(buf);
    z.avail_out = sizeof(buf);
    rc = inflate(&z, Z_NO_FLUSH);
    if (rc != Z_OK && rc != Z_STREAM_END) {
      inflateEnd(&z);
      fail(rc == Z_BUF_ERROR ? ErrorKind::Truncated : ErrorKind::Garbage, file,
           std::string("compressed data ") + (rc == Z_BUF_ERROR ? "ends early" : "are corrupt"));
    }
    out.append(buf, sizeof(buf) - z.avail_out);
    if (expected >= 0 && static_cast<int64_t>(out.size()) > expected) break;
    // A gzip file may hold several members (concatenated streams): continue with the next one.
    if (rc == Z_STREAM_END && z.avail_in > 0) {
      inflateReset(&z);
      rc = Z_OK;
    }
  }
  inflateEnd(&z);
  if (expected >= 0 && static_cast<int64_t>(out.size()) != expected)
    fail(static_cast<int64_t>(out.size()) < expected ? ErrorKind::Truncated : ErrorKind::Garbage, file,
         "decompressed to " + std::to_string(out.size()) + " bytes, expected " + std::to_string(expected));
  return out;
}

}  // namespace hexref
