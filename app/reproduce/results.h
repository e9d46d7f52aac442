#pragma once
// What each experiment of `sidestep reproduce` measured: plain data, no text. The
// experiments (experiments.h) fill these; the report's text (report_text.h) and
// figures (report_figures.h) only read them. Savings are fractions of the
// filter-only flight time (0.2 = 20 %); NaN means "not measured" (e.g. no arrival).
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "../map_run.h"
#include "../trace_charts.h"
#include "core/bifurcation.h"
#include "core/sweep.h"

namespace sidestep::app::repro {

inline constexpr double kNotMeasured = NAN;

// The model settings the experiments ran with, as the scenario files give them.
struct Settings {
  double speed = 0, radius = 0, cbf_alpha = 0, kz = 0, dt = 0, estimate_tau = 0;  // m/s, m, 1/s, -, s, s
  double noise_std = 0, blocking_rate_eps = 0, separation_tolerance = 0;          // rad, rad/s, m
  double goal_tolerance = 0;                                                      // m
  double damping = 0, self_weight = 0, other_weight = 0, k1 = 0, k2 = 0;          // 1/s, -, -, rad/s^2, rad/s
  bool noise_per_sqrt_time = false;
  std::vector<std::string> differences;  // "eight.toml sets model.sensing_radius = 6.35 (...)"
};

// How the first pair of a run formed its opinions once the filter first found a
// desired heading unsafe (from a trace of every step).
struct OpinionTransient {
  bool formed = false;                                          // some z became nonzero
  std::array<double, 2> blocking_from{kNotMeasured, kNotMeasured};  // s, first step in blocking mode
  std::array<double, 2> attention{kNotMeasured, kNotMeasured};      // 1/s, at that step
  std::array<double, 2> first_opinion{0.0, 0.0};                // the first nonzero z of each
  double opinion_from = kNotMeasured;  // s, the first nonzero z of either
  double disagreement = 0.0;           // s, from opinion_from until z1 z2 >= 0 for good
  int sign_changes = 0;                // of z1 and z2 together, within that time
};

// One symmetric-crossing seed kept for the figures.
struct SymmetricRun {
  int seed = 0;
  bool anticlockwise = false;
  Trace filter_only, with_opinion;  // every 5th step
  Trace with_opinion_every_step;    // for the flip-flop inset
  OpinionTransient transient;
};

struct SymmetricResult {
  int seeds = 0;                      // noise seeds 1..seeds, each flown both ways
  double duration = 0, radius = 0;    // s, m
  int blocked_filter = 0, blocked_opinion = 0;   // runs, kBlockedAfter rule
  double longest_opinion_blocking = 0;  // s
  int longest_seed = 0;
  int anticlockwise = 0;              // the rest swap clockwise
  int never_arrived_filter = 0;       // filter-only runs with an aircraft still flying at the end
  double mean_saving = kNotMeasured;  // per aircraft, over runs where both modes arrived
  int saving_runs = 0;
  int flights_lost_separation = 0;    // of 2 * seeds flights
  double min_separation_filter = 0, min_separation_opinion = 0;  // m
  int unequal_opinion_runs = 0;       // see claims.h: opinions_unequal
  Scenario scenario;
  std::vector<SymmetricRun> shown;    // the first seed of each sense, anticlockwise first
};

struct BlockingAircraft {
  std::string name;
  double flight_filter = 0, flight_opinion = 0, saving = 0;  // s, s, fraction
  double path_ratio = 0;           // with opinions: path length / straight distance
  double peak_opinion = 0;         // largest-magnitude z with opinions (its sign: the side)
  double peak_attention = 0;       // 1/s, the largest attention with opinions
  double seeds_mean_saving = 0, seeds_lowest_saving = 0, seeds_highest_saving = 0;
};

struct BlockingResult {
  unsigned long long seed = 0;
  std::vector<BlockingAircraft> aircraft;
  double longest_blocking_filter = 0, longest_blocking_opinion = 0;  // s
  double min_separation_filter = 0, min_separation_opinion = 0;      // m
  int noise_seeds = 0;            // seeds 1..noise_seeds, for the spread of the savings
  int blocked_opinion_runs = 0;   // of those
  Scenario scenario;
  Trace filter_only, with_opinion;
};

struct BiasedResult {
  double bias = 0;                         // b of the first aircraft
  std::array<std::string, 2> names;
  std::array<double, 2> peak_unbiased{}, peak_biased{};      // largest-magnitude z
  std::array<double, 2> flight_unbiased{}, flight_biased{};  // s, with opinions
  std::array<double, 2> opinion_from_biased{kNotMeasured, kNotMeasured};  // s, first nonzero z
  double longest_blocking_unbiased = 0, longest_blocking_biased = 0;    // s
  double min_separation_unbiased = 0, min_separation_biased = 0;        // m
  Scenario scenario;
  Trace filter_only, with_opinion;
};

struct EightResult {
  int aircraft = 0;
  int arrived_filter = 0, arrived_opinion = 0;
  double longest_blocking_filter = 0, longest_blocking_opinion = 0;  // s
  double min_separation_filter = 0, min_separation_opinion = 0;      // m
  std::int64_t violation_steps_filter = 0, violation_steps_opinion = 0;
  double end_filter = 0, end_opinion = 0;  // s, when the run stopped (all arrived or the limit)
  bool all_arrived_filter = false, all_arrived_opinion = false;
  Scenario scenario;
  Trace with_opinion;
};

struct SweepRow {
  std::string name;  // "sweep-paper, seed 2"
  SweepSummary summary;
};

struct SweepsResult {
  std::int64_t runs = 0;           // per sweep
  double first_sweep_seconds = 0;  // s, wall time of the first sweep
  int threads = 0;
  std::vector<std::string> names;  // aircraft names of the spec
  std::vector<Vec2> starts;        // m, the spec's starts
  std::vector<AircraftDraw> draws; // what each run draws
  std::vector<SweepRow> paper;     // sweep-paper.toml at sweep seeds 1, 2, ...
  SweepRow wide;                   // sweep-wide.toml, seed 1
  // The longest blocking with opinions over all those runs, flown again step by step.
  std::string longest_sweep;
  std::int64_t longest_run = 0;
  double longest_blocking = 0;     // s
  OpinionTransient longest_transient;
  std::vector<double> first_sweep_savings;  // per aircraft-run, sorted (for the figure)
};

struct BifurcationResult {
  OpinionParams unit;                // d = a = gamma = 1
  double u_high = 0;                 // 1/s, the diagram spans 0..u_high
  int u_values = 0;                  // values of u on the grid
  int seeds_per_axis = 0;            // Newton seeds: a seeds_per_axis^2 grid
  double critical_unit = 0, first_branch_u = 0;     // 1/s
  OpinionParams model;               // the scenarios' gains
  double critical_model = 0, critical_model_closed_form = 0;  // 1/s
  double blocking_attention = 0;     // 1/s, k1 / k2: u when the bearing rate is zero
  double dissensus_gamma = 0;        // a negative gamma tried
  bool dissensus = false;            // its stable nonzero equilibria have opposite signs
  BifurcationDiagram diagram;        // of `unit`
};

// One cell of a map: where it is and its value.
struct Cell {
  double x = kNotMeasured, y = kNotMeasured, value = kNotMeasured;
};

struct TargetMapResult {
  std::string moved;            // the aircraft whose target moves (its name)
  Vec2 moved_start{};           // m
  GridAxis x, y;
  int cells = 0, valid_cells = 0;
  int blocking_cells = 0;       // filter only, kBlockedAfter rule
  Cell longest_blocking;        // s, filter only
  double saving_in_blocking_cells = kNotMeasured, saving_in_other_cells = kNotMeasured;  // means
  Cell best_saving, worst_saving;
  int cells_reaching_paper = 0;  // saving >= the paper's sweep mean
  double loss_threshold = 0;     // a cell "costs time" below this saving (negative fraction)
  int losing_cells = 0, losing_blocking_cells = 0;
  double worst_from_start = 0;   // m, from the worst cell's target to the moved aircraft's start
  Cell longest_opinion_blocking; // s
  MapResult map;
};

struct GainsMapResult {
  GridAxis gamma, k1;
  double k2 = 0, duration = 0;   // rad/s, s
  int negative_cells = 0, negative_unarrived = 0;   // gamma < 0; cells where someone never arrived
  double negative_longest_blocking = 0;             // s
  int zero_cells = 0;
  double zero_largest_saving = 0;                   // largest |saving| in the gamma = 0 column
  double bias_probe = 0;                            // b of the first aircraft, with gamma = 0
  double bias_probe_saving = kNotMeasured;          // its mean saving
  double model_gamma = 0, top_k1 = 0;               // the cell of the top row at the file's gamma
  double top_row_saving = kNotMeasured;
  double low_k1 = 0, low_attention = 0;             // rad/s^2, k1 / k2 in 1/s (lowest row)
  double low_row_blocking_min = 0, low_row_blocking_max = 0;  // s, gamma > 0
  double other_rows_blocking_max = 0;               // s, gamma > 0 and k1 above the lowest row
  Cell longest_opinion_blocking;                    // s
  MapResult map;
};

struct ReproductionResults {
  bool quick = false;
  int threads = 0;
  Settings settings;
  SymmetricResult symmetric;
  BlockingResult blocking;
  BiasedResult biased;
  EightResult eight;
  SweepsResult sweeps;
  BifurcationResult bifurcation;
  TargetMapResult target_map;
  GainsMapResult gains;
  double wall_seconds = 0;          // s, experiments and figures, measured by this run
  double load_average = kNotMeasured;  // 1-minute load average when the run started
};

}  // namespace sidestep::app::repro
