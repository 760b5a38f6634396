#include "io/vtk_binary.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <climits>
#include <cstring>

#include "core/error.h"

namespace hexref::vtk_xml {

namespace {

[[noreturn]] void fail(ErrorKind kind, const Where& at, const std::string& message) {
  throw Error(kind, at.where + ": " + message, at.file);
}

std::string str(uint64_t v) { return std::to_string(v); }

// A deflate stream expands at most 1032:1 (zlib's technical notes); a declared size above that is a lie, refused
// before anything is allocated for it.
constexpr uint64_t kMaxInflateRatio = 1032;

// One zlib object for all blocks of an array (inflateReset between them: no allocation per 32 KiB block).
class Inflater {
 public:
  explicit Inflater(const Where& at) : at_(at) {
    if (inflateInit(&z_) != Z_OK) fail(ErrorKind::ResourceLimit, at_, "zlib could not start");
  }
  ~Inflater() { inflateEnd(&z_); }
  Inflater(const Inflater&) = delete;
  Inflater& operator=(const Inflater&) = delete;

  // Inflates block `index` (exactly one zlib stream filling `in`) into exactly out[0, size).
  void block(std::string_view in, char* out, size_t size, uint64_t index) {
    inflateReset(&z_);
    auto* next_in = reinterpret_cast<const Bytef*>(in.data());
    auto* next_out = reinterpret_cast<Bytef*>(out);
    size_t left_in = in.size(), left_out = size;
    int rc = Z_OK;
    const std::string name = "compressed block " + str(index);
    while (rc == Z_OK) {
      // zlib counts in uInt: feed a block larger than 4 GiB in slices.
      const uInt feed_in = static_cast<uInt>(std::min<size_t>(left_in, UINT_MAX));
      const uInt feed_out = static_cast<uInt>(std::min<size_t>(left_out, UINT_MAX));
      z_.next_in = const_cast<Bytef*>(next_in);
      z_.avail_in = feed_in;
      z_.next_out = next_out;
      z_.avail_out = feed_out;
      rc = inflate(&z_, Z_NO_FLUSH);
      const size_t used_in = feed_in - z_.avail_in, made = feed_out - z_.avail_out;
      next_in += used_in, left_in -= used_in, next_out += made, left_out -= made;
      if (rc == Z_OK && used_in == 0 && made == 0) rc = Z_BUF_ERROR;  // no progress: out of input or of room
    }
    if (rc == Z_MEM_ERROR) fail(ErrorKind::ResourceLimit, at_, name + ": zlib is out of memory");
    if (rc == Z_STREAM_END) {
      if (left_out != 0)
        fail(ErrorKind::Garbage, at_, name + " inflates to " + str(size - left_out) + " bytes, the header says " + str(size));
      if (left_in != 0) fail(ErrorKind::Garbage, at_, name + " has " + str(left_in) + " bytes after its zlib stream");
      return;
    }
    if (rc == Z_BUF_ERROR && left_out == 0 && left_in == 0) rc = needs_more(rc);  // output full, or only a trailer cut?
    if (rc == Z_BUF_ERROR && left_out == 0)
      fail(ErrorKind::Garbage, at_, name + " inflates to more than the " + str(size) + " bytes the header says");
    if (rc == Z_BUF_ERROR || rc == kNeedsInput) fail(ErrorKind::Truncated, at_, name + " ends inside its zlib stream");
    fail(ErrorKind::Garbage, at_, name + " is not a valid zlib stream" + (z_.msg ? std::string(" (") + z_.msg + ")" : ""));
  }

 private:
  // The output is full and the input used up: one spare output byte tells a stream that would give more (the
  // header's size is wrong: Z_BUF_ERROR stays) from one that only lacks input, e.g. its checksum (Truncated).
  int needs_more(int rc) {
    Bytef spare = 0;
    z_.next_out = &spare;
    z_.avail_out = 1;
    const int more = inflate(&z_, Z_NO_FLUSH);
    if (z_.avail_out == 0) return rc;
    return more == Z_BUF_ERROR || more == Z_OK ? kNeedsInput : more;
  }
  static constexpr int kNeedsInput = 1000;  // not a zlib code

