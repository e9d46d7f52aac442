// The Python module `sidestep`: scenarios, runs with numpy traces, sweeps, the
// bifurcation diagram and headless rendering (docs/python.md).
#include "bindings.h"

PYBIND11_MODULE(sidestep, m) {
  m.doc() = "sidestep: opinion-guided safety filters for airplane encounters (docs/python.md)";
  m.attr("__version__") = SIDESTEP_VERSION;
  sidestep::python::bind_scenario(m);
  sidestep::python::bind_run(m);
  sidestep::python::bind_studies(m);
  sidestep::python::bind_render(m);
  sidestep::python::bind_inspect(m);
}
