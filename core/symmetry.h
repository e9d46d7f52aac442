#pragma once
// Exact mirror symmetry: a pair that is the mirror image of itself and has no noise
// cannot be separated by any symmetric deterministic rule (docs/model.md, "Exact symmetry").
#include "params.h"

namespace sidestep {

// True for two aircraft that a reflection maps onto each other (starts, targets,
// initial headings, speeds and biases), within a relative tolerance of 1e-9.
bool mirror_symmetric_pair(const Scenario& s);

}  // namespace sidestep
