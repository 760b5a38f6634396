// hexref._hexref: the public C++ API (include/hexref/) for Python, with numpy arrays at the boundary. The friendly
// layer (surfaces as files, options as keywords, the report as a dict, meshio) is hexref/__init__.py.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <hexref/hexref.h>

#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace py = pybind11;
namespace api = hexref::api;

namespace {

using Floats = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Ints = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

void require_shape(const py::buffer_info& b, py::ssize_t columns, const char* what) {
  if (b.ndim != 2 || b.shape[1] != columns)
    throw py::value_error(std::string(what) + " must be an array of shape (n, " + std::to_string(columns) + ")");
}

std::vector<api::Point> points_of(const Floats& a) {
  const py::buffer_info b = a.request();
  require_shape(b, 3, "points");
  const double* p = static_cast<const double*>(b.ptr);
  std::vector<api::Point> out(static_cast<size_t>(b.shape[0]));
  for (size_t i = 0; i < out.size(); ++i) out[i] = {p[3 * i], p[3 * i + 1], p[3 * i + 2]};
  return out;
}

template <size_t K>
std::vector<std::array<std::int64_t, K>> cells_of(const Ints& a, const char* what) {
  const py::buffer_info b = a.request();
  require_shape(b, K, what);
  const std::int64_t* p = static_cast<const std::int64_t*>(b.ptr);
  std::vector<std::array<std::int64_t, K>> out(static_cast<size_t>(b.shape[0]));
  for (size_t i = 0; i < out.size(); ++i)
    for (size_t k = 0; k < K; ++k) out[i][k] = p[K * i + k];
  return out;
}

// hanging: (k, 6) rows vertex, kind (2 or 4), masters (unused ones -1).
api::HexMesh hex_mesh_of(const Floats& points, const Ints& hexes, const py::object& regions, const py::object& hanging) {
  api::HexMesh m;
  m.points = points_of(points);
  m.hexes = cells_of<8>(hexes, "hexes");
  if (!regions.is_none()) m.regions = regions.cast<std::vector<std::int32_t>>();
  if (!hanging.is_none())
    for (const auto& row : cells_of<6>(hanging.cast<Ints>(), "hanging"))
      m.hanging.push_back({row[0], static_cast<int>(row[1]), {row[2], row[3], row[4], row[5]}});
  return m;
}

// [(points, triangles, name), ...]; the name ("" for none) names the object in messages and the report.
using SurfaceArrays = std::tuple<Floats, Ints, std::string>;
std::vector<api::Surface> surfaces_of(const std::vector<SurfaceArrays>& surfaces) {
  std::vector<api::Surface> out;
  for (const auto& [points, triangles, name] : surfaces) {
    api::Surface s;
    s.points = points_of(points);
    s.triangles = cells_of<3>(triangles, "triangles");
    s.name = name;
    out.push_back(std::move(s));
  }
  return out;
}

py::tuple arrays_of(const api::HexMesh& m) {
  Ints hanging({static_cast<py::ssize_t>(m.hanging.size()), py::ssize_t{6}});
  auto g = hanging.mutable_unchecked<2>();
  for (size_t i = 0; i < m.hanging.size(); ++i) {
    const api::HangingNode& n = m.hanging[i];
    g(i, 0) = n.vertex, g(i, 1) = n.kind;
    for (int k = 0; k < 4; ++k) g(i, 2 + k) = k < n.kind ? n.masters[k] : -1;
  }
  Floats points({static_cast<py::ssize_t>(m.points.size()), py::ssize_t{3}});
  Ints hexes({static_cast<py::ssize_t>(m.hexes.size()), py::ssize_t{8}});
  py::array_t<std::int32_t> regions(static_cast<py::ssize_t>(m.regions.size()));
  auto p = points.mutable_unchecked<2>();
  for (size_t i = 0; i < m.points.size(); ++i)
    for (int k = 0; k < 3; ++k) p(i, k) = m.points[i][k];
  auto h = hexes.mutable_unchecked<2>();
  for (size_t i = 0; i < m.hexes.size(); ++i)
    for (int k = 0; k < 8; ++k) h(i, k) = m.hexes[i][k];
  auto r = regions.mutable_unchecked<1>();
  for (size_t i = 0; i < m.regions.size(); ++i) r(i) = m.regions[i];
  return py::make_tuple(points, hexes, regions, hanging);
}

}  // namespace

