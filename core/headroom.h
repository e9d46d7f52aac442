#pragma once
// Growing the step's per-pair arrays. A crowd's pair count creeps up and down by a few
// pairs a step; std::vector, sized exactly the first time, doubles (and copies) every
// array the first time the count grows past it, in one step (a million aircraft: about
// 70 ms in the run's second or third step). Making room for a quarter more once is
// cheaper in memory than the doubling and copies nothing while the count stays within it.
#include <cstddef>
#include <vector>

namespace sidestep {

// v.resize(n), making room for n + n / 4 elements when n does not fit.
template <class T>
void resize_with_headroom(std::vector<T>& v, std::size_t n) {
  if (n > v.capacity()) v.reserve(n + n / 4);
  v.resize(n);
}

}  // namespace sidestep
