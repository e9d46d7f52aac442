#pragma once
// A std::vector handed to numpy without copying: the vector moves into a capsule that
// the array holds as its base, and is freed with the last view of it.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <vector>

namespace sidestep::python {

// shape's product must be v.size(); the array is C-contiguous (row-major).
template <class T>
pybind11::array_t<T> as_numpy(std::vector<T>&& v, std::vector<pybind11::ssize_t> shape) {
  auto* owned = new std::vector<T>(std::move(v));
  pybind11::capsule owner(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return pybind11::array_t<T>(std::move(shape), owned->data(), owner);
}

}  // namespace sidestep::python
