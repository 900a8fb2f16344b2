// The Python module `isolux` (docs/python.md): the public facade
// (include/isolux/isolux.h) with numpy arrays in and out. Every call that
// computes runs with the GIL released, on a worker thread, while the
// calling thread watches for Ctrl-C: a KeyboardInterrupt cancels the work
// (api::cancel) within a tenth of a second. The facade's errors become
// isolux.InputError and isolux.UsageError (both ValueErrors) with its
// one-line messages; nothing is printed.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "isolux/isolux.h"

namespace py = pybind11;
namespace api = isolux::api;

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// An (N, 3) array as N vectors.
std::vector<api::Vec3> vectors(const Array& array, const char* name) {
  if (array.ndim() != 2 || array.shape(1) != 3) {
    std::string shape = "(";
    for (py::ssize_t d = 0; d < array.ndim(); ++d)
      shape += (d ? ", " : "") + std::to_string(array.shape(d));
    if (array.ndim() == 1) shape += ",";
    throw py::value_error(std::string(name) + ": expected an (N, 3) array, got shape " + shape +
                          ")");
  }
  const auto view = array.unchecked<2>();
  std::vector<api::Vec3> out(static_cast<std::size_t>(view.shape(0)));
  for (py::ssize_t i = 0; i < view.shape(0); ++i)
    out[static_cast<std::size_t>(i)] = {view(i, 0), view(i, 1), view(i, 2)};
  return out;
}

std::vector<api::Vec3> optionalVectors(const std::optional<Array>& array, const char* name) {
  return array ? vectors(*array, name) : std::vector<api::Vec3>{};
}

py::array_t<double> asArray(std::vector<double> values) {
  auto* owned = new std::vector<double>(std::move(values));
  py::capsule free(owned, [](void* p) { delete static_cast<std::vector<double>*>(p); });
  return py::array_t<double>({static_cast<py::ssize_t>(owned->size())}, owned->data(), free);
}

py::array_t<double> asArray(const std::vector<api::Vec3>& values) {
  py::array_t<double> out({static_cast<py::ssize_t>(values.size()), py::ssize_t{3}});
  auto view = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < values.size(); ++i)
    for (int a = 0; a < 3; ++a)
      view(static_cast<py::ssize_t>(i), a) = values[i][static_cast<std::size_t>(a)];
  return out;
}

template <class T>
py::array_t<T> asArray(const std::vector<T>& values) {
  py::array_t<T> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

// Runs `work` without the GIL on a worker thread; the calling thread polls
// for signals (Python runs its handlers on the main thread only) and
// cancels the work when one raises.
template <class Work>
auto interruptible(Work&& work) -> decltype(work()) {
  using Result = decltype(work());
  std::optional<Result> result;
  std::exception_ptr error;
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  py::gil_scoped_release release;
  std::thread worker([&] {
    try {
      result.emplace(work());
    } catch (...) {
      error = std::current_exception();
    }
    const std::lock_guard<std::mutex> lock(mutex);
    done = true;
    finished.notify_one();
  });
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex);
      if (finished.wait_for(lock, std::chrono::milliseconds(100), [&] { return done; })) break;
    }
    py::gil_scoped_acquire acquire;
    if (PyErr_CheckSignals() != 0) {
      api::cancel();
      worker.join();
      api::resetCancel();
      throw py::error_already_set();
    }
  }
  worker.join();
  if (error) std::rethrow_exception(error);
  return std::move(*result);
}

api::Rgb rgb(const py::handle& value, const char* what) {
  if (py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value)) {
    const double x = value.cast<double>();
    return {x, x, x};
  }
  const auto c = value.cast<std::vector<double>>();
  if (c.size() != 3) throw py::value_error(std::string(what) + ": expected a number or [r, g, b]");
  return {c[0], c[1], c[2]};
}

