// Format dispatch, atomic writing of the mesh and its hanging-node sidecar.
#include "io/hex_mesh_io.h"

#include <memory>
#include <sys/stat.h>
#include <unistd.h>

#include "io/atomic_file.h"
#include "io/hex_io_detail.h"

namespace hexref {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = (c >= 'A' && c <= 'Z') ? char(c - 'A' + 'a') : c;
  return s;
}

bool exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

void write_body(detail::OutBuffer& out, const std::string& format, const HexMesh& mesh, const HexWriteOptions& o) {
  if (format == "hex") detail::write_native(out, mesh);
  else if (format == "vtk") detail::write_vtk(out, mesh);
  else if (format == "vtu") detail::write_vtu(out, mesh);
  else if (format == "msh") detail::write_msh(out, mesh, o.msh_version);
  else if (format == "inp") detail::write_inp(out, mesh);
  else detail::write_medit(out, mesh);
  out.finish();
}

void read_sidecar(const std::string& path, HexMesh& mesh) {
  std::string data = read_whole_file(path);
  detail::Cursor in(path, data);
  in.expect("hanging");
  detail::read_hanging(in, mesh);
  if (!in.at_end()) in.fail(ErrorKind::Garbage, "unexpected text after the hanging-node list");
}

}  // namespace

std::string hanging_sidecar_path(const std::string& mesh_path) { return mesh_path + ".hanging.txt"; }

bool hex_format_carries_hanging(const std::string& format) { return format == "hex" || format == "inp"; }

std::string hex_mesh_format(const std::string& path) {
  size_t slash = path.find_last_of('/');
  size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = lower(path.substr(dot + 1));
  if (ext == "e") return "exo";
  for (const char* f : {"vtu", "vtk", "msh", "inp", "mesh", "hex", "exo"})
    if (ext == f) return ext;
  return "";
}

const char* hex_mesh_extensions() { return ".vtu .vtk .msh .inp .mesh .hex .exo .e"; }

void require_writable_hex_format(const std::string& path) {
  const std::string format = hex_mesh_format(path);
  if (format.empty())
    throw Error(ErrorKind::UnsupportedFormat,
                "cannot write " + path + ": unknown extension (use " + hex_mesh_extensions() + ")", path);
  if (format == "exo" && !detail::exodus_available())
    throw Error(ErrorKind::BadOption, "cannot write " + path + ": " + detail::kExodusMissing, path);
}

bool hex_format_writable(const std::string& format) {
  return format == "exo" ? detail::exodus_available() : !hex_mesh_format("x." + format).empty();
}

void write_hex_mesh(const std::string& path, const HexMesh& mesh, const HexWriteOptions& options) {
  require_writable_hex_format(path);
  const std::string format = hex_mesh_format(path);
  if (format == "msh" && options.msh_version != 41 && options.msh_version != 22)
    throw Error(ErrorKind::BadOption, "msh version must be 41 or 22, not " + std::to_string(options.msh_version), path);
  detail::check_writable(mesh, path);

  // Both files are completed as temporaries before either is renamed, so a failure leaves both untouched.
  const bool sidecar = format != "hex" && !mesh.hanging.empty();
  AtomicFile main(path);
  std::unique_ptr<AtomicFile> side;
  if (sidecar) side = std::make_unique<AtomicFile>(hanging_sidecar_path(path));
  if (format == "exo") {
    detail::write_exodus(main.temp_path(), mesh, path);  // replaces the temporary's contents; main still commits it
  } else {
    detail::OutBuffer out(main.file(), path);
    write_body(out, format, mesh, options);
  }
  if (side) {
    detail::OutBuffer out(side->file(), side->path());
    detail::put_hanging(out, mesh);
    out.finish();
    side->commit();
  }
  main.commit();
  // A sidecar left from an earlier write would otherwise attach stale hanging nodes to this mesh.
  if (format != "hex" && !sidecar && exists(hanging_sidecar_path(path))) remove_output(hanging_sidecar_path(path));
}

HexMesh read_hex_mesh_from_bytes(std::string_view data, const std::string& name) {
  const std::string format = hex_mesh_format(name);
  if (format.empty())
    throw Error(ErrorKind::UnsupportedFormat,
                "cannot read " + name + ": unknown extension (use " + hex_mesh_extensions() + ")", name);
  if (format == "exo")
    throw Error(ErrorKind::UnsupportedFormat, "cannot read " + name + ": hexref writes Exodus II but does not read it", name);
  if (data.empty()) throw Error(ErrorKind::Truncated, name + ": the file is empty", name);
  HexMesh mesh;
  if (format == "hex") mesh = detail::read_native(name, data);
  else if (format == "vtk") mesh = detail::read_vtk(name, data);
  else if (format == "vtu") mesh = detail::read_vtu(name, data);
  else if (format == "msh") mesh = detail::read_msh(name, data);
  else if (format == "inp") mesh = detail::read_inp(name, data);
  else mesh = detail::read_medit(name, data);
  detail::check_read(mesh, name);
  return mesh;
}

HexMesh read_hex_mesh(const std::string& path) {
  const std::string format = hex_mesh_format(path);
  if (format.empty())
    throw Error(ErrorKind::UnsupportedFormat,
                "cannot read " + path + ": unknown extension (use " + hex_mesh_extensions() + ")", path);
  if (format == "exo") return read_hex_mesh_from_bytes("", path);  // the same refusal, before opening the file
  const MappedFile file(path);
  HexMesh mesh = read_hex_mesh_from_bytes(file.bytes(), path);
  if (format != "hex" && exists(hanging_sidecar_path(path))) {
    read_sidecar(hanging_sidecar_path(path), mesh);
    detail::check_read(mesh, path);
  }
  return mesh;
}

}  // namespace hexref
