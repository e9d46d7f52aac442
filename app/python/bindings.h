#pragma once
// The parts of the Python module `sidestep`, each adding its classes and functions
// to the module (module.cpp calls them in order). Reference: docs/python.md.
#include <pybind11/pybind11.h>

namespace sidestep::python {

void bind_scenario(pybind11::module_& m);  // Aircraft, Scenario, load()
void bind_run(pybind11::module_& m);       // RunResult, run(), MODES
void bind_studies(pybind11::module_& m);   // SweepResult, sweep(), bifurcation()
void bind_render(pybind11::module_& m);    // render()
void bind_inspect(pybind11::module_& m);   // inspect()

}  // namespace sidestep::python
