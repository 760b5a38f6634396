// Reading and writing hexahedral meshes (HexMesh, VTK node order) in seven formats, chosen by extension.
//
// All formats carry linear hexes only. Node order inside hexref is VTK_HEXAHEDRON (core/hex_mesh.h):
// front face 0-1-2-3, far face 4-5-6-7, vertex i+4 opposite vertex i.
//
//   ext    format                                   hex node order   region            level
//   -----  ---------------------------------------  ---------------  ----------------  ----------------------
//   .vtu   VTK XML UnstructuredGrid, inline base64  VTK (type 12)    CellData region   CellData level
//          (UInt64 headers, Float64 points,
//          Int64 connectivity/offsets, UInt8 types)
//   .vtk   VTK legacy ASCII 3.0                     VTK (type 12)    SCALARS region    SCALARS level
//   .msh   Gmsh 4.1 (default) or 2.2 ASCII          Gmsh type 5 ==   physical tag - 1  $ElementData "level"
//                                                   VTK (identity)   ("exterior",
//                                                                    "object_k")
//   .inp   Abaqus / CalculiX                        C3D8 == VTK      ELSET=REGION_<k>  *ELSET LEVEL_<l>
//   .mesh  MEDIT (MeshVersionFormatted 2)           Hexahedra ==     ref of the hex    (not stored)
//                                                   VTK (identity)
//   .hex   hexref native (see below)                VTK              column 9          column 10
//   .exo   Exodus II, written only (optional: CMake HEXREF_EXODUS; io/hex_format_exodus.cpp): one HEX8 block per
//   .e     region, side and node sets for every interface and box face (io/mesh_sets.h), element variable level
//
// The three "identity" mappings: Gmsh's 8-node hexahedron (type 5) numbers the reference cube
// (-1,-1,-1) (1,-1,-1) (1,1,-1) (-1,1,-1) (-1,-1,1) (1,-1,1) (1,1,1) (-1,1,1), exactly VTK's corner
// order; Abaqus C3D8 numbers face 1-2-3-4 then the opposite face 5-6-7-8 with node i+4 above node i;
// MEDIT Hexahedra use the same convention (meshio maps all three to VTK without a permutation).
// Every file index is 1-based except VTK's (0-based).
//
// Native `.hex` ("the paper's form"):
//   hexref-hex 1
//   vertices N
//   x y z                      N lines, shortest round-trip decimal (reads back bit-identically)
//   hexes M
//   v1 v2 v3 v4 v5 v6 v7 v8 region level     M lines, 1-based; front face v1-v2-v3-v4, far face v5-v6-v7-v8,
//                                            v(i+4) opposite v(i); region/level -1 when unknown (a column of
//                                            all -1 reads back as empty)
//   hanging K                  optional, then K lines "vertex kind m1 m2 [m3 m4]" (1-based; kind 2: edge
//                              midpoint of m1 m2, kind 4: centre of face m1 m2 m3 m4)
//
// Hanging nodes in the other formats: a sidecar `<path>.hanging.txt` holding the `hanging K` block, written
// only when the list is non-empty (a stale sidecar is removed) and read back when present. `.inp` also carries
// them as `*EQUATION` constraints (displacements 1-3 and temperature 11) so that CalculiX / Abaqus solve it as
// it is; its reader ignores them and reads the sidecar, which stays the exact description.
//
// `.inp` numbers: at most 20 characters (kInpRealWidth). A coordinate is written as its shortest round-trip
// decimal when that fits, else rounded to the most significant digits that fit (13 at least). The writer
// refuses (InvariantViolated, "rounding ... makes hex H invalid") when the rounded coordinates would turn a
// certified-valid hex into one that is not (exact::hex_certified_valid), or two distinct vertices into one.
//
// Readers order vertices and hexes by ascending id/tag where the format has ids (msh, inp); ids need not be
// contiguous. Lower-dimensional elements (points, lines, triangles, quads - boundary elements that Gmsh and
// others write) are ignored; 3D elements that are not linear hexes are Error(Garbage) naming the element.
//
// Writing is atomic (io/atomic_file.h): on failure nothing is created or replaced.
#pragma once
#include <string>
#include <string_view>

#include "core/hex_mesh.h"

namespace hexref {

struct HexWriteOptions {
  int msh_version = 41;  // 41 (Gmsh 4.1) or 22 (Gmsh 2.2); only used for .msh
};

// Throws Error: UnsupportedFormat (unknown extension), BadOption (msh_version), InvariantViolated (a mesh
// that cannot be written faithfully: index out of range, non-finite vertex, negative region/level ...),
// WriteFailed (I/O).
void write_hex_mesh(const std::string& path, const HexMesh& mesh, const HexWriteOptions& options = {});

// Throws Error: Unreadable, Truncated, Garbage, UnsupportedFormat, NonFinite; the message names the file and
// the line or element. Never crashes, hangs or allocates beyond what the file size allows.
HexMesh read_hex_mesh(const std::string& path);

// The same from bytes in memory (no sidecar); `name` gives the format by its extension and names the file in
// messages. The fuzzers' entry point.
HexMesh read_hex_mesh_from_bytes(std::string_view data, const std::string& name);

// Whether the format carries the hanging-node constraints itself ("hex": natively, "inp": as *EQUATION); the
// others only through the sidecar (hanging_sidecar_path), which a solver does not read.
bool hex_format_carries_hanging(const std::string& format);
std::string hanging_sidecar_path(const std::string& mesh_path);

// CalculiX reads real fields of at most 20 characters ("ERROR reading *NODE" beyond); Abaqus's free format
// (256-character lines) is quoted with the same 20 per real, so 20 it is (spec/formats.md).
inline constexpr size_t kInpRealWidth = 20;
// `v` as an .inp real: shortest round-trip form when it fits in kInpRealWidth characters, else rounded to the
// most significant digits that fit. Throws Error(InvariantViolated) for a non-finite `v`, or one that only
// fits by rounding to infinity. The one formatter for every real of an .inp (nodes, coefficients, and the
// values a test or deck writes beside it).
std::string inp_real(double v);

// The format key for a path: "vtu", "vtk", "msh", "inp", "mesh", "hex", "exo" (.exo and .e), or "" when unsupported.
std::string hex_mesh_format(const std::string& path);
// ".vtu .vtk .msh .inp .mesh .hex .exo .e", for messages and help texts.
const char* hex_mesh_extensions();
// What write_hex_mesh refuses before any work on the extension alone: UnsupportedFormat (unknown), BadOption
// (.exo/.e in a build without Exodus II). The CLI calls it before meshing.
void require_writable_hex_format(const std::string& path);
// Whether this build writes the format key ("exo" needs the optional exodus library).
bool hex_format_writable(const std::string& format);

}  // namespace hexref
