#pragma once
// One row of the crowd benchmark (`sidestep crowds`, docs/crowds.md): what a whole run
// of a crowd case achieved, in the CD&R field's terms, from its summary.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bridged_spells.h"
#include "metrics.h"
#include "params.h"

namespace sidestep {

// s: the longest spell the benchmark set allows (docs/crowds.md); the rows count the
// aircraft whose longest spell reaches it.
inline constexpr double kLongSpell = 1.0;

struct CrowdRow {
  std::string case_name;            // the file's stem: "ring-250"
  bool opinion = true;              // false: the filter alone
  unsigned long long seed = 1;      // the run's sim.seed
  int aircraft = 0;
  int arrived = 0;
  double makespan_ratio = 0.0;      // last arrival over the longest straight-line time; NaN if one never arrived
  double mean_flight_ratio = 0.0;   // mean of flight time over straight-line time, arrived aircraft; NaN if none
  std::int64_t loss_steps = 0;      // steps with a pair closer than radius - tolerance
  std::int64_t loss_pairs = 0;      // distinct pairs that ever were
  double closest = 0.0;             // m, closest approach of any pair
  double longest_blocking = 0.0;    // s, longest unbroken blocking spell of any aircraft
  int longest_blocking_aircraft = -1;  // whose; -1: nobody blocked
  double longest_blocking_start = 0.0; // s, when it began (NaN: nobody blocked)
  int aircraft_blocking_1s = 0;     // aircraft whose longest spell reached kLongSpell: the tail
  // With breaks bridged (crowds --merge-gap, core/bridged_spells.h); NaN and -1 without.
  double merge_gap = std::nan("");  // s, the longest break bridged (whole steps)
  double longest_blocking_bridged = std::nan("");  // s, of any aircraft
  int aircraft_blocking_1s_bridged = -1;  // aircraft whose longest bridged spell reached kLongSpell
  std::int64_t infeasible = 0;      // aircraft-steps whose unsafe arcs covered the circle
  double time = 0.0;                // s, simulated time when the run stopped
  double ns_per_aircraft_step = 0.0;  // wall time over aircraft x steps
  double wall = 0.0;                // s
  int runs_at_once = 1;             // runs sharing the machine while it flew (crowds --jobs)
};

// wall: the run's wall-clock time (s).
CrowdRow crowd_row(const std::string& case_name, const Scenario& s, const Summary& summary,
                   double wall);

// The bridged spells of the row's run (of steps of dt, s) into its bridged fields.
void add_bridged(CrowdRow& row, const BridgedSpells& spells, double dt);

// The rows as the plain-text table `sidestep crowds` prints (a header line, then one
// line per row; a seed column when the rows have more than one seed, and two columns of
// bridged spells when they were counted; a last line when runs shared the machine).
std::string crowd_table_text(const std::vector<CrowdRow>& rows);

// Each case and model over its seeds, one line each, in the order of the rows: runs that
// arrived whole, the ranges of makespan, mean flight and longest spell (and the seed of the
// longest), the most loss steps, the closest approach, and the runs with a spell of
// kLongSpell or more. Empty when the rows have one seed.
std::string crowd_seed_summary_text(const std::vector<CrowdRow>& rows);

// The rows as `sidestep crowds --json` writes them: {"rows": [{...}, ...]}, NaN as null
// (keys in docs/crowds.md).
nlohmann::json crowd_rows_json(const std::vector<CrowdRow>& rows);

}  // namespace sidestep
