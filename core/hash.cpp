#include "hash.h"

namespace sidestep {

std::uint64_t state_hash(const State& st) {
  Fnv1a f;
  f.value(st.time), f.value(st.step);
  f.array(st.x), f.array(st.y), f.array(st.heading), f.array(st.vx), f.array(st.vy), f.array(st.arrived), f.array(st.arrival_time);
  f.value(st.pairs.size());
  for (const PairState& p : st.pairs) {
    f.value(p.i), f.value(p.j), f.value(p.z), f.value(p.zhat), f.value(p.estimate_started);
  }
  if (!st.opinion.empty()) f.array(st.opinion);  // network coupling only: pair hashes stay
  return f.h;
}

}  // namespace sidestep
