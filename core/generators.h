#pragma once
// Crowds from a few numbers, for the [[generate]] tables of scenario files: a ring of
// aircraft swapping to the opposite point, and random start/target pairs in a box.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "params.h"

namespace sidestep {

// count aircraft evenly on a circle (radius m, around center), each flying to the
// diametrically opposite point. Names are prefix1, prefix2, ...
std::vector<AircraftDef> ring_crowd(int count, double radius, Vec2 center,
                                    const std::string& prefix);

// count start/target pairs uniform in the box [lower, upper] (m), starts at least
// min_distance (m) from each other and targets likewise, each target farther than
// min_distance from its start. Deterministic in seed. Empty if they do not fit.
std::vector<AircraftDef> random_crowd(int count, Vec2 lower, Vec2 upper, double min_distance,
                                      std::uint64_t seed, const std::string& prefix);

// The dense crowd of the benchmarks: count random start/target pairs at one aircraft
// per 100 m^2 (a square of side sqrt(count) * 10 m), starts and targets 3 m apart,
// the default sensing radius and the default model otherwise.
Scenario benchmark_crowd(int count, std::uint64_t seed = 1);

// s with its aircraft listed in a fixed random order (Fisher-Yates on splitmix64 from
// seed), as a hand-written or exported file may list them.
Scenario in_random_order(Scenario s, std::uint64_t seed);

// Beyond this distance (m) the unsafe arc of an aircraft flying at `speed` is empty:
// Delta > 0 iff alpha (d^2 - r^2) < 4 v d, i.e. d < 2v/alpha + sqrt(4v^2/alpha^2 + r^2).
double filter_reach(const ModelParams& m, double speed);

// The sensing radius a crowd gets when the file gives none: 1.5 times the reach of
// the fastest aircraft (docs/model.md, "Many aircraft").
double default_sensing_radius(const Scenario& s);

}  // namespace sidestep