api::Scene sceneFromPolygons(const py::list& polygons, const std::string& units) {
  if (units != "radiometric" && units != "photometric")
    throw py::value_error("units: expected 'radiometric' or 'photometric', got '" + units + "'");
  std::vector<api::Polygon> in;
  for (const py::handle& item : polygons) {
    const auto d = item.cast<py::dict>();
    api::Polygon p;
    if (d.contains("name")) p.name = d["name"].cast<std::string>();
    if (!d.contains("vertices")) throw py::value_error("a polygon needs 'vertices'");
    for (const auto& v : d["vertices"].cast<std::vector<std::vector<double>>>()) {
      if (v.size() != 3) throw py::value_error("vertices: each vertex is [x, y, z]");
      p.vertices.push_back({v[0], v[1], v[2]});
    }
    if (d.contains("emission")) p.emission = rgb(d["emission"], "emission");
    if (d.contains("reflectance")) p.reflectance = rgb(d["reflectance"], "reflectance");
    for (const auto& [key, value] : d) {
      const auto k = key.cast<std::string>();
      if (k != "name" && k != "vertices" && k != "emission" && k != "reflectance")
        throw py::value_error("a polygon has no key '" + k +
                              "' (name, vertices, emission, reflectance)");
    }
    in.push_back(std::move(p));
  }
  return api::Scene::fromPolygons(
      in, units == "photometric" ? api::Units::kPhotometric : api::Units::kRadiometric);
}

py::dict meshDict(const api::Mesh& mesh) {
  std::vector<long long> offsets{0}, nodes;
  std::vector<int> types, surfaces, regions, emitters;
  std::vector<bool> inside;
  std::vector<double> bounds;
  for (const api::Mesh::Cell& c : mesh.cells) {
    types.push_back(c.type);
    nodes.insert(nodes.end(), c.nodes.begin(), c.nodes.end());
    offsets.push_back(static_cast<long long>(nodes.size()));
    surfaces.push_back(c.surface);
    regions.push_back(c.region);
    emitters.push_back(c.emitter);
    inside.push_back(c.inside);
    bounds.push_back(c.errorBound);
  }
  std::vector<api::Vec3> rgbs(mesh.irradianceRgb.begin(), mesh.irradianceRgb.end());
  py::dict d;
  d["points"] = asArray(mesh.points);
  d["irradiance"] = asArray(std::vector<double>(mesh.irradiance));
  d["irradiance_rgb"] = asArray(rgbs);
  d["cell_types"] = asArray(types);
  d["cell_offsets"] = asArray(offsets);
  d["cell_nodes"] = asArray(nodes);
  d["surface_id"] = asArray(surfaces);
  d["region"] = asArray(regions);
  d["emitter"] = asArray(emitters);
  d["inside"] = asArray(std::vector<int>(inside.begin(), inside.end())).attr("astype")("bool");
  d["error_bound"] = asArray(std::move(bounds));
  return d;
}

// [(id, name)] per receiver.
py::list receiverList(const std::vector<api::Receiver>& receivers) {
  py::list out;
  for (const api::Receiver& r : receivers)
    out.append(py::make_tuple(r.id, r.name));
  return out;
}

}  // namespace