  const Where& at_;
  z_stream z_{};
};

std::string uncompressed_data(std::string_view bytes, const BinaryLayout& l, const Where& at) {
  const uint64_t n = header_int(bytes, 0, l, at);
  const size_t have = bytes.size() - size_t(l.header_bytes);
  if (n > have) fail(ErrorKind::Truncated, at, "the header says " + str(n) + " bytes, " + str(have) + " follow");
  return std::string(bytes.substr(size_t(l.header_bytes), size_t(n)));
}

std::string compressed_data(std::string_view bytes, const BinaryLayout& l, const Where& at) {
  const size_t header = compressed_header_size(bytes, l, at);
  const uint64_t blocks = header_int(bytes, 0, l, at), block = header_int(bytes, 1, l, at);
  const uint64_t last = header_int(bytes, 2, l, at);
  if (blocks > 0 && block == 0) fail(ErrorKind::Garbage, at, "compressed header: block size 0");
  if (last > block)
    fail(ErrorKind::Garbage, at, "compressed header: last block size " + str(last) + " exceeds the block size " + str(block));
  std::string out;
  Inflater inflater(at);
  size_t offset = header;
  for (uint64_t b = 0; b < blocks; ++b) {
    const uint64_t csize = header_int(bytes, 3 + b, l, at);
    const uint64_t usize = b + 1 == blocks && last != 0 ? last : block;
    if (csize > bytes.size() - offset)
      fail(ErrorKind::Truncated, at, "compressed block " + str(b) + " needs " + str(csize) + " bytes, " +
                                         str(bytes.size() - offset) + " follow");
    if (usize / kMaxInflateRatio > csize)
      fail(ErrorKind::Garbage, at, "compressed block " + str(b) + ": " + str(csize) + " bytes cannot inflate to " + str(usize));
    const size_t start = out.size();
    out.resize(start + size_t(usize));
    inflater.block(bytes.substr(offset, size_t(csize)), out.data() + start, size_t(usize), b);
    offset += size_t(csize);
  }
  return out;
}

constexpr int8_t kBad = -1, kPad = -2, kSpace = -3;  // base64 table entries besides 0..63

}  // namespace

std::string decode_base64(std::string_view text, const Where& at) {
  static const auto kTable = [] {
    std::array<int8_t, 256> t{};
    t.fill(kBad);
    const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for (int i = 0; i < 64; ++i) t[static_cast<unsigned char>(alphabet[i])] = int8_t(i);
    t['='] = kPad;
    for (unsigned char c : {' ', '\n', '\r', '\t', '\f', '\v'}) t[c] = kSpace;
    return t;
  }();
  std::string out(text.size() / 4 * 3 + 3, '\0');
  char* dst = out.data();
  int8_t group[4];
  int n = 0;
  for (char c : text) {
    const int8_t v = kTable[static_cast<unsigned char>(c)];
    if (v == kSpace) continue;
    if (v == kBad) fail(ErrorKind::Garbage, at, "base64 data contain " + std::string(1, c == '\0' ? '?' : c));
    group[n++] = v;
    if (n < 4) continue;
    n = 0;
    if (group[0] < 0 || group[1] < 0 || (group[2] < 0 && group[3] >= 0)) fail(ErrorKind::Garbage, at, "malformed base64 padding");
    const uint32_t bits = uint32_t(group[0]) << 18 | uint32_t(group[1]) << 12 | uint32_t(std::max<int8_t>(group[2], 0)) << 6 |
                          uint32_t(std::max<int8_t>(group[3], 0));
    *dst++ = static_cast<char>(bits >> 16);
    if (group[2] >= 0) *dst++ = static_cast<char>(bits >> 8 & 0xff);
    if (group[3] >= 0) *dst++ = static_cast<char>(bits & 0xff);
  }
  if (n != 0) fail(ErrorKind::Truncated, at, "base64 data end inside a 4-character group");
  out.resize(static_cast<size_t>(dst - out.data()));
  return out;
}

uint64_t header_int(std::string_view bytes, size_t index, const BinaryLayout& l, const Where& at) {
  const size_t size = size_t(l.header_bytes);
  if (index >= bytes.size() / size) fail(ErrorKind::Truncated, at, "binary array header ends early");
  unsigned char b[8] = {};
  std::memcpy(b, bytes.data() + index * size, size);
  uint64_t v = 0;
  for (size_t i = 0; i < size; ++i) v |= uint64_t(b[l.big_endian ? size - 1 - i : i]) << (8 * i);
  return v;
}

size_t compressed_header_size(std::string_view bytes, const BinaryLayout& l, const Where& at) {
  const uint64_t blocks = header_int(bytes, 0, l, at);
  const uint64_t room = bytes.size() / size_t(l.header_bytes);  // header integers that fit at all
  if (blocks > room || 3 + blocks > room)
    fail(ErrorKind::Truncated, at, "compressed header declares " + str(blocks) + " blocks, the data end first");
  return size_t(3 + blocks) * size_t(l.header_bytes);
}

std::string array_data(std::string_view bytes, const BinaryLayout& layout, const Where& at) {
  return layout.zlib ? compressed_data(bytes, layout, at) : uncompressed_data(bytes, layout, at);
}

}  // namespace hexref::vtk_xml
