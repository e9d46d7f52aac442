#pragma once
// A hash of the whole state, for determinism tests (Box2D's test_determinism).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "state.h"

namespace sidestep {

// 64-bit FNV-1a over raw bytes: the same bits give the same hash on every run.
struct Fnv1a {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t k = 0; k < n; ++k) h = (h ^ c[k]) * 0x100000001b3ULL;
  }
  template <class T>
  void value(const T& v) { bytes(&v, sizeof v); }
  template <class T>
  void array(const std::vector<T>& v) { value(v.size()), bytes(v.data(), v.size() * sizeof(T)); }
};

std::uint64_t state_hash(const State& st);

}  // namespace sidestep
