// Sections 5-7 of the report: random encounters, the bifurcation and the maps.
#include <cmath>

#include "claims.h"
#include "core/sweep.h"
#include "figure_files.h"
#include "paper.h"
#include "report_format.h"
#include "report_sections.h"

namespace sidestep::app::repro {

namespace {

std::string range(const UniformRange& r) { return general(r.low) + ".." + general(r.high) + " m"; }

// "A1's target uniform in x -14..-6 m, y 6..14 m": what each run draws.
std::string draws_text(const SweepsResult& s) {
  std::string out;
  for (const AircraftDraw& d : s.draws) {
    const std::string who = d.id < static_cast<int>(s.names.size()) ? s.names[d.id] : "aircraft " + std::to_string(d.id);
    auto part = [&](const char* what, const std::optional<UniformRange>& x, const std::optional<UniformRange>& y) {
      if (!x && !y) return;
      out += (out.empty() ? "" : ", ") + who + "'s " + what + " uniform in";
      if (x) out += " x " + range(*x);
      if (y) out += std::string(x ? "," : "") + " y " + range(*y);
    };
    part("start", d.start_x, d.start_y);
    part("target", d.target_x, d.target_y);
  }
  return out;
}

std::string sweep_row(const SweepRow& row) {
  const SweepSummary& s = row.summary;
  return "| " + row.name + " | " + std::to_string(s.runs) + " | " + percent(s.mean_saving) + " | " +
         percent(s.median_saving) + " | " + std::to_string(s.blocked_runs_filter_only) + " | " +
         std::to_string(s.blocked_runs_with_opinion) + " | " + seconds(s.max_blocking_with_opinion) + " | " +
         std::to_string(s.safety_violations) + " | " + metres(s.min_separation) + " |\n";
}

std::string compared(double ours, double reference) {
  return similar_saving(ours, reference) ? "similar to (within " + general(kSimilarSavingPoints) + " percentage point of)"
         : ours < reference              ? "below"
                                         : "above";
}

}  // namespace

void write_sweeps(std::ostringstream& md, const ReproductionResults& r) {
  const SweepsResult& s = r.sweeps;
  const SweepSummary& first = s.paper.front().summary;
  md << "\n## 5. Random encounters (paper Sec. V: " << paper::kSweepRuns << " encounters)\n\n"
     << "Paper: starts fixed, targets drawn in regions prone to blocking; opinions save on average "
     << percent(paper::kSweepMeanSaving)
     << " of each aircraft's flight time, no aircraft enters blocking mode, no safety constraint is violated.\n\n"
     << "Ours: `scenarios/sweep-paper.toml` (starts";
  for (std::size_t i = 0; i < s.names.size(); ++i)
    md << (i ? ", " : " ") << s.names[i] << " " << point(s.starts[i][0], s.starts[i][1]);
  md << "; " << draws_text(s) << "), each run flown filter-only and with opinions on the same noise seed. The "
     << s.runs << "-run sweep (" << 2 * s.runs << " simulations) took " << seconds(s.first_sweep_seconds) << " on "
     << s.threads << " threads.\n\n"
     << "| sweep | runs | mean saving | median saving | blocked filter-only | blocked with opinions | longest "
        "blocking with opinions | runs with separation lost | closest approach |\n"
        "|---|---|---|---|---|---|---|---|---|\n"
     << "| paper | " << paper::kSweepRuns << " | " << percent(paper::kSweepMeanSaving)
     << " | - | (\"prone to blocking\") | 0 | - | 0 | - |\n";
  std::int64_t blocked = 0, lost = 0, runs = 0;
  for (const SweepRow& row : s.paper) {
    md << sweep_row(row);
    blocked += row.summary.blocked_runs_with_opinion, lost += row.summary.safety_violations, runs += row.summary.runs;
  }
  md << sweep_row(s.wide) << "\n";
  blocked += s.wide.summary.blocked_runs_with_opinion, lost += s.wide.summary.safety_violations, runs += s.wide.summary.runs;
  md << "Mean saving over the runs that block with the filter alone: "
     << percent(first.mean_saving_blocked_runs) << " (" << s.paper.front().name << "), "
     << percent(s.wide.summary.mean_saving_blocked_runs) << " (" << s.wide.name << "). Over all " << runs
     << " runs, " << blocked << " block with opinions and " << lost << " lose separation; the longest blocking "
     << "with opinions is " << seconds(s.longest_blocking) << " (" << s.longest_sweep << ", run " << s.longest_run
     << "). The mean saving of " << s.paper.front().name << ", " << percent(first.mean_saving) << ", is "
     << compared(first.mean_saving, paper::kSweepMeanSaving) << " the paper's " << percent(paper::kSweepMeanSaving)
     << ".\n";
  figure(md, figure_files::kSweepSavings,
         "Distribution of the flight time saved per aircraft in the " + s.paper.front().name + " runs.");
}

void write_bifurcation(std::ostringstream& md, const ReproductionResults& r) {
  const BifurcationResult& b = r.bifurcation;
  const double ratio = b.blocking_attention / b.critical_model;
  md << "\n## 6. Bifurcation of the opinion dynamics (paper Fig. 4)\n\n"
     << "Paper: for d = a = gamma = 1 and no bias, z = 0 is stable below u* = "
     << general(paper::kCriticalAttentionUnitGains)
     << " and a supercritical pitchfork gives two stable agreeing branches above it.\n\n"
     << "Ours, found numerically (Newton from a " << b.seeds_per_axis << " x " << b.seeds_per_axis
     << " grid of seeds at each of " << b.u_values << " values of u from 0 to " << general(b.u_high)
     << " /s, stability from the Jacobian's eigenvalues, u* by bisection on the largest eigenvalue at z = 0): "
        "u* = " << fixed(b.critical_unit, 6) << " /s (first nonzero equilibrium on the grid at u = "
     << fixed(b.first_branch_u, 3) << " /s), "
     << (agrees_with_closed_form(b.critical_unit, paper::kCriticalAttentionUnitGains) ? "the paper's value"
                                                                                       : "not the paper's value")
     << " to a relative " << general(kClosedFormTolerance) << ". With the simulation's gains (d = "
     << general(b.model.damping) << ", a = " << general(b.model.self_weight) << ", gamma = "
     << general(b.model.other_weight) << ") u* = " << fixed(b.critical_model, 4) << " /s; the closed form d / (a + "
     << "|gamma|) = " << fixed(b.critical_model_closed_form, 4) << " /s "
     << (agrees_with_closed_form(b.critical_model, b.critical_model_closed_form) ? "agrees" : "does not agree")
     << " to a relative " << general(kClosedFormTolerance) << ". Blocking gives u = k1 / k2 = "
     << general(b.blocking_attention) << " /s, " << fixed(ratio, 1) << " times u*"
     << (far_above(b.blocking_attention, b.critical_model)
             ? ", far above it (at least " + general(kFarAboveFactor) + " times), as the paper argues"
             : ", less than " + general(kFarAboveFactor) + " times it")
     << ". With gamma = " << general(b.dissensus_gamma) << " the stable nonzero equilibria at u = 2 u* "
     << (b.dissensus ? "have opposite signs (dissensus)" : "do not all have opposite signs") << ".\n";
  figure(md, figure_files::kBifurcation,
         "Equilibria of E8 against the shared attention u (d = " + general(b.unit.damping) + ", a = " +
             general(b.unit.self_weight) + ", gamma = " + general(b.unit.other_weight) +
             "): solid stable, dashed unstable.");
}

void write_maps(std::ostringstream& md, const ReproductionResults& r) {
  const TargetMapResult& m = r.target_map;
  const std::string& who = m.moved;
  md << "\n## 7. Beyond the paper: where blocking happens and where opinions help\n\n"
     << who << "'s target moved over a grid of " << m.x.count << " x " << m.y.count << " cells (x " << general(m.x.from)
     << " to " << general(m.x.to) << " m, y " << general(m.y.from) << " to " << general(m.y.to)
     << " m; all else as in `scenarios/blocking.toml`; `sidestep map`). With the filter alone " << m.blocking_cells
     << " of " << m.cells << " cells block (at least " << general(kBlockedAfter) << " s), the longest for "
     << seconds(m.longest_blocking.value) << " (" << who << "'s target at "
     << point(m.longest_blocking.x, m.longest_blocking.y) << "). Opinions save on average "
     << percent(m.saving_in_blocking_cells) << " in the cells that block and " << percent(m.saving_in_other_cells)
     << " in the others"
     << (m.saving_in_blocking_cells > m.saving_in_other_cells ? ": the saving follows the blocking region"
                                                              : ": the saving does not follow the blocking region")
     << ".\n";
  figure(md, figure_files::kMapBlocking,
         "Filter only: the longest blocking of either aircraft, against " + who + "'s target.");
  figure(md, figure_files::kMapSaving,
         "Flight time saved by opinions (mean of the aircraft), against " + who +
             "'s target: red saves time, blue costs time, white neither (each colour on its own scale).");
  figure(md, figure_files::kMapOpinionBlocking,
         "With opinions: the longest blocking, against " + who + "'s target (at most " +
             seconds(m.longest_opinion_blocking.value) + ", " + blocked_rule_clause(m.longest_opinion_blocking.value) +
             ").");
  md << "\nMeasured on this grid: the largest mean saving is " << percent(m.best_saving.value) << " (" << who
     << "'s target at " << point(m.best_saving.x, m.best_saving.y) << "); " << m.cells_reaching_paper << " of "
     << m.valid_cells << " cells with a saving reach the paper's " << percent(paper::kSweepMeanSaving)
     << "; opinions cost more than " << percent(-m.loss_threshold) << " of flight time in " << m.losing_cells
     << " of them (worst " << percent(m.worst_saving.value) << ", " << who << "'s target at "
     << point(m.worst_saving.x, m.worst_saving.y) << ", " << metres(m.worst_from_start) << " from its start), "
     << m.losing_blocking_cells << " of which block with the filter alone.\n";

  const GainsMapResult& g = r.gains;
  const BlockingResult& b = r.blocking;
  const double file_saving = 0.5 * (b.aircraft[0].saving + b.aircraft[1].saving);
  md << "\nThe gains in the blocking encounter: gamma (opinion.other_weight) from " << general(g.gamma.from)
     << " to " << general(g.gamma.to) << " against k1 from " << general(g.k1.from) << " to " << general(g.k1.to)
     << " rad/s^2 (" << g.gamma.count << " x " << g.k1.count << " cells). The file's k1 = " << general(b.scenario.opinion.k1)
     << " lies above this range: there (section 2) the mean saving of the two aircraft is " << percent(file_saving);
  if (std::isfinite(g.top_row_saving))
    md << ", and the top row (k1 = " << general(g.top_k1) << ") at the file's gamma = " << general(g.model_gamma)
       << " saves " << percent(g.top_row_saving) << ", " << compared(g.top_row_saving, file_saving) << " it";
  md << ". With gamma < 0 an aircraft never arrives within " << general(g.duration) << " s in "
     << g.negative_unarrived << " of " << g.negative_cells << " cells (grey: no saving defined), and the longest "
     << "blocking with opinions there is " << seconds(g.negative_longest_blocking)
     << (r.bifurcation.dissensus ? "; section 6 finds the stable opinions disagreeing for gamma = " +
                                       general(r.bifurcation.dissensus_gamma) + " (dissensus)"
                                 : "")
     << ".";
  if (g.zero_cells > 0) {
    md << " With gamma = 0 the largest |saving| in the column's " << g.zero_cells << " cells is "
       << percent(g.zero_largest_saving);
    if (g.zero_largest_saving == 0.0)
      md << ": every flight is the filter-only one, since without the coupling to the estimate of the other's "
            "opinion (which carries the heading noise) and without a bias z = 0 is an exact equilibrium of E8";
    md << ". A bias of " << general(g.bias_probe) << " on " << r.blocking.aircraft[0].name
       << " with gamma = 0 saves " << percent(g.bias_probe_saving) << " on average, "
       << compared(g.bias_probe_saving, file_saving) << " the " << percent(file_saving)
       << " at the file's gains (`sidestep run scenarios/blocking.toml --compare --set opinion.other_weight=0 --set "
          "aircraft.0.bias=" << general(g.bias_probe) << "`).";
  }
  md << " At the lowest k1 = " << general(g.low_k1) << " (u = k1 / k2 = " << general(g.low_attention) << " /s, "
     << (g.low_attention < r.bifurcation.critical_model ? "below" : "not below") << " u* = "
     << fixed(r.bifurcation.critical_model, 4) << " /s) the longest blocking with opinions for gamma > 0 is "
     << seconds(g.low_row_blocking_min) << " to " << seconds(g.low_row_blocking_max) << ", against at most "
     << seconds(g.other_rows_blocking_max) << " for larger k1.\n";
  figure(md, figure_files::kGainsSaving,
         "Flight time saved by opinions against gamma and k1 (grey: an aircraft never arrived; red saves time, "
         "blue costs time, each colour on its own scale).");
  figure(md, figure_files::kGainsOpinionBlocking,
         "Longest blocking with opinions against gamma and k1 (at most " +
             seconds(g.longest_opinion_blocking.value) + ", at gamma = " + general(g.longest_opinion_blocking.x) +
             ", k1 = " + general(g.longest_opinion_blocking.y) + "; a run stops at " + general(g.duration) + " s).");
}

}  // namespace sidestep::app::repro
