// The Python module's native part (_glint): scenes, cameras, materials and render(), over the
// public C++ API. glint/__init__.py gives it its Python face.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>

#include "glint/glint.h"

namespace py = pybind11;
namespace api = glint::api;

namespace {

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;
using IndexArray = py::array_t<uint32_t, py::array::c_style | py::array::forcecast>;

std::span<const float> rows_of(const std::optional<FloatArray>& a, py::ssize_t columns,
                               const char* what) {
    if (!a) return {};
    if (a->ndim() != 2 || a->shape(1) != columns)
        throw py::value_error(std::string(what) + " must be an N×" + std::to_string(columns) +
                              " array");
    return {a->data(), size_t(a->size())};
}

// The image's values handed to NumPy without a copy: the array owns them through a capsule.
py::array_t<float> to_array(api::Image&& image) {
    auto* values = new std::vector<float>(std::move(image.values()));
    py::capsule owner(values, [](void* p) { delete static_cast<std::vector<float>*>(p); });
    const py::ssize_t h = image.height(), w = image.width(), c = image.channel_count();
    return py::array_t<float>({h, w, c},
                              {w * c * py::ssize_t(sizeof(float)), c * py::ssize_t(sizeof(float)),
                               py::ssize_t(sizeof(float))},
                              values->data(), owner);
}

// Renders on a thread of its own while this one, holding the GIL only briefly, passes on
// progress and watches for Ctrl-C (Python only sees signals on its main thread): an interrupt
// or an exception in the callback cancels the render, which ends after its pass.
py::tuple render(const api::Scene& scene, const std::map<std::string, std::string>& options,
                 int threads, const std::optional<py::function>& progress) {
    api::RenderOptions render_options;
    render_options.values = options;
    render_options.threads = threads;
    std::atomic<bool> cancel{false};
    std::atomic<double> done{0.0};
    api::RenderControl control;
    control.cancelled = [&] { return cancel.load(); };
    control.progress = [&](double d) { done.store(d); };
    std::optional<api::RenderResult> result;
    std::exception_ptr error;
    std::mutex mutex;
    std::condition_variable finished_signal;
    bool finished = false, interrupted = false;
    {
        py::gil_scoped_release release;
        std::thread worker([&] {
            try {
                result = api::render(scene, render_options, control);
            } catch (...) {
                error = std::current_exception();
            }
            std::lock_guard lock(mutex);
            finished = true;
            finished_signal.notify_one();
        });
        double reported = -1.0;
        while (true) {
            {
                std::unique_lock lock(mutex);
                if (finished_signal.wait_for(lock, std::chrono::milliseconds(50),
                                             [&] { return finished; }))
                    break;
            }
            py::gil_scoped_acquire acquire;
            if (interrupted) continue;
            if (PyErr_CheckSignals() != 0) {
                interrupted = true;
                cancel = true;
                continue;
            }
            const double d = done.load();
            if (progress && d != reported) {
                reported = d;
                try {
                    (*progress)(d);
                } catch (py::error_already_set& e) {
                    e.restore();
                    interrupted = true;
                    cancel = true;
                }
            }
        }
        worker.join();
    }
    if (interrupted) throw py::error_already_set();
    if (error) std::rethrow_exception(error);
    if (progress && result->complete) (*progress)(1.0);
    std::vector<std::string> channels = result->image.channels();
    return py::make_tuple(to_array(std::move(result->image)), channels, result->complete,
                          result->done);
}

void write_array(const std::string& path, const FloatArray& pixels, float exposure) {
    if (pixels.ndim() != 3 || pixels.shape(2) != 3)
        throw py::value_error("write: expected an H×W×3 array");
    api::Image image(int(pixels.shape(1)), int(pixels.shape(0)), {"R", "G", "B"});
    std::copy_n(pixels.data(), pixels.size(), image.values().begin());
    api::write(image, path, {exposure, false});
}

}  // namespace

PYBIND11_MODULE(_glint, m) {
    m.doc() = "glint's native module; use the glint package";
    py::register_exception<api::Error>(m, "Error", PyExc_ValueError);
    m.def("version", &api::version);

    py::enum_<api::Projection>(m, "Projection")
        .value("perspective", api::Projection::kPerspective)
        .value("orthographic", api::Projection::kOrthographic)
        .value("equirectangular", api::Projection::kEquirectangular);

    py::class_<api::Camera>(m, "CameraValues")
        .def(py::init<>())
        .def_readwrite("eye", &api::Camera::eye)
        .def_readwrite("target", &api::Camera::target)
        .def_readwrite("up", &api::Camera::up)
        .def_readwrite("projection", &api::Camera::projection)
        .def_readwrite("fov_degrees", &api::Camera::fov_degrees)
        .def_readwrite("ortho_height", &api::Camera::ortho_height)
        .def_readwrite("aperture_radius", &api::Camera::aperture_radius)
        .def_readwrite("focus_distance", &api::Camera::focus_distance)
        .def_readwrite("near_clip", &api::Camera::near_clip)
        .def_readwrite("far_clip", &api::Camera::far_clip);

    py::class_<api::Material>(m, "Material")
        .def(py::init<>())
        .def_readwrite("name", &api::Material::name)
        .def_readwrite("base_color", &api::Material::base_color)
        .def_readwrite("emission", &api::Material::emission)
        .def_readwrite("metallic", &api::Material::metallic)
        .def_readwrite("roughness", &api::Material::roughness)
        .def_readwrite("transmission", &api::Material::transmission)
        .def_readwrite("ior", &api::Material::ior)
        .def_readwrite("metallic_roughness", &api::Material::metallic_roughness);

    py::class_<api::Scene>(m, "NativeScene")
        .def(py::init<>())
        .def_static("load", &api::Scene::load, py::call_guard<py::gil_scoped_release>())
        .def_static("built_in", &api::Scene::built_in)
        .def("copy", [](const api::Scene& s) { return api::Scene(s); })
        .def_property_readonly("warnings", &api::Scene::warnings)
        .def("get_camera", &api::Scene::camera)
        .def("set_camera", &api::Scene::set_camera)
        .def_property_readonly("material_count", &api::Scene::material_count)
        .def("material", &api::Scene::material)
        .def("set_material", &api::Scene::set_material)
        .def("add_material", &api::Scene::add_material)
        .def_property_readonly("object_count", &api::Scene::object_count)
        .def(
            "add_mesh",
            [](api::Scene& s, const FloatArray& positions, const IndexArray& indices,
               size_t material, const std::optional<FloatArray>& normals,
               const std::optional<FloatArray>& uvs) {
                if (indices.ndim() != 2 || indices.shape(1) != 3)
                    throw py::value_error("indices must be an M×3 array");
                return s.add_mesh(rows_of(positions, 3, "positions"),
                                  {indices.data(), size_t(indices.size())}, material,
                                  rows_of(normals, 3, "normals"), rows_of(uvs, 2, "uvs"));
            },
            py::arg("positions"), py::arg("indices"), py::arg("material") = 0,
            py::arg("normals") = py::none(), py::arg("uvs") = py::none())
        .def("add_point_light", &api::Scene::add_point_light, py::arg("position"), py::arg("color"),
             py::arg("intensity"))
        .def("set_background", &api::Scene::set_background);

    m.def("render", &render, py::arg("scene"), py::arg("options"), py::arg("threads") = 0,
          py::arg("progress") = py::none());
    m.def("write", &write_array, py::arg("path"), py::arg("pixels"), py::arg("exposure") = 0.0f);
}
