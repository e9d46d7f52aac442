#pragma once
// How a pair's opinions form when the filter first finds a desired heading unsafe:
// who enters blocking mode when, their first opinions, and how long their signs
// disagree before they settle on one way round.
#include "results.h"

namespace sidestep::app::repro {

// Signs that agree (z1 z2 >= 0) for this long have settled.
inline constexpr double kSettledAfter = 1.0;  // s

// Aircraft 0 and 1 of a trace recorded at every step.
OpinionTransient opinion_transient(const Trace& every_step);

// The integral of |z| dt of aircraft i over the trace (trapezoids; NaN samples skipped).
double opinion_integral(const Trace& t, std::size_t i);

}  // namespace sidestep::app::repro
