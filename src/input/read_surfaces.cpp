#include "input/read_surfaces.h"

#include "core/error.h"
#include "io/surface_readers.h"

namespace hexref {

std::vector<std::pair<std::string, SurfaceMesh>> read_surfaces(const std::vector<std::string>& files,
                                                               std::vector<std::string>& read_notes) {
  if (files.empty()) throw Error(ErrorKind::BadOption, "no input surface given");
  std::vector<std::pair<std::string, SurfaceMesh>> read;
  for (const std::string& f : files) {
    ReadNotes notes;
    SurfaceMesh mesh = read_surface(f, notes);
    std::string note = f + ": " + notes.format;
    if (notes.polygons_triangulated) note += ", " + std::to_string(notes.polygons_triangulated) + " polygons fan-triangulated";
    if (notes.vertices_welded) note += ", " + std::to_string(notes.vertices_welded) + " vertices welded";
    if (notes.unreferenced_vertices) note += ", " + std::to_string(notes.unreferenced_vertices) + " unreferenced vertices dropped";
    read_notes.push_back(note);
    read.emplace_back(f, std::move(mesh));
  }
  return read;
}

LoadedInput load_surfaces(const std::vector<std::string>& files, std::vector<std::string>& read_notes) {
  return prepare_objects(read_surfaces(files, read_notes));
}

}  // namespace hexref
