// Surface readers: the file, the format by extension, one reader per format (surface_format_*.cpp). See
// surface_readers.h for the formats, the error kinds and the arithmetic used.
//
// Design: the whole file is read into memory and parsed with pointer cursors and std::from_chars.
// Every count taken from a header is compared with the bytes left before anything is reserved, and
// every loop consumes at least one byte per iteration (or is bounded by such a count), so no byte
// sequence can make a reader allocate without bound or spin.
#include "io/surface_readers.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "core/error.h"
#include "io/read_file.h"
#include "io/surface_reader_detail.h"

namespace hexref {

using namespace surface_detail;

namespace {

std::string lower_extension(const std::string& name) {
  std::string ext = std::filesystem::path(name).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

enum class Format { Off, Obj, Stl, Ply };

Format format_of(const std::string& name) {
  std::string ext = lower_extension(name);
  if (ext == ".off") return Format::Off;
  if (ext == ".obj") return Format::Obj;
  if (ext == ".stl") return Format::Stl;
  if (ext == ".ply") return Format::Ply;
  fail(ErrorKind::UnsupportedFormat, name,
       "unknown extension '" + ext + "' (expected .off, .obj, .stl or .ply)");
}

}  // namespace

SurfaceMesh read_surface_from_bytes(std::string_view bytes, const std::string& name, ReadNotes& notes) {
  Format format = format_of(name);
  notes = ReadNotes{};
  if (std::all_of(bytes.begin(), bytes.end(), is_space)) fail(ErrorKind::EmptyInput, name, "file is empty");
  switch (format) {
    case Format::Off: return read_off(bytes, name, notes);
    case Format::Obj: return read_obj(bytes, name, notes);
    case Format::Stl: return read_stl(bytes, name, notes);
    case Format::Ply: return read_ply(bytes, name, notes);
  }
  fail(ErrorKind::UnsupportedFormat, name, "unknown format");
}

SurfaceMesh read_surface(const std::string& path, ReadNotes& notes) {
  format_of(path);  // an unknown extension is reported before the file is opened
  std::string data = read_whole_file(path);
  return read_surface_from_bytes(data, path, notes);
}

}  // namespace hexref
