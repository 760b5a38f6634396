// Surface writers. See surface_writers.h for the arithmetic (%.17g text, float32 binary STL).
#include "io/surface_writers.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/error.h"

namespace hexref {
namespace {

// Text is built in memory and written at once: one place to detect a failed write.
void append_f(std::string& out, const char* fmt, double a, double b, double c) {
  char buf[128];
  int n = std::snprintf(buf, sizeof buf, fmt, a, b, c);
  out.append(buf, size_t(n));
}

void append_tri(std::string& out, const char* prefix, const Tri& t, uint32_t base) {
  char buf[96];
  int n = std::snprintf(buf, sizeof buf, "%s%u %u %u\n", prefix, t[0] + base, t[1] + base, t[2] + base);
  out.append(buf, size_t(n));
}

std::string off_text(const SurfaceMesh& m) {
  std::string out = "OFF\n" + std::to_string(m.vertices.size()) + " " + std::to_string(m.triangles.size()) + " 0\n";
  for (const Vec3& v : m.vertices) append_f(out, "%.17g %.17g %.17g\n", v.x, v.y, v.z);
  for (const Tri& t : m.triangles) append_tri(out, "3 ", t, 0);
  return out;
}

std::string obj_text(const SurfaceMesh& m) {
  std::string out = "# written by hexref\n";
  for (const Vec3& v : m.vertices) append_f(out, "v %.17g %.17g %.17g\n", v.x, v.y, v.z);
  for (const Tri& t : m.triangles) append_tri(out, "f ", t, 1);
  return out;
}

std::string ply_text(const SurfaceMesh& m) {
  std::string out = "ply\nformat ascii 1.0\ncomment written by hexref\nelement vertex " +
                    std::to_string(m.vertices.size()) +
                    "\nproperty double x\nproperty double y\nproperty double z\nelement face " +
                    std::to_string(m.triangles.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const Vec3& v : m.vertices) append_f(out, "%.17g %.17g %.17g\n", v.x, v.y, v.z);
  for (const Tri& t : m.triangles) append_tri(out, "3 ", t, 0);
  return out;
}

void put_le32(std::string& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(char((v >> (8 * i)) & 0xff));
}
void put_float(std::string& out, float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  put_le32(out, u);
}

std::string stl_bytes(const SurfaceMesh& m, const std::string& path) {
  if (m.triangles.size() > 0xffffffffull)
    throw Error(ErrorKind::WriteFailed, path + ": too many triangles for binary STL", path);
  std::string out(80, ' ');
  std::memcpy(out.data(), "hexref binary STL, float32 coordinates", 38);
  put_le32(out, uint32_t(m.triangles.size()));
  out.reserve(84 + 50 * m.triangles.size());
  for (const Tri& t : m.triangles) {
    float p[3][3];
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) p[c][k] = float(m.vertices[t[c]][k]);
    float u[3], w[3];
    for (int k = 0; k < 3; ++k) { u[k] = p[1][k] - p[0][k]; w[k] = p[2][k] - p[0][k]; }
    float n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (float& x : n) x = (len > 0 && std::isfinite(len)) ? x / len : 0.0f;
    for (float x : n) put_float(out, x);
    for (auto& c : p)
      for (float x : c) put_float(out, x);
    out.push_back(0);
    out.push_back(0);
  }
  return out;
}

void write_all(const std::string& path, const std::string& bytes) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw Error(ErrorKind::WriteFailed, path + ": cannot open for writing: " + std::strerror(errno), path);
  bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  ok = (std::fclose(f) == 0) && ok;
  if (!ok) throw Error(ErrorKind::WriteFailed, path + ": write failed", path);
}

}  // namespace

void write_surface(const std::string& path, const SurfaceMesh& mesh) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  for (size_t i = 0; i < mesh.triangles.size(); ++i)
    for (uint32_t v : mesh.triangles[i])
      if (v >= mesh.vertices.size())
        throw Error(ErrorKind::WriteFailed,
                    path + ": triangle " + std::to_string(i) + " uses missing vertex " + std::to_string(v), path,
                    {int64_t(i), int64_t(v)});
  if (ext == ".off") return write_all(path, off_text(mesh));
  if (ext == ".obj") return write_all(path, obj_text(mesh));
  if (ext == ".ply") return write_all(path, ply_text(mesh));
  if (ext == ".stl") return write_all(path, stl_bytes(mesh, path));
  throw Error(ErrorKind::UnsupportedFormat,
              path + ": cannot write extension '" + ext + "' (expected .off, .obj, .stl or .ply)", path);
}

}  // namespace hexref
