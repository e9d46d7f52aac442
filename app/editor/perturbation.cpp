#include "perturbation.h"

#include <algorithm>

namespace sidestep::editor {

void apply_moves(const std::vector<Perturbation>& moves, State& st) {
  for (const Perturbation& p : moves) {
    if (p.step != st.step || p.aircraft >= st.x.size()) continue;
    st.x[p.aircraft] = p.position[0];
    st.y[p.aircraft] = p.position[1];
    st.arrived[p.aircraft] = 0;
  }
}

std::int64_t first_difference(const std::vector<Perturbation>& a, const std::vector<Perturbation>& b) {
  std::int64_t first = -1;
  auto consider = [&](const Perturbation& p) { first = first < 0 ? p.step : std::min(first, p.step); };
  for (const Perturbation& p : a)
    if (std::find(b.begin(), b.end(), p) == b.end()) consider(p);
  for (const Perturbation& p : b)
    if (std::find(a.begin(), a.end(), p) == a.end()) consider(p);
  return first;
}

void add_move(std::vector<Perturbation>& moves, const Perturbation& p) {
  std::erase_if(moves, [&](const Perturbation& q) { return q.step == p.step && q.aircraft == p.aircraft; });
  const auto at = std::upper_bound(moves.begin(), moves.end(), p,
                                   [](const Perturbation& a, const Perturbation& b) { return a.step < b.step; });
  moves.insert(at, p);
}

void forget_aircraft(std::vector<Perturbation>& moves, std::size_t removed) {
  std::erase_if(moves, [&](const Perturbation& p) { return p.aircraft == removed; });
  for (Perturbation& p : moves)
    if (p.aircraft > removed) --p.aircraft;
}

}  // namespace sidestep::editor