PYBIND11_MODULE(isolux, m) {
  m.doc() =
      "isolux: error-bounded direct and reflected light on the surfaces of buildings "
      "(docs/python.md).";
  m.attr("__version__") = api::version();

  static py::exception<api::Error> error(m, "Error", PyExc_ValueError);
  static py::object inputError = py::reinterpret_steal<py::object>(PyErr_NewExceptionWithDoc(
      "isolux.InputError", "Bad input: a file, a scene's content, a point.", error.ptr(), nullptr));
  static py::object usageError = py::reinterpret_steal<py::object>(PyErr_NewExceptionWithDoc(
      "isolux.UsageError", "A bad option or combination of options.", error.ptr(), nullptr));
  m.attr("InputError") = inputError;
  m.attr("UsageError") = usageError;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const api::Error& e) {
      switch (e.kind()) {
        case api::Error::Kind::kInput:
          PyErr_SetString(inputError.ptr(), e.what());
          break;
        case api::Error::Kind::kUsage:
          PyErr_SetString(usageError.ptr(), e.what());
          break;
        case api::Error::Kind::kCancelled:
          PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
          break;
      }
    }
  });

  py::class_<api::Scene>(m, "Scene", "A validated scene (docs/scene-format.md).")
      .def_static(
          "read",
          [](const std::string& path) {
            return interruptible([&] { return api::Scene::read(path); });
          },
          py::arg("path"), "Reads a scene file and what it includes.")
      .def_static("from_polygons", &sceneFromPolygons, py::arg("polygons"),
                  py::arg("units") = "radiometric",
                  "A scene of polygons: dicts with 'vertices' ((K, 3), counter-clockwise seen "
                  "from the front) and optional 'name', 'emission' (radiance: a number or "
                  "[r, g, b]) and 'reflectance'.")
      .def_property_readonly("surfaces", &api::Scene::surfaces)
      .def_property_readonly("emitters", &api::Scene::emitters)
      .def_property_readonly("path", &api::Scene::path)
      .def_property_readonly("units",
                             [](const api::Scene& s) {
                               return s.units() == api::Units::kPhotometric ? "photometric"
                                                                            : "radiometric";
                             })
      .def_property_readonly("receivers",
                             [](const api::Scene& s) { return receiverList(s.receivers()); });

  m.def(
      "irradiance",
      [](const api::Scene& scene, const Array& points, const Array& normals, bool unoccluded,
         double tolerance, double floor) {
        const std::vector<api::Vec3> p = vectors(points, "points");
        const std::vector<api::Vec3> n = vectors(normals, "normals");
        return asArray(interruptible([&] {
          return api::irradiance(scene, p, n, {unoccluded, tolerance, floor});
        }));
      },
      py::arg("scene"), py::arg("points"), py::arg("normals"), py::kw_only(),
      py::arg("unoccluded") = false, py::arg("tolerance") = 0.01, py::arg("floor") = 0.001,
      "The direct irradiance at each point (N, 3) with its front normal (N, 3), as "
      "`isolux irradiance` computes it; unoccluded: no visibility; tolerance and floor (lx): "
      "the bound of the luminaires' light.");

  m.def(
      "cylindrical_irradiance",
      [](const api::Scene& scene, const Array& points, const Array& axes, bool unoccluded) {
        const std::vector<api::Vec3> p = vectors(points, "points");
        const std::vector<api::Vec3> a = vectors(axes, "axes");
        const std::vector<api::CylindricalValue> e =
            interruptible([&] { return api::cylindricalIrradiance(scene, p, a, {unoccluded}); });
        std::vector<double> values, errors;
        for (const api::CylindricalValue& x : e) {
          values.push_back(x.value);
          errors.push_back(x.estimatedError);
        }
        return py::make_tuple(asArray(std::move(values)), asArray(std::move(errors)));
      },
      py::arg("scene"), py::arg("points"), py::arg("axes"), py::kw_only(),
      py::arg("unoccluded") = false,
      "(values, estimated_errors): the cylindrical irradiance about each axis (N, 3), as "
      "`isolux irradiance --cylindrical`; axes (0, 0, 1) give EN 12464-1's E_z.");

  m.def(
      "semi_cylindrical_irradiance",
      [](const api::Scene& scene, const Array& points, const Array& axes,
         std::array<double, 3> facing, bool unoccluded) {
        const std::vector<api::Vec3> p = vectors(points, "points");
        const std::vector<api::Vec3> a = vectors(axes, "axes");
        const api::Vec3 f{facing[0], facing[1], facing[2]};
        const std::vector<api::CylindricalValue> e = interruptible(
            [&] { return api::semiCylindricalIrradiance(scene, p, a, f, {unoccluded}); });
        std::vector<double> values, errors;
        for (const api::CylindricalValue& x : e) {
          values.push_back(x.value);
          errors.push_back(x.estimatedError);
        }
        return py::make_tuple(asArray(std::move(values)), asArray(std::move(errors)));
      },
      py::arg("scene"), py::arg("points"), py::arg("axes"), py::arg("facing"), py::kw_only(),
      py::arg("unoccluded") = false,
      "(values, estimated_errors): the semi-cylindrical irradiance about each axis (N, 3) "
      "facing `facing` (3), as `isolux irradiance --semi-cylindrical`.");

  py::class_<api::Field>(m, "Field", "A solved scene's field (docs/python.md).")
      .def(
          "probe",
          [](const api::Field& f, const Array& points, const std::optional<Array>& normals) {
            const std::vector<api::Vec3> p = vectors(points, "points");
            const std::vector<api::Vec3> n = optionalVectors(normals, "normals");
            return asArray(interruptible([&] { return f.probe(p, n); }));
          },
          py::arg("points"), py::arg("normals") = py::none(),
          "The field at each point, as `isolux probe` gives it; NaN off the field.")
      .def(
          "sample",
          [](const api::Field& f, const Array& points, const std::optional<Array>& normals) {
            const std::vector<api::Vec3> p = vectors(points, "points");
            const std::vector<api::Vec3> n = optionalVectors(normals, "normals");
            const std::vector<api::Sample> s = interruptible([&] { return f.sample(p, n); });
            std::vector<double> values, bounds;
            for (const api::Sample& x : s) {
              values.push_back(x.value);
              bounds.push_back(x.bound);
            }
            return py::make_tuple(asArray(std::move(values)), asArray(std::move(bounds)));
          },
          py::arg("points"), py::arg("normals") = py::none(),
          "(values, bounds): the field at each point and the error bound of its cell.")
      .def(
          "mesh",
          [](const api::Field& f, std::optional<int> surface) {
            return meshDict(interruptible([&] { return surface ? f.mesh(*surface) : f.mesh(); }));
          },
          py::arg("surface") = py::none(),
          "The cells as arrays (VTK types, offsets and nodes), of every receiver or one.")
      .def(
          "write",
          [](const api::Field& f, const std::string& directory) {
            interruptible([&] {
              f.write(directory);
              return 0;
            });
          },
          py::arg("directory"), "DIR/field.vtu, DIR/report.json, ... as `isolux solve` writes.")
      .def_property_readonly(
          "report",
          [](const api::Field& f) { return py::module_::import("json").attr("loads")(f.report()); })
      .def_property_readonly("receivers",
                             [](const api::Field& f) { return receiverList(f.receivers()); });

  m.def(
      "solve",
      [](const api::Scene& scene, std::optional<double> tolerance,
         std::optional<std::string> method, std::optional<int> budget, std::optional<int> threads,
         bool unoccluded, bool interreflection, std::optional<double> elementSize,
         std::optional<double> unshot, std::optional<double> clusters,
         std::optional<std::string> events, std::optional<std::string> zones,
         std::vector<double> isoluxLevels) {
        api::SolveOptions o;
        o.tolerance = tolerance;
        o.method = std::move(method);
        o.budget = budget;
        o.threads = threads;
        o.unoccluded = unoccluded;
        o.interreflection = interreflection;
        o.elementSize = elementSize;
        o.unshot = unshot;
        o.clusters = clusters;
        o.events = std::move(events);
        o.zones = std::move(zones);
        o.isoluxLevels = std::move(isoluxLevels);
        return interruptible([&] { return api::solve(scene, o); });
      },
      py::arg("scene"), py::kw_only(), py::arg("tolerance") = py::none(),
      py::arg("method") = py::none(), py::arg("budget") = py::none(),
      py::arg("threads") = py::none(), py::arg("unoccluded") = false,
      py::arg("interreflection") = true, py::arg("element_size") = py::none(),
      py::arg("unshot") = py::none(), py::arg("clusters") = py::none(),
      py::arg("events") = py::none(), py::arg("zones") = py::none(),
      py::arg("isolux_levels") = std::vector<double>{},
      "Solves the scene as `isolux solve` does (its options, the same checks; unset: the "
      "scene's settings, else the command's defaults, tolerance 0.05).");
}
