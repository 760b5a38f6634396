#include "io/hex_io_detail.h"
#include "core/cancel.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sys/stat.h>

namespace hexref::detail {

// ---- Output --------------------------------------------------------------------------------------

OutBuffer::OutBuffer(std::FILE* file, std::string path)
    : file_(file), path_(std::move(path)), buf_(new char[kCapacity]) {}

void OutBuffer::flush() {
  check_cancelled();  // a stop while writing: the exception removes the temporary (io/atomic_file.h)
  if (len_ == 0) return;
  if (std::fwrite(buf_.get(), 1, len_, file_) != len_) {
    int err = errno;
    throw Error(ErrorKind::WriteFailed, "cannot write " + path_ + ": " + std::strerror(err ? err : EIO), path_);
  }
  len_ = 0;
}

void OutBuffer::finish() { flush(); }

void OutBuffer::put(std::string_view s) {
  if (s.size() > kCapacity / 2) {
    flush();
    len_ = 0;
    if (std::fwrite(s.data(), 1, s.size(), file_) != s.size())
      throw Error(ErrorKind::WriteFailed, "cannot write " + path_, path_);
    return;
  }
  reserve(s.size());
  std::memcpy(buf_.get() + len_, s.data(), s.size());
  len_ += s.size();
}

void OutBuffer::put_int(int64_t v) {
  reserve(24);
  auto r = std::to_chars(buf_.get() + len_, buf_.get() + kCapacity, v);
  len_ = static_cast<size_t>(r.ptr - buf_.get());
}

void OutBuffer::put_double(double v) {
  reserve(32);
  auto r = std::to_chars(buf_.get() + len_, buf_.get() + kCapacity, v);  // shortest round-trip
  len_ = static_cast<size_t>(r.ptr - buf_.get());
}

void Base64Writer::emit(const unsigned char* p, size_t n) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  uint32_t b = uint32_t(p[0]) << 16;
  if (n > 1) b |= uint32_t(p[1]) << 8;
  if (n > 2) b |= p[2];
  if (nchunk_ + 4 > sizeof chunk_) {
    out_.put(std::string_view(chunk_, nchunk_));
    nchunk_ = 0;
  }
  chunk_[nchunk_++] = kAlphabet[(b >> 18) & 63];
  chunk_[nchunk_++] = kAlphabet[(b >> 12) & 63];
  chunk_[nchunk_++] = n > 1 ? kAlphabet[(b >> 6) & 63] : '=';
  chunk_[nchunk_++] = n > 2 ? kAlphabet[b & 63] : '=';
}

void Base64Writer::write(const void* data, size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  while (n > 0 && npending_ > 0 && npending_ < 3) {
    pending_[npending_++] = *p++;
    --n;
  }
  if (npending_ == 3) {
    emit(pending_, 3);
    npending_ = 0;
  }
  for (; n >= 3; n -= 3, p += 3) emit(p, 3);
  for (; n > 0; --n) pending_[npending_++] = *p++;
}

void Base64Writer::finish() {
  if (npending_ > 0) emit(pending_, npending_);
  npending_ = 0;
  out_.put(std::string_view(chunk_, nchunk_));
  nchunk_ = 0;
}

// ---- Input ---------------------------------------------------------------------------------------

