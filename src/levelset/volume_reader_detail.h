// Helpers shared by the volume readers (not a public interface).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "io/read_file.h"
#include "levelset/volume_readers.h"

namespace hexref::volume_detail {

[[noreturn]] void fail(ErrorKind kind, const std::string& file, const std::string& what);
std::string trim(const std::string& s);
std::string lower(std::string s);
std::vector<std::string> split_words(const std::string& s);  // on whitespace (and commas when allowed)
double parse_double(const std::string& word, const std::string& file, const std::string& field);
int64_t parse_count(const std::string& word, const std::string& file, const std::string& field);  // >= 1
std::array<double, 3> parse_three(const std::string& value, const std::string& file, const std::string& field);
// The data file named by a header, relative to the header's folder.
std::string sibling_path(const std::string& header, const std::string& name);
// Checks dims (each >= 1, the product bounded) and fills the geometry; every sample is finite (NonFinite).
void finish_volume(ScalarVolume& v, const std::string& file);
// Whitespace-separated numbers, exactly count of them (Truncated when fewer, Garbage when more or malformed).
std::vector<double> parse_ascii_values(const std::string& text, size_t offset, size_t end, int64_t count,
                                       const std::string& file, bool allow_trailing);

}  // namespace hexref::volume_detail
