#include "bridged_spells.h"

#include <algorithm>
#include <cmath>

namespace sidestep {

BridgedSpells bridged_spells(std::size_t aircraft, std::int64_t gap_steps) {
  BridgedSpells b;
  b.gap_steps = gap_steps;
  b.spell.assign(aircraft, 0.0), b.gap.assign(aircraft, 0), b.longest.assign(aircraft, 0.0);
  return b;
}

std::int64_t bridge_steps(double gap, double dt) {
  // The nudge takes a gap of whole steps whose division rounds just under a half (0.145 s
  // at 0.01 s is 14.499999999999998) to those steps, as scripts/blocking_yardstick.py does.
  return static_cast<std::int64_t>(std::llround(gap / dt + 1e-9));
}

void add_step(BridgedSpells& b, const std::vector<Mode>& modes, double dt) {
  for (std::size_t i = 0; i < b.spell.size(); ++i) {
    if (modes[i] == Mode::blocking) {
      // A spell in progress takes its break in; (spell + dt gap) + dt, the yardstick's order.
      b.spell[i] = (b.spell[i] > 0.0 ? b.spell[i] + dt * static_cast<double>(b.gap[i]) : 0.0) + dt;
      b.gap[i] = 0;
      b.longest[i] = std::max(b.longest[i], b.spell[i]);
    } else if (++b.gap[i] > b.gap_steps) {
      b.spell[i] = 0.0, b.gap[i] = 0;
    }
  }
}

}  // namespace sidestep