static bool is_space(char c) { return c == ' ' || c == '\n' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

Cursor::Cursor(const std::string& file, std::string_view data, size_t begin, size_t end)
    : file_(file), data_(data), pos_(std::min(begin, data.size())), end_(std::min(end, data.size())) {
  if (pos_ > end_) pos_ = end_;
}

void Cursor::skip_space() {
  while (pos_ < end_) {
    char c = data_[pos_];
    if (is_space(c)) {
      ++pos_;
    } else if (comment_ && c == comment_) {
      while (pos_ < end_ && data_[pos_] != '\n') ++pos_;
    } else {
      break;
    }
  }
}

bool Cursor::at_end() {
  skip_space();
  return pos_ >= end_;
}

void Cursor::fail(ErrorKind kind, const std::string& message, std::vector<int64_t> elements) const {
  throw Error(kind, file_ + ":" + std::to_string(line_of(data_, pos_)) + ": " + message, file_, std::move(elements));
}

std::string_view Cursor::token(std::string_view what) {
  skip_space();
  if (pos_ >= end_) fail(ErrorKind::Truncated, "unexpected end of file, expected " + std::string(what));
  size_t start = pos_;
  while (pos_ < end_ && !is_space(data_[pos_])) ++pos_;
  return data_.substr(start, pos_ - start);
}

std::string_view Cursor::peek() {
  skip_space();
  size_t p = pos_;
  while (p < end_ && !is_space(data_[p])) ++p;
  return data_.substr(pos_, p - pos_);
}

void Cursor::expect(std::string_view keyword) {
  size_t start = pos_;
  std::string_view t = token(keyword);
  if (t != keyword) {
    pos_ = start;
    skip_space();
    fail(ErrorKind::Garbage, "expected '" + std::string(keyword) + "', got " + quote_token(t));
  }
}

// The fast paths below parse the number in place and accept it only when it ends the token (whitespace or the
// end follows) and is acceptable; anything else goes the general way, which makes the same decision and names it.
// A leading '+' (from_chars refuses it) takes the general way too.
bool Cursor::number_in_place(int64_t& out) {
  skip_space();
  if (pos_ >= end_ || data_[pos_] == '+') return false;
  const char* end = data_.data() + end_;
  const auto r = std::from_chars(data_.data() + pos_, end, out);
  if (r.ec != std::errc() || (r.ptr != end && !is_space(*r.ptr))) return false;
  pos_ = static_cast<size_t>(r.ptr - data_.data());
  return true;
}

bool Cursor::number_in_place(double& out) {
  skip_space();
  if (pos_ >= end_ || data_[pos_] == '+') return false;
  const char* end = data_.data() + end_;
  const auto r = std::from_chars(data_.data() + pos_, end, out, std::chars_format::general);
  if (r.ec != std::errc() || (r.ptr != end && !is_space(*r.ptr)) || !std::isfinite(out)) return false;
  pos_ = static_cast<size_t>(r.ptr - data_.data());
  return true;
}

int64_t Cursor::integer(std::string_view what, int64_t lo, int64_t hi) {
  const size_t start = pos_;
  if (int64_t v; number_in_place(v)) {
    if (v >= lo && v <= hi) return v;
    pos_ = start;
  }
  std::string_view t = token(what);
  int64_t v = 0;
  if (!parse_int(t, v)) {
    pos_ -= t.size();
    fail(ErrorKind::Garbage, "expected an integer (" + std::string(what) + "), got " + quote_token(t));
  }
  if (v < lo || v > hi) {
    pos_ -= t.size();
    fail(ErrorKind::Garbage, std::string(what) + " " + std::to_string(v) + " out of range [" + std::to_string(lo) +
                                 ", " + std::to_string(hi) + "]");
  }
  return v;
}

double Cursor::real(std::string_view what, int64_t element) {
  const size_t start = pos_;
  if (double v; number_in_place(v)) return v;
  pos_ = start;
  std::string_view t = token(what);
  double v = 0;
  const bool ok = parse_double(t, v);
  if (ok && std::isfinite(v)) return v;
  // Failure path only: compose the message (keeps the hot path free of allocations).
  std::string named(what);
  std::vector<int64_t> elements;
  if (element >= 0) {
    named.append(1, ' ').append(std::to_string(element));
    elements.push_back(element);
  }
  pos_ -= t.size();
  if (!ok) fail(ErrorKind::Garbage, "expected a number (" + named + "), got " + quote_token(t), elements);
  fail(ErrorKind::NonFinite, named + " is not finite: " + quote_token(t), elements);
}

std::string_view Cursor::rest_of_line() {
  size_t start = pos_;
  while (pos_ < end_ && data_[pos_] != '\n') ++pos_;
  std::string_view line = data_.substr(start, pos_ - start);
  if (pos_ < end_) ++pos_;
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  return line;
}

void Cursor::check_count(int64_t count, size_t min_bytes, std::string_view what) {
  if (count < 0) fail(ErrorKind::Garbage, "negative count of " + std::string(what));
  // n items of m bytes need n*m - 1 bytes: the last one needs no separator.
  if (static_cast<uint64_t>(count) > (remaining() + 1) / std::max<size_t>(min_bytes, 1))
    fail(ErrorKind::Truncated, std::to_string(count) + " " + std::string(what) + " cannot fit into the rest of the file");
}

// ---- Mesh checks ---------------------------------------------------------------------------------

void check_writable(const HexMesh& m, const std::string& path) {
  auto bad = [&](const std::string& msg, int64_t element) {
    throw Error(ErrorKind::InvariantViolated, "cannot write " + path + ": " + msg, path, {element});
  };
  if (m.vertices.size() > UINT32_MAX) bad("too many vertices", -1);
  const uint64_t n = m.vertices.size();
  for (size_t i = 0; i < m.vertices.size(); ++i)
    if (!is_finite(m.vertices[i])) bad("vertex " + std::to_string(i) + " is not finite", static_cast<int64_t>(i));
  for (size_t h = 0; h < m.hexes.size(); ++h)
    for (uint32_t v : m.hexes[h])
      if (v >= n) bad("hex " + std::to_string(h) + " uses vertex " + std::to_string(v) + " of " + std::to_string(n), int64_t(h));
  if (!m.region.empty() && m.region.size() != m.hexes.size()) bad("region has the wrong length", -1);
  if (!m.level.empty() && m.level.size() != m.hexes.size()) bad("level has the wrong length", -1);
  for (size_t h = 0; h < m.region.size(); ++h)
    if (m.region[h] < 0 || m.region[h] == INT32_MAX) bad("hex " + std::to_string(h) + " has a negative region", int64_t(h));
  for (size_t h = 0; h < m.level.size(); ++h)
    if (m.level[h] < 0) bad("hex " + std::to_string(h) + " has a negative level", int64_t(h));
  for (size_t i = 0; i < m.hanging.size(); ++i) {
    const HangingNode& g = m.hanging[i];
    if (g.kind != 2 && g.kind != 4) bad("hanging node " + std::to_string(i) + " has kind " + std::to_string(g.kind), int64_t(i));
    bool ok = g.vertex < n;
    for (int k = 0; k < g.kind; ++k) ok = ok && g.masters[k] < n;
    if (!ok) bad("hanging node " + std::to_string(i) + " uses a vertex out of range", int64_t(i));
  }
}

void check_read(const HexMesh& m, const std::string& path) {
  auto bad = [&](const std::string& msg) { throw Error(ErrorKind::Garbage, path + ": " + msg, path); };
  if (!m.region.empty() && m.region.size() != m.hexes.size()) bad("region has the wrong number of values");
  if (!m.level.empty() && m.level.size() != m.hexes.size()) bad("level has the wrong number of values");
}

void put_hanging(OutBuffer& out, const HexMesh& m) {
  out.put("hanging ");
  out.put_int(static_cast<int64_t>(m.hanging.size()));
  out.put('\n');
  for (const HangingNode& g : m.hanging) {
    out.put_int(int64_t(g.vertex) + 1);
    out.put(' ');
    out.put_int(g.kind);
    for (int k = 0; k < g.kind; ++k) {
      out.put(' ');
      out.put_int(int64_t(g.masters[k]) + 1);
    }
    out.put('\n');
  }
}

void read_hanging(Cursor& in, HexMesh& m) {
  int64_t count = in.integer("hanging node count", 0);
  in.check_count(count, 8, "hanging nodes");
  const int64_t n = static_cast<int64_t>(m.vertices.size());
  m.hanging.reserve(static_cast<size_t>(count));
  for (int64_t i = 0; i < count; ++i) {
    HangingNode g;
    auto vertex = [&](const char* what) {
      int64_t v = in.integer(what);
      if (v < 1 || v > n)
        in.fail(ErrorKind::Garbage, "hanging node " + std::to_string(i + 1) + ": vertex " + std::to_string(v) +
                                        " out of range 1.." + std::to_string(n), {i + 1});
      return static_cast<uint32_t>(v - 1);
    };
    g.vertex = vertex("hanging vertex");
    int64_t kind = in.integer("hanging kind");
    if (kind != 2 && kind != 4)
      in.fail(ErrorKind::Garbage, "hanging node " + std::to_string(i + 1) + ": kind must be 2 or 4", {i + 1});
    g.kind = static_cast<uint8_t>(kind);
    for (int k = 0; k < kind; ++k) g.masters[k] = vertex("hanging master");
    m.hanging.push_back(g);
  }
}

// ---- IdMap ---------------------------------------------------------------------------------------

void IdMap::build(const std::vector<int64_t>& ids, const std::string& file, const char* what) {
  order_.resize(ids.size());
  for (size_t i = 0; i < ids.size(); ++i) order_[i] = static_cast<uint32_t>(i);
  bool ascending = std::is_sorted(ids.begin(), ids.end());
  if (!ascending)
    std::sort(order_.begin(), order_.end(), [&](uint32_t a, uint32_t b) { return ids[a] < ids[b]; });
  sorted_.resize(ids.size());
  for (size_t k = 0; k < ids.size(); ++k) sorted_[k] = ids[order_[k]];
  for (size_t k = 1; k < sorted_.size(); ++k)
    if (sorted_[k] == sorted_[k - 1])
      throw Error(ErrorKind::Garbage, file + ": " + what + " id " + std::to_string(sorted_[k]) + " is used twice", file,
                  {sorted_[k]});
  dense_.clear();
  if (!sorted_.empty()) {
    min_ = sorted_.front();
    uint64_t span = static_cast<uint64_t>(sorted_.back() - min_) + 1;
    if (span <= 4 * sorted_.size() + 1024) {  // dense enough: a direct table is faster than binary search
      dense_.assign(span, 0);
      for (size_t k = 0; k < sorted_.size(); ++k) dense_[static_cast<size_t>(sorted_[k] - min_)] = uint32_t(k + 1);
      sorted_.clear();
      sorted_.shrink_to_fit();
    }
  }
}

int64_t IdMap::index(int64_t id) const {
  if (!dense_.empty()) {
    if (id < min_ || static_cast<uint64_t>(id - min_) >= dense_.size()) return -1;
    return int64_t(dense_[static_cast<size_t>(id - min_)]) - 1;
  }
  auto it = std::lower_bound(sorted_.begin(), sorted_.end(), id);
  return (it != sorted_.end() && *it == id) ? it - sorted_.begin() : -1;
}

}  // namespace hexref::detail
