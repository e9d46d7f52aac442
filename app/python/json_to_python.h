#pragma once
// nlohmann::json -> Python objects, equal to what json.loads gives for the text the
// command line writes: numbers that JSON cannot hold (NaN, infinities) are None, as
// nlohmann's dump() writes them null.
#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

namespace sidestep::python {

pybind11::object to_python(const nlohmann::json& j);

}  // namespace sidestep::python
