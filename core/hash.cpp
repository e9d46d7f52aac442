#include "hash.h"

#include <cstring>

namespace sidestep {

namespace {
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
}  // namespace

std::uint64_t state_hash(const State& st) {
  Fnv1a f;
  f.value(st.time), f.value(st.step);
  f.array(st.x), f.array(st.y), f.array(st.heading), f.array(st.vx), f.array(st.vy), f.array(st.arrived), f.array(st.arrival_time);
  f.value(st.pairs.size());
  for (const PairState& p : st.pairs) {
    f.value(p.i), f.value(p.j), f.value(p.z), f.value(p.zhat), f.value(p.estimate_started);
  }
  return f.h;
}

}  // namespace sidestep
