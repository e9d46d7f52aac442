// Beyond the paper: maps over the second aircraft's target and over the gains.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "claims.h"
#include "experiments.h"
#include "paper.h"

namespace sidestep::app::repro {

namespace {

std::string axis(const std::string& key, double from, double to, int count) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s=%.17g:%.17g:%d", key.c_str(), from, to, count);
  return buf;
}

Cell cell(const MapResult& m, std::size_t k, double value) {
  return {m.x.value(static_cast<int>(k % m.x.count)), m.y.value(static_cast<int>(k / m.x.count)), value};
}

// Mean of the finite values; NaN if none.
double mean_of(const std::vector<double>& v) {
  double sum = 0;
  int n = 0;
  for (double x : v)
    if (std::isfinite(x)) sum += x, ++n;
  return n ? sum / n : kNotMeasured;
}

std::vector<double> savings(const MapResult& m) {  // fractions (metric_values gives %)
  std::vector<double> v = metric_values(m, "saving");
  for (double& x : v) x /= 100.0;
  return v;
}

}  // namespace

TargetMapResult target_map_experiment(const Inputs& in) {
  TargetMapResult r;
  const int n = in.quick ? 8 : 21;
  const std::string file = (in.scenarios / "blocking.toml").string();
  r.map = compute_map(file, grid_axis(axis("aircraft.1.target_x", -4, 24, n)),
                      grid_axis(axis("aircraft.1.target_y", -10, 18, n)), {}, in.threads);
  const MapResult& m = r.map;
  r.x = m.x, r.y = m.y;
  r.moved = m.base.aircraft[1].name, r.moved_start = m.base.aircraft[1].start;
  r.loss_threshold = -0.01;
  const std::vector<double> sv = savings(m), bv = metric_values(m, "blocking"),
                            ov = metric_values(m, "opinion_blocking");
  std::vector<double> in_blocking, elsewhere;
  r.cells = static_cast<int>(sv.size());
  r.best_saving.value = -kInf, r.worst_saving.value = kInf;
  r.longest_blocking.value = r.longest_opinion_blocking.value = -kInf;
  for (std::size_t k = 0; k < sv.size(); ++k) {
    if (std::isfinite(bv[k]) && bv[k] > r.longest_blocking.value) r.longest_blocking = cell(m, k, bv[k]);
    if (std::isfinite(ov[k]) && ov[k] > r.longest_opinion_blocking.value)
      r.longest_opinion_blocking = cell(m, k, ov[k]);
    const bool blocks = std::isfinite(bv[k]) && counts_as_blocked(bv[k]);
    r.blocking_cells += blocks;
    if (!std::isfinite(sv[k])) continue;
    ++r.valid_cells;
    (blocks ? in_blocking : elsewhere).push_back(sv[k]);
    if (sv[k] > r.best_saving.value) r.best_saving = cell(m, k, sv[k]);
    if (sv[k] < r.worst_saving.value) r.worst_saving = cell(m, k, sv[k]);
    r.cells_reaching_paper += sv[k] >= paper::kSweepMeanSaving;
    if (sv[k] < r.loss_threshold) ++r.losing_cells, r.losing_blocking_cells += blocks;
  }
  r.saving_in_blocking_cells = mean_of(in_blocking), r.saving_in_other_cells = mean_of(elsewhere);
  r.worst_from_start = std::hypot(r.worst_saving.x - r.moved_start[0], r.worst_saving.y - r.moved_start[1]);
  return r;
}

GainsMapResult gains_map_experiment(const Inputs& in) {
  GainsMapResult r;
  const int g = in.quick ? 7 : 13, gk = in.quick ? 5 : 14;
  const Scenario base = load_scenario(in, "blocking.toml");
  r.map = compute_map((in.scenarios / "blocking.toml").string(), grid_axis(axis("opinion.other_weight", -4, 8, g)),
                      grid_axis(axis("opinion.k1", 0.01, 0.4, gk)), {}, in.threads);
  const MapResult& m = r.map;
  r.gamma = m.x, r.k1 = m.y;
  r.k2 = base.opinion.k2, r.duration = base.sim.duration, r.model_gamma = base.opinion.other_weight;
  r.top_k1 = m.y.value(m.y.count - 1), r.low_k1 = m.y.value(0), r.low_attention = r.low_k1 / r.k2;
  const std::vector<double> sv = savings(m), ov = metric_values(m, "opinion_blocking");
  r.longest_opinion_blocking.value = -kInf;
  r.low_row_blocking_min = kInf;
  for (std::size_t k = 0; k < sv.size(); ++k) {
    const int ix = static_cast<int>(k % m.x.count), iy = static_cast<int>(k / m.x.count);
    const double gamma = m.x.value(ix);
    if (std::isfinite(ov[k]) && ov[k] > r.longest_opinion_blocking.value) r.longest_opinion_blocking = cell(m, k, ov[k]);
    bool unarrived = false;
    for (const AircraftOutcome& a : m.cells[k].aircraft) unarrived |= std::isnan(a.flight_opinion);
    if (gamma < -1e-9) {
      ++r.negative_cells, r.negative_unarrived += unarrived;
      r.negative_longest_blocking = std::max(r.negative_longest_blocking, ov[k]);
    } else if (gamma < 1e-9) {  // the grid's gamma = 0 column
      ++r.zero_cells;
      r.zero_largest_saving = std::max(r.zero_largest_saving, std::abs(sv[k]));
    } else if (iy == 0) {
      r.low_row_blocking_min = std::min(r.low_row_blocking_min, ov[k]);
      r.low_row_blocking_max = std::max(r.low_row_blocking_max, ov[k]);
    } else {
      r.other_rows_blocking_max = std::max(r.other_rows_blocking_max, ov[k]);
    }
    if (iy == m.y.count - 1 && std::abs(gamma - r.model_gamma) < 1e-9) r.top_row_saving = sv[k];
  }
  if (!std::isfinite(r.low_row_blocking_min)) r.low_row_blocking_min = kNotMeasured;
  // gamma = 0 with a small bias instead of the coupling (the map shows why it is needed).
  r.bias_probe = 0.01;
  char bias[64];
  std::snprintf(bias, sizeof bias, "aircraft.0.bias=%.17g", r.bias_probe);
  const Scenario probe = load_scenario(in, "blocking.toml", {"opinion.other_weight=0", bias});
  const Summary f = run(with_opinion(probe, false)).summary, o = run(with_opinion(probe, true)).summary;
  r.bias_probe_saving = 0.5 * (saving(f, o, 0) + saving(f, o, 1));
  return r;
}

}  // namespace sidestep::app::repro
