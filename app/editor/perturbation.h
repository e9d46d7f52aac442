#pragma once
// An aircraft moved by hand while the run plays: a "what if" that the live run applies
// when it reaches the step (and again whenever it re-steps through it), so that the
// recovery from it is part of the recorded history. Moves belong to the editing
// session, not to the scenario file: they are undone like edits, never saved.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/params.h"
#include "core/state.h"

namespace sidestep::editor {

struct Perturbation {
  std::int64_t step = 0;    // the state of this step is moved, before it is stepped
  std::size_t aircraft = 0;
  Vec2 position{0.0, 0.0};  // m
  bool operator==(const Perturbation&) const = default;
};

// Applies the moves due at st.step (an arrived aircraft moved away flies again).
// Applying twice is harmless: the aircraft is put at the same place.
void apply_moves(const std::vector<Perturbation>& moves, State& st);
// The first step at which two lists of moves differ; -1 when they are equal.
std::int64_t first_difference(const std::vector<Perturbation>& a, const std::vector<Perturbation>& b);
// Adds a move, replacing one of the same aircraft at the same step; keeps step order.
void add_move(std::vector<Perturbation>& moves, const Perturbation& p);
// After aircraft `removed` left the scenario: its moves go, later indices shift down.
void forget_aircraft(std::vector<Perturbation>& moves, std::size_t removed);

}  // namespace sidestep::editor
