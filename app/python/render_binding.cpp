// sidestep.render(): a scenario drawn headless to a .png, an .mp4 or a folder of
// frames, through the same code as `sidestep render` (render/export/render_file.h).
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>

#include "bindings.h"
#include "render/export/render_file.h"

namespace py = pybind11;
using namespace pybind11::literals;

namespace sidestep::python {

namespace {

long render(const Scenario& scenario, const std::filesystem::path& path, bool compare, bool figure,
            bool ghost, bool opinion, std::optional<double> time, int width, int height, double fps,
            double speed, double hold, std::optional<int> select, std::optional<bool> supersample,
            std::optional<double> zoom) {
  outputs::RenderRequest request;
  request.out = path.string();
  request.compare = compare, request.figure = figure, request.ghost = ghost;
  request.time = time;
  request.width = width, request.height = height;
  request.fps = fps, request.speed = speed, request.hold = hold;
  request.select = select;
  request.supersample = supersample;
  request.zoom = zoom;
  Scenario s = scenario;
  s.opinion.enabled = opinion;
  if (const std::string err = outputs::check_render_request(request, s, ""); !err.empty())
    throw py::value_error(err);
  // The command line's default limits (docs/reliability.md): no --max-work here.
  if (const std::string err = outputs::render_over_limit(request, s, WorkLimits{}, ""); !err.empty())
    throw py::value_error(err);
  outputs::RenderDone done;
  {
    py::gil_scoped_release free_python;
    done = outputs::render_to_file(s, request);
  }
  if (!done.error.empty()) throw py::value_error(done.error);
  return done.frames;
}

}  // namespace

void bind_render(py::module_& m) {
  m.def("render", &render, "scenario"_a, "path"_a, py::kw_only(), "compare"_a = false,
        "figure"_a = false, "ghost"_a = false, "opinion"_a = true, "time"_a = py::none(),
        "width"_a = 1280, "height"_a = 720, "fps"_a = 30.0, "speed"_a = 1.0, "hold"_a = 1.0,
        "select"_a = py::none(), "supersample"_a = py::none(), "zoom"_a = py::none(),
        "Draw the scenario headless (OSMesa) as `sidestep render` does: path ending in .png "
        "(one frame at `time` s, default the end, or the figure with figure=True), .mp4 (H.264, "
        "needs ffmpeg) or a folder of numbered PNG frames. compare: filter only and with "
        "opinions side by side; ghost: the other mode faintly behind; opinion: the mode of a "
        "single panel; zoom: the square of that half-side (m) around the selected aircraft, "
        "following it. Returns the number of frames written; nothing is written on error "
        "(ValueError). The GIL is released while it draws.");
}

}  // namespace sidestep::python
