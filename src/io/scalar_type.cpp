#include "io/scalar_type.h"

#include <algorithm>
#include <bit>
#include <cstring>

namespace hexref {

namespace {

constexpr std::string_view kVtkNames[] = {"Int8",  "UInt8", "Int16", "UInt16",  "Int32",
                                          "UInt32", "Int64", "UInt64", "Float32", "Float64"};

template <class T>
T load(const char* p, bool big_endian) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, p, sizeof(T));
  if (big_endian != (std::endian::native == std::endian::big)) std::reverse(b, b + sizeof(T));
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}

}  // namespace

size_t scalar_size(ScalarType t) {
  switch (t) {
    case ScalarType::Int8: case ScalarType::UInt8: return 1;
    case ScalarType::Int16: case ScalarType::UInt16: return 2;
    case ScalarType::Int32: case ScalarType::UInt32: case ScalarType::Float32: return 4;
    case ScalarType::Int64: case ScalarType::UInt64: case ScalarType::Float64: return 8;
  }
  return 1;
}

bool scalar_is_float(ScalarType t) { return t == ScalarType::Float32 || t == ScalarType::Float64; }
bool scalar_is_64bit_integer(ScalarType t) { return t == ScalarType::Int64 || t == ScalarType::UInt64; }

std::string_view scalar_vtk_name(ScalarType t) { return kVtkNames[static_cast<int>(t)]; }

std::optional<ScalarType> scalar_from_vtk_name(std::string_view name) {
  for (size_t i = 0; i < std::size(kVtkNames); ++i)
    if (name == kVtkNames[i]) return static_cast<ScalarType>(i);
  return std::nullopt;
}

double load_scalar(ScalarType t, const char* p, bool big_endian) {
  switch (t) {
    case ScalarType::Int8: return load<int8_t>(p, big_endian);
    case ScalarType::UInt8: return load<uint8_t>(p, big_endian);
    case ScalarType::Int16: return load<int16_t>(p, big_endian);
    case ScalarType::UInt16: return load<uint16_t>(p, big_endian);
    case ScalarType::Int32: return load<int32_t>(p, big_endian);
    case ScalarType::UInt32: return load<uint32_t>(p, big_endian);
    case ScalarType::Int64: return double(load<int64_t>(p, big_endian));
    case ScalarType::UInt64: return double(load<uint64_t>(p, big_endian));
    case ScalarType::Float32: return load<float>(p, big_endian);
    case ScalarType::Float64: return load<double>(p, big_endian);
  }
  return 0;
}

bool load_integer(ScalarType t, const char* p, bool big_endian, int64_t& out) {
  if (t == ScalarType::Int64) {
    out = load<int64_t>(p, big_endian);
    return true;
  }
  if (t == ScalarType::UInt64) {
    const uint64_t u = load<uint64_t>(p, big_endian);
    out = static_cast<int64_t>(u);
    return u <= uint64_t(INT64_MAX);
  }
  out = static_cast<int64_t>(load_scalar(t, p, big_endian));  // exact: at most 32 bits
  return true;
}

}  // namespace hexref
