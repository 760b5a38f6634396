// Binary arrays of VTK XML files, shared by the hex-mesh VTU reader (io/hex_format_vtk.cpp) and the level-set VTI
// reader (levelset/volume_vtk.cpp): base64 as VTK and meshio write it, and the array layout
//   uncompressed:           [byte count][data]
//   vtkZLibDataCompressor:  [block count, block size, last block size, compressed size of each block][blocks]
// with header integers of header_type (UInt32 or UInt64) in the file's byte order. Each block is one zlib stream
// (zlib does the inflating). "last block size" 0 means the last block is full (VTK); meshio writes its size.
//
// Every failure is an hexref::Error (Garbage or Truncated, ResourceLimit when zlib has no memory) whose message starts
// with `where` (the file, and where in it); nothing reads outside the given bytes, and no allocation is larger than
// what the compressed bytes can inflate to.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>

namespace hexref::vtk_xml {

struct BinaryLayout {
  int header_bytes = 4;     // header_type UInt32 (the default) or UInt64
  bool big_endian = false;  // byte_order="BigEndian"
  bool zlib = false;        // compressor="vtkZLibDataCompressor"
};

// Names the context of a failure: Error::file() is `file`, the message starts with `where`.
struct Where {
  const std::string& file;
  std::string where;
};

// Base64 decoded group by group, so that concatenated padded streams (VTK encodes a header and its data apart,
// meshio uncompressed data as one stream) decode as one; whitespace is skipped. Garbage for a character outside
// the alphabet or misplaced padding, Truncated when the text ends inside a 4-character group.
std::string decode_base64(std::string_view text, const Where& at);

// Header integer `index` of an array that starts at bytes[0]; Truncated when the bytes end first.
uint64_t header_int(std::string_view bytes, size_t index, const BinaryLayout& layout, const Where& at);

// Bytes the header of a compressed array occupies: (3 + block count) header integers.
size_t compressed_header_size(std::string_view bytes, const BinaryLayout& layout, const Where& at);

// The data of one array whose encoded form (base64 already decoded, or raw appended bytes) starts at bytes[0];
// bytes after the array are ignored. Checks every size of the header against the bytes present.
std::string array_data(std::string_view bytes, const BinaryLayout& layout, const Where& at);

}  // namespace hexref::vtk_xml
