// Text helpers of every reader (hex meshes, surfaces, volumes, VTK XML). Decimal text to numbers: std::from_chars (correctly rounded,
// locale-independent), a leading '+' allowed, the whole token or nothing. Overflow gives +-inf and underflow 0 or
// a subnormal (as strtod does), so that the caller's finiteness check, not the parser, reports huge values.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>

namespace hexref {

bool parse_int(std::string_view s, int64_t& out);    // false when `s` is not (entirely) an integer or overflows
bool parse_double(std::string_view s, double& out);  // false when `s` is not (entirely) a number; nan/inf parse
// A token for a message: printable characters as they are, others as \xNN, at most 40 characters, quoted.
std::string quote_token(std::string_view s);
int64_t line_of(std::string_view data, size_t pos);  // 1-based line of byte `pos`

}  // namespace hexref
