#pragma once
// The numbers of the run summary, accumulated step by step.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "encounters.h"
#include "params.h"
#include "state.h"
#include "step_output.h"

namespace sidestep {

struct AircraftSummary {
  int id = 0;
  std::string name;
  bool arrived = false;
  std::optional<double> flight_time;  // s, time of arrival; empty if it never arrived
  double path_length = 0.0;           // m
  double straight_distance = 0.0;     // m, |target - start|
  double time_cruising = 0.0, time_avoiding = 0.0, time_blocking = 0.0;  // s
  double final_opinion = 0.0;  // z steering it on its last flying step
  double longest_blocking = 0.0;  // s, its longest unbroken spell in blocking mode
  // s, when that spell began (the time of its first step, the first of equal spells);
  // empty if it never blocked
  std::optional<double> longest_blocking_start;
  double blocking_spell = 0.0;        // s, the spell still running (while accumulating)
  double blocking_spell_start = 0.0;  // s, when it began
};

struct Summary {
  std::string scenario;
  unsigned long long seed = 0;
  bool opinion = true;
  double dt = 0.0;                    // s
  std::int64_t steps = 0;
  double time = 0.0;                  // s, when the run stopped
  double radius = 0.0;                // m
  double min_separation = kInf;       // m, closest approach of any pair
  std::int64_t safety_violations = 0; // steps with a pair closer than radius - tolerance
  double separation_tolerance = 0.0;  // m
  std::int64_t infeasible_steps = 0;  // aircraft-steps whose unsafe arcs covered the circle
  std::vector<AircraftPair> lost_pairs;  // pairs (i < j) ever closer than radius - tolerance, sorted
  double longest_blocking = 0.0;      // s, the longest spell of any aircraft
  std::vector<AircraftSummary> aircraft;
  std::vector<std::string> warnings;
};

Summary start_summary(const Scenario& s);

// Whose spell the summary's longest blocking spell is: of the aircraft whose longest spell
// is the longest, the one whose spell began first, then the lowest id; -1 if nobody
// blocked. From the per-aircraft records, so a run stepped in another order than the
// file's names the same aircraft.
int longest_spell_aircraft(const Summary& s);

// Add one step: what it decided from the state at its start.
void accumulate(const Scenario& s, const StepOutput& step, Summary& out);

// Arrival times and the final closest approach, from the state at the end.
void finish_summary(const State& st, Summary& out);

// The fraction of its filter-only flight time (s) that an aircraft saves with
// opinions: (filter_only - with_opinion) / filter_only; NaN if either is NaN (it did
// not arrive) or filter_only <= 0.
double flight_time_saving(double filter_only, double with_opinion);

}  // namespace sidestep
