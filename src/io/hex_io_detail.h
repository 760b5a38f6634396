// Internal helpers shared by the hex-mesh format readers and writers (not a public interface).
#pragma once
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "core/hex_mesh.h"
#include "io/hex_mesh_io.h"
#include "io/read_file.h"
#include "io/text_parse.h"

namespace hexref::detail {

// ---- Output --------------------------------------------------------------------------------------

// A 1 MiB formatting buffer over a FILE*: numbers are formatted with std::to_chars (no locale, no
// iostreams); doubles in their shortest round-trip form, which reads back bit-identically.
class OutBuffer {
 public:
  OutBuffer(std::FILE* file, std::string path);
  void put(std::string_view s);
  void put(char c) {
    reserve(1);
    buf_[len_++] = c;
  }
  void put_int(int64_t v);
  void put_double(double v);
  void put_xyz(const Vec3& p) {  // "x y z", shortest round-trip decimals
    put_double(p.x);
    put(' ');
    put_double(p.y);
    put(' ');
    put_double(p.z);
  }
  void put_bytes(const void* data, size_t n) { put(std::string_view(static_cast<const char*>(data), n)); }
  void finish();  // flushes to the FILE*; throws Error(WriteFailed)
  const std::string& path() const { return path_; }

 private:
  void reserve(size_t n) {
    if (len_ + n > kCapacity) flush();
  }
  void flush();
  static constexpr size_t kCapacity = size_t(1) << 20;
  std::FILE* file_;
  std::string path_;
  std::unique_ptr<char[]> buf_;
  size_t len_ = 0;
};

// Streaming base64 into an OutBuffer (no line breaks); finish() writes the padding of this stream.
class Base64Writer {
 public:
  explicit Base64Writer(OutBuffer& out) : out_(out) {}
  void write(const void* data, size_t n);
  void finish();

 private:
  void emit(const unsigned char* b, size_t n);  // n in 1..3
  OutBuffer& out_;
  unsigned char pending_[3] = {};
  size_t npending_ = 0;
  char chunk_[4096];
  size_t nchunk_ = 0;
};

// ---- Input ---------------------------------------------------------------------------------------

// A whitespace-separated token reader over [begin, end) of a file's bytes. Every failure is an
// hexref::Error naming the file and the line; nothing here allocates in proportion to a count it read.
class Cursor {
 public:
  Cursor(const std::string& file, std::string_view data, size_t begin = 0, size_t end = std::string_view::npos);

  bool at_end();                              // skips whitespace (and comments when enabled)
  std::string_view token(std::string_view what);  // Truncated at the end
  std::string_view peek();                    // the next token, or empty at the end; does not consume
  void expect(std::string_view keyword);      // Garbage if the next token differs
  int64_t integer(std::string_view what, int64_t lo = INT64_MIN, int64_t hi = INT64_MAX);
  // Garbage if not a number, NonFinite for nan/inf; `element` (when >= 0) is named in the message.
  double real(std::string_view what, int64_t element = -1);
  std::string_view rest_of_line();            // the remainder of the current line, consumed with its '\n'
  size_t remaining() const { return end_ - pos_; }
  size_t pos() const { return pos_; }
  void set_pos(size_t p) { pos_ = p; }
  void set_comment_char(char c) { comment_ = c; }
  // Truncated unless `count` items of at least `min_bytes` bytes each fit into what is left.
  void check_count(int64_t count, size_t min_bytes, std::string_view what);

  [[noreturn]] void fail(ErrorKind kind, const std::string& message, std::vector<int64_t> elements = {}) const;
  const std::string& file() const { return file_; }

 private:
  void skip_space();
  // The next token as a number without copying it; false (position unchanged but for whitespace) when the
  // general path must decide.
  bool number_in_place(int64_t& out);
  bool number_in_place(double& out);
  const std::string& file_;
  std::string_view data_;
  size_t pos_, end_;
  char comment_ = 0;
};

// parse_int, parse_double, quote_token, line_of: io/text_parse.h.

// ---- Mesh checks ---------------------------------------------------------------------------------

// Refuses (InvariantViolated) a mesh that could not be read back as it is: index out of range,
// non-finite vertex, region/level of the wrong length or negative, malformed hanging node.
void check_writable(const HexMesh& mesh, const std::string& path);
// After reading: region/level either empty or one per hex; hanging entries in range (Garbage).
void check_read(const HexMesh& mesh, const std::string& path);

// The hanging list, as in `.hex` and the sidecar: "hanging K" then K lines "vertex kind m1 m2 [m3 m4]", 1-based.
void put_hanging(OutBuffer& out, const HexMesh& mesh);
void read_hanging(Cursor& in, HexMesh& mesh);  // after the "hanging" keyword was consumed

// ---- Formats -------------------------------------------------------------------------------------

void write_native(OutBuffer& out, const HexMesh& mesh);
void write_vtk(OutBuffer& out, const HexMesh& mesh);
void write_vtu(OutBuffer& out, const HexMesh& mesh);
void write_msh(OutBuffer& out, const HexMesh& mesh, int version);
void write_inp(OutBuffer& out, const HexMesh& mesh);
void write_medit(OutBuffer& out, const HexMesh& mesh);

// Exodus II goes through the exodus library, which writes to a path (the atomic temporary), not to an OutBuffer.
bool exodus_available();  // whether this build has the exodus library (CMake option HEXREF_EXODUS)
inline constexpr const char* kExodusMissing =
    "this hexref was built without Exodus II (install libexodusii-dev and reconfigure, HEXREF_EXODUS=ON)";
void write_exodus(const std::string& temp_path, const HexMesh& mesh, const std::string& path);

HexMesh read_native(const std::string& path, std::string_view data);
HexMesh read_vtk(const std::string& path, std::string_view data);
HexMesh read_vtu(const std::string& path, std::string_view data);
HexMesh read_msh(const std::string& path, std::string_view data);
HexMesh read_inp(const std::string& path, std::string_view data);
HexMesh read_medit(const std::string& path, std::string_view data);

// Maps sparse positive ids (node or element tags) to 0-based positions in ascending-id order.
class IdMap {
 public:
  // `ids` in file order; Garbage (via `in`) when one repeats. After this, index(id) is the position of
  // `id` in ascending order, and order()[k] is the file position of the k-th smallest id.
  void build(const std::vector<int64_t>& ids, const std::string& file, const char* what);
  int64_t index(int64_t id) const;  // -1 when absent
  const std::vector<uint32_t>& order() const { return order_; }

 private:
  std::vector<int64_t> sorted_;     // used when ids are sparse
  std::vector<uint32_t> dense_;     // id -> index + 1, used when ids are dense enough
  std::vector<uint32_t> order_;
  int64_t min_ = 0;
};

}  // namespace hexref::detail
