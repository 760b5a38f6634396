// The scalar types of binary data in the formats hexref reads (VTU and VTI DataArrays, PLY properties, MetaImage,
// NRRD and legacy VTK samples): one enum, its sizes, its VTK XML names and one decoder for both byte orders.
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace hexref {

enum class ScalarType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Int64, UInt64, Float32, Float64 };

size_t scalar_size(ScalarType t);  // bytes: 1, 2, 4 or 8
bool scalar_is_float(ScalarType t);
bool scalar_is_64bit_integer(ScalarType t);
// VTK XML's type attribute: "Int8" ... "Float64".
std::string_view scalar_vtk_name(ScalarType t);
std::optional<ScalarType> scalar_from_vtk_name(std::string_view name);

// The value at p (scalar_size(t) bytes, any alignment), stored little- or big-endian, as a double: exact for every
// type but 64-bit integers beyond 2^53 (rounded to nearest).
double load_scalar(ScalarType t, const char* p, bool big_endian);
// The integer at p; false when it does not fit int64 (a UInt64 above INT64_MAX). `t` is an integer type.
bool load_integer(ScalarType t, const char* p, bool big_endian, int64_t& out);

}  // namespace hexref
