// aperture._aperture: the renderer in-process for Python (python/aperture/__init__.py wraps
// it). Options arrive as the CLI's own argument list and go through ParseRenderOptions, so
// every check and message is the command line's; a UsageError becomes ValueError.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "apps/options.h"
#include "apps/render_session.h"
#include "tracer/scene/parser.h"

namespace py = pybind11;

namespace {

// (H, W, 3) float32, row 0 at the top, as ImageRGB stores it.
py::array_t<float> ToArray(const aperture::ImageRGB& image) {
    py::array_t<float> out({image.height, image.width, 3});
    std::copy(image.rgb.begin(), image.rgb.end(), out.mutable_data());
    return out;
}

// Python's own SIGINT handler only sets a flag while C++ runs without the GIL; each batch's
// progress call takes the GIL, runs the handler (PyErr_CheckSignals) and the user's callback,
// and an exception from either (KeyboardInterrupt) stops the render after that batch and is
// raised once Render returns.
py::dict Render(const std::vector<std::string>& args, const py::object& progress,
                const std::optional<std::string>& sceneText) {
    const aperture::RenderOptions options = aperture::ParseRenderOptions(args);
    std::atomic<bool> stop{false};
    std::unique_ptr<py::error_already_set> pending;
    const aperture::SessionProgress onProgress = [&](int64_t spp, int64_t total, double seconds) {
        py::gil_scoped_acquire gil;
        if (pending)
            return;
        try {
            if (PyErr_CheckSignals() != 0)
                throw py::error_already_set();
            if (!progress.is_none())
                progress(spp, total, seconds);
        } catch (py::error_already_set& e) {
            pending = std::make_unique<py::error_already_set>(std::move(e));
            stop.store(true);
        }
    };
    aperture::SessionResult r;
    {
        py::gil_scoped_release release;
        r = aperture::RenderSession(options, onProgress, &stop, sceneText ? &*sceneText : nullptr);
    }
    if (pending)
        throw *pending;
    if (PyErr_CheckSignals() != 0)  // a Ctrl-C during the last batch
        throw py::error_already_set();
    py::dict metadata;
    for (const auto& [key, value] : r.metadata)
        metadata[py::str(key)] = value;
    py::dict out;
    out["image"] = ToArray(r.image);
    out["variance"] = r.variance ? py::object(ToArray(*r.variance)) : py::none();
    out["stats_json"] = r.statsJson;
    out["metadata"] = metadata;
    out["frame"] = r.frame;
    out["spp"] = r.spp;
    out["interrupted"] = r.interrupted;
    out["device_fault"] = r.deviceFault;
    out["notes"] = r.notes;
    return out;
}

}  // namespace

PYBIND11_MODULE(_aperture, m) {
    m.doc() = "Aperture's renderer in-process; use the aperture package, not this module.";
    // Scene errors name the file, line and column, as the CLI prints them.
    py::register_exception<aperture::SceneError>(m, "SceneError", PyExc_ValueError);
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p)
                std::rethrow_exception(p);
        } catch (const aperture::UsageError& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        }
    });
    m.def("render", &Render, py::arg("args"), py::arg("progress") = py::none(),
          py::arg("scene_text") = py::none(),
          "Renders with `aperture render` arguments (the scene: args[0], or scene_text named "
          "by it); returns a dict of numpy arrays and stats.");
    m.def(
        "check_options",
        [](const std::vector<std::string>& args) { aperture::ParseRenderOptions(args); },
        py::arg("args"), "Raises ValueError where `aperture render ARGS` would be a usage error.");
    m.def("list_devices", &aperture::DeviceDescriptions,
          "The Vulkan devices, as `aperture list-devices` prints them.");
    m.attr("render_usage") = aperture::RenderUsage();
}
