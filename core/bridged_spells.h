#pragma once
// Def. 1's blocking spells with short breaks bridged (docs/crowd-rules.md, "Slowing down
// while blocked, and spells that flicker"): an aircraft that flickers out of blocking for a
// step or two is as stuck as one that never leaves it, so a spell survives up to
// gap_steps steps out of blocking and runs from its first blocked step to its last,
// breaks included. With gap_steps = 0 these are Def. 1's unbroken spells, the summary's.
// scripts/blocking_yardstick.py --merge-gap counts the same from a trace.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "step_output.h"

namespace sidestep {

struct BridgedSpells {
  std::int64_t gap_steps = 0;     // the longest break bridged, in steps
  std::vector<double> spell;      // s, per aircraft: the spell so far, to its last blocked step
  std::vector<std::int64_t> gap;  // per aircraft: steps out of blocking since then
  std::vector<double> longest;    // s, per aircraft: its longest bridged spell
};

BridgedSpells bridged_spells(std::size_t aircraft, std::int64_t gap_steps);

// The steps nearest gap (s) at a step of dt (s): what --merge-gap S bridges.
std::int64_t bridge_steps(double gap, double dt);

// Adds one step's modes (in the aircraft's order), of dt (s).
void add_step(BridgedSpells& b, const std::vector<Mode>& modes, double dt);

}  // namespace sidestep
