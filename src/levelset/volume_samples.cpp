// Sample decoding, zlib/gzip inflation, base64 and the small parsing helpers of the volume readers.
#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "levelset/volume_reader_detail.h"

namespace hexref {

namespace volume_detail {

void fail(ErrorKind kind, const std::string& file, const std::string& what) {
  throw Error(kind, file + ": " + what, file);
}

std::string read_all(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) fail(ErrorKind::Unreadable, path, "is a folder");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(ErrorKind::Unreadable, path, "cannot open");
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) fail(ErrorKind::Unreadable, path, "read error");
  return s.str();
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
  const char* end = word.data() + word.size();
  auto [p, ec] = std::from_chars(word.data() + (word.size() && word[0] == '+' ? 1 : 0), end, d);
  if (ec != std::errc() || p != end || !std::isfinite(d))
    fail(ErrorKind::Garbage, file, field + ": '" + word + "' is not a finite number");
  return d;
}

int64_t parse_count(const std::string& word, const std::string& file, const std::string& field) {
  int64_t n = 0;
  const char* end = word.data() + word.size();
  auto [p, ec] = std::from_chars(word.data(), end, n);
  if (ec != std::errc() || p != end || n < 1)
    fail(ErrorKind::Garbage, file, field + ": '" + word + "' is not a positive integer");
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
    double d = 0;
    const char* b = text.data() + i + (text[i] == '+' ? 1 : 0);
    auto [p, ec] = std::from_chars(b, text.data() + j, d);
    if (ec != std::errc() || p != text.data() + j)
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

int sample_size(SampleType t) {
  switch (t) {
    case SampleType::Int8: case SampleType::UInt8: return 1;
    case SampleType::Int16: case SampleType::UInt16: return 2;
    case SampleType::Int32: case SampleType::UInt32: case SampleType::Float32: return 4;
    case SampleType::Float64: return 8;
  }
  return 1;
}

namespace {
template <class T>
double load(const unsigned char* p, bool swap) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, p, sizeof(T));
  if (swap) std::reverse(b, b + sizeof(T));
  T v;
  std::memcpy(&v, b, sizeof(T));
  return static_cast<double>(v);
}
}  // namespace

std::vector<double> decode_samples(const std::string& bytes, size_t offset, SampleType type, bool big_endian,
                                   int64_t count, const std::string& file) {
  const int64_t size = sample_size(type);
  const int64_t have = offset <= bytes.size() ? static_cast<int64_t>(bytes.size() - offset) : 0;
  if (have / size < count)
    fail(ErrorKind::Truncated, file, "has " + std::to_string(have) + " data bytes, the grid needs " +
                                         std::to_string(count * size));
  const bool swap = big_endian != (std::endian::native == std::endian::big);
  std::vector<double> out(static_cast<size_t>(count));
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data()) + offset;
  for (int64_t i = 0; i < count; ++i, p += size) {
    switch (type) {
      case SampleType::Int8: out[i] = load<int8_t>(p, false); break;
      case SampleType::UInt8: out[i] = load<uint8_t>(p, false); break;
      case SampleType::Int16: out[i] = load<int16_t>(p, swap); break;
      case SampleType::UInt16: out[i] = load<uint16_t>(p, swap); break;
      case SampleType::Int32: out[i] = load<int32_t>(p, swap); break;
      case SampleType::UInt32: out[i] = load<uint32_t>(p, swap); break;
      case SampleType::Float32: out[i] = load<float>(p, swap); break;
      case SampleType::Float64: out[i] = load<double>(p, swap); break;
    }
  }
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
