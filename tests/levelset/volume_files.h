// Test-only writers of small scalar volumes in the formats the readers take (written here, byte by byte, so the
// readers are checked against the format text rather than against themselves).
#pragma once
#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "levelset/scalar_volume.h"
#include "levelset/volume_readers.h"

namespace hexref::testing {

inline void write_bytes(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Samples of the given type and byte order.
inline std::string encode(const std::vector<double>& values, ScalarType type, bool big) {
  std::string out;
  for (double v : values) {
    unsigned char b[8];
    int n = scalar_size(type);
    switch (type) {
      case ScalarType::Int8: { int8_t x = static_cast<int8_t>(v); std::memcpy(b, &x, 1); break; }
      case ScalarType::UInt8: { uint8_t x = static_cast<uint8_t>(v); std::memcpy(b, &x, 1); break; }
      case ScalarType::Int16: { int16_t x = static_cast<int16_t>(v); std::memcpy(b, &x, 2); break; }
      case ScalarType::UInt16: { uint16_t x = static_cast<uint16_t>(v); std::memcpy(b, &x, 2); break; }
      case ScalarType::Int32: { int32_t x = static_cast<int32_t>(v); std::memcpy(b, &x, 4); break; }
      case ScalarType::UInt32: { uint32_t x = static_cast<uint32_t>(v); std::memcpy(b, &x, 4); break; }
      case ScalarType::Float32: { float x = static_cast<float>(v); std::memcpy(b, &x, 4); break; }
      case ScalarType::Int64: { int64_t x = static_cast<int64_t>(v); std::memcpy(b, &x, 8); break; }
      case ScalarType::UInt64: { uint64_t x = static_cast<uint64_t>(v); std::memcpy(b, &x, 8); break; }
      case ScalarType::Float64: { std::memcpy(b, &v, 8); break; }
    }
    if (big != (std::endian::native == std::endian::big)) std::reverse(b, b + n);
    out.append(reinterpret_cast<char*>(b), n);
  }
  return out;
}

inline std::string gzip(const std::string& data, bool gzip_header = true) {
  z_stream z{};
  deflateInit2(&z, 6, Z_DEFLATED, gzip_header ? 15 + 16 : 15, 8, Z_DEFAULT_STRATEGY);
  std::string out(deflateBound(&z, data.size()) + 32, '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  z.avail_in = static_cast<uInt>(data.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

inline std::string base64(const std::string& data) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < data.size(); i += 3) {
    uint32_t v = uint32_t(uint8_t(data[i])) << 16;
    if (i + 1 < data.size()) v |= uint32_t(uint8_t(data[i + 1])) << 8;
    if (i + 2 < data.size()) v |= uint32_t(uint8_t(data[i + 2]));
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += i + 1 < data.size() ? k[(v >> 6) & 63] : '=';
    out += i + 2 < data.size() ? k[v & 63] : '=';
  }
  return out;
}

inline std::string uint32_le(uint32_t n) { return encode({static_cast<double>(n)}, ScalarType::UInt32, false); }

// A small test volume: dims, spacing, origin and values that differ per sample.
inline ScalarVolume test_volume(std::array<int64_t, 3> dims = {4, 3, 2}) {
  ScalarVolume v;
  v.dims = dims;
  v.spacing = {0.5, 1.25, 2};
  v.origin = {-1, 2.5, 10};
  for (int64_t i = 0; i < v.count(); ++i) v.values.push_back(static_cast<double>((i * 37) % 101));
  return v;
}

inline std::string dims_text(const ScalarVolume& v) {
  return std::to_string(v.dims[0]) + " " + std::to_string(v.dims[1]) + " " + std::to_string(v.dims[2]);
}

inline const char* metaimage_type(ScalarType t) {
  switch (t) {
    case ScalarType::Int8: return "MET_CHAR";
    case ScalarType::UInt8: return "MET_UCHAR";
    case ScalarType::Int16: return "MET_SHORT";
    case ScalarType::UInt16: return "MET_USHORT";
    case ScalarType::Int32: return "MET_INT";
    case ScalarType::UInt32: return "MET_UINT";
    case ScalarType::Float32: return "MET_FLOAT";
    case ScalarType::Float64: return "MET_DOUBLE";
    case ScalarType::Int64: case ScalarType::UInt64: break;  // the volume readers do not read them
  }
  return "";
}

inline std::string metaimage_header(const ScalarVolume& v, ScalarType t, bool big, const std::string& data_file,
                                    bool compressed = false) {
  std::ostringstream h;
  h << "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = " << (big ? "True" : "False")
    << "\nCompressedData = " << (compressed ? "True" : "False") << "\nOffset = " << v.origin.x << " " << v.origin.y
    << " " << v.origin.z << "\nElementSpacing = " << v.spacing.x << " " << v.spacing.y << " " << v.spacing.z
    << "\nDimSize = " << dims_text(v) << "\nElementType = " << metaimage_type(t) << "\nElementDataFile = " << data_file
    << "\n";
  return h.str();
}

inline std::filesystem::path write_mhd(const std::filesystem::path& dir, const std::string& name, const ScalarVolume& v,
                                       ScalarType t = ScalarType::Int16, bool big = false) {
  write_bytes(dir / (name + ".raw"), encode(v.values, t, big));
  write_bytes(dir / (name + ".mhd"), metaimage_header(v, t, big, name + ".raw"));
  return dir / (name + ".mhd");
}

inline std::string vtk_xml_type(ScalarType t) { return std::string(scalar_vtk_name(t)); }

}  // namespace hexref::testing
