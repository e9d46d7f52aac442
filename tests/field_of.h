#pragma once
// One field of every element of a vector, as a vector of its own: the tests compare
// and hash the step's per-pair records (core/step_output.h) field by field with it.
#include <vector>

namespace sidestep {

template <class T, class Field>
auto field_of(const std::vector<T>& v, const Field& field) {
  std::vector<decltype(field(v.front()))> out;
  out.reserve(v.size());
  for (const T& x : v) out.push_back(field(x));
  return out;
}

}  // namespace sidestep