PYBIND11_MODULE(_hexref, m) {
  m.doc() = "hexref's C++ API (include/hexref/); use the hexref package";
  m.attr("__version__") = api::version();

  static py::exception<api::Error> error(m, "Error", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const api::Error& e) {
      error(e.what());  // raised with the error kind and the CLI's exit code attached
      PyObject *type, *value, *trace;
      PyErr_Fetch(&type, &value, &trace);
      PyErr_NormalizeException(&type, &value, &trace);
      py::handle(value).attr("kind") = e.kind();
      py::handle(value).attr("exit_code") = e.exit_code();
      PyErr_Restore(type, value, trace);
    }
  });

  py::enum_<api::ToleranceRounding>(m, "ToleranceRounding")
      .value("linear", api::ToleranceRounding::Linear)
      .value("log", api::ToleranceRounding::Log)
      .value("floor", api::ToleranceRounding::Floor);
  py::enum_<api::Split>(m, "Split").value("adaptive", api::Split::Adaptive).value("uniform", api::Split::Uniform);
  py::enum_<api::Transitions>(m, "Transitions")
      .value("auto", api::Transitions::Auto)
      .value("hanging", api::Transitions::Hanging)
      .value("templates", api::Transitions::Templates);
  py::enum_<api::Scaffold>(m, "Scaffold")
      .value("auto", api::Scaffold::Auto)
      .value("cuboid", api::Scaffold::Cuboid)
      .value("voronoi", api::Scaffold::Voronoi);
  py::enum_<api::Checks>(m, "Checks").value("cheap", api::Checks::Cheap).value("full", api::Checks::Full);
  py::enum_<api::Pillow>(m, "Pillow")
      .value("off", api::Pillow::Off)
      .value("both", api::Pillow::Both)
      .value("inside", api::Pillow::Inside)
      .value("outside", api::Pillow::Outside);

  py::class_<api::CheckOptions>(m, "CheckOptions")
      .def(py::init<>())
      .def_readwrite("tolerance", &api::CheckOptions::tolerance)
      .def_readwrite("surface_tolerance", &api::CheckOptions::surface_tolerance)
      .def_readwrite("domain", &api::CheckOptions::domain)
      .def_readwrite("allow_cavities", &api::CheckOptions::allow_cavities)
      .def_readwrite("strict", &api::CheckOptions::strict)
      .def_readwrite("name", &api::CheckOptions::name);

  py::class_<api::MeshOptions> o(m, "MeshOptions");
  o.def(py::init<>());
#define HEXREF_FIELD(f) o.def_readwrite(#f, &api::MeshOptions::f)
  HEXREF_FIELD(levels); HEXREF_FIELD(tolerance); HEXREF_FIELD(tolerance_rounding); HEXREF_FIELD(domain);
  HEXREF_FIELD(margin); HEXREF_FIELD(split); HEXREF_FIELD(transitions); HEXREF_FIELD(scaffold); HEXREF_FIELD(check);
  HEXREF_FIELD(smooth); HEXREF_FIELD(smooth_quality); HEXREF_FIELD(optimise); HEXREF_FIELD(optimise_target);
  HEXREF_FIELD(distance_fit); HEXREF_FIELD(crease_fit); HEXREF_FIELD(lift); HEXREF_FIELD(features); HEXREF_FIELD(feature_capture);
  HEXREF_FIELD(feature_cos); HEXREF_FIELD(corner_cos); HEXREF_FIELD(merge_angle); HEXREF_FIELD(merge_interior);
  HEXREF_FIELD(cut_clamp); HEXREF_FIELD(extra_levels); HEXREF_FIELD(split_tunnels); HEXREF_FIELD(topology_raise); HEXREF_FIELD(local_refinement); HEXREF_FIELD(pillow);
  HEXREF_FIELD(thin_part_repair); HEXREF_FIELD(snap_factor); HEXREF_FIELD(threads); HEXREF_FIELD(max_memory);
#undef HEXREF_FIELD

  m.def(
      "check",
      [](const Floats& points, const Ints& hexes, const py::object& regions, const py::object& hanging,
         const std::vector<SurfaceArrays>& surfaces, const api::CheckOptions& options) {
        const api::HexMesh mesh = hex_mesh_of(points, hexes, regions, hanging);
        const std::vector<api::Surface> s = surfaces_of(surfaces);
        py::gil_scoped_release unlocked;
        return api::check(mesh, s, options).json;
      },
      py::arg("points"), py::arg("hexes"), py::arg("regions"), py::arg("hanging"), py::arg("surfaces"), py::arg("options"),
      "the oracle's JSON report (`hexref check --json`)");
  m.def(
      "mesh",
      [](const std::vector<SurfaceArrays>& surfaces, const api::MeshOptions& options) {
        const std::vector<api::Surface> s = surfaces_of(surfaces);
        api::MeshOutput out;
        {
          py::gil_scoped_release unlocked;
          out = api::mesh(s, options);
        }
        return py::make_tuple(arrays_of(out.mesh), out.report_json);
      },
      py::arg("surfaces"), py::arg("options"), "((points, hexes, regions, hanging), report JSON)");
  m.def(
      "read_surface",
      [](const std::string& path) {
        const api::Surface s = api::read_surface(path);
        Floats points({static_cast<py::ssize_t>(s.points.size()), py::ssize_t{3}});
        Ints triangles({static_cast<py::ssize_t>(s.triangles.size()), py::ssize_t{3}});
        auto p = points.mutable_unchecked<2>();
        for (size_t i = 0; i < s.points.size(); ++i)
          for (int k = 0; k < 3; ++k) p(i, k) = s.points[i][k];
        auto t = triangles.mutable_unchecked<2>();
        for (size_t i = 0; i < s.triangles.size(); ++i)
          for (int k = 0; k < 3; ++k) t(i, k) = s.triangles[i][k];
        return py::make_tuple(points, triangles);
      },
      py::arg("path"), "(points, triangles) of a surface file (.off .obj .stl .ply)");
  m.def(
      "read_hex_mesh", [](const std::string& path) { return arrays_of(api::read_hex_mesh(path)); }, py::arg("path"),
      "(points, hexes, regions, hanging) of a hex mesh file");
  m.def(
      "write_hex_mesh",
      [](const std::string& path, const Floats& points, const Ints& hexes, const py::object& regions,
         const py::object& hanging) { api::write_hex_mesh(path, hex_mesh_of(points, hexes, regions, hanging)); },
      py::arg("path"), py::arg("points"), py::arg("hexes"), py::arg("regions") = py::none(),
      py::arg("hanging") = py::none());
}
