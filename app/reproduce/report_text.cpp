// REPORT.md: the header, what we chose, the sections, and how we differ from the paper.
#include "report_text.h"

#include <algorithm>
#include <cmath>

#include "claims.h"
#include "core/sweep.h"
#include "paper.h"
#include "report_format.h"
#include "report_sections.h"

namespace sidestep::app::repro {

namespace {

void write_header(std::ostringstream& md, const ReproductionResults& r) {
  md << "# Reproduction of \"Integrating Opinion Dynamics into Safety Control for Decentralized Airplane "
        "Encounter Resolution\"\n\n"
     << "Written by `sidestep reproduce" << (r.quick ? " --quick" : "") << "` in " << seconds(r.wall_seconds)
     << " of wall time (experiments and figures) on " << r.threads << " threads";
  if (std::isfinite(r.load_average)) md << ", with a 1-minute load average of " << fixed(r.load_average, 2) << " at the start";
  md << ". Every number below is computed by this run, except the paper's, which are quoted as such.\n\n";
}

void write_choices(std::ostringstream& md, const ReproductionResults& r) {
  const Settings& s = r.settings;
  const bool papers_gains = s.speed == paper::kSpeed && s.damping == paper::kDamping &&
                            s.self_weight == paper::kSelfWeight && s.other_weight == paper::kOtherWeight &&
                            s.k1 == paper::kK1 && s.k2 == paper::kK2 && s.noise_std == paper::kNoiseStd &&
                            !s.noise_per_sqrt_time;
  md << "## What the paper does not give, and what we chose\n\n"
     << "The paper fixes v = " << general(paper::kSpeed) << ", d = " << general(paper::kDamping)
     << ", alpha (our a) = " << general(paper::kSelfWeight) << ", gamma = " << general(paper::kOtherWeight)
     << ", k1 = " << general(paper::kK1) << ", k2 = " << general(paper::kK2) << " and heading noise N(0, "
     << general(paper::kNoiseStd) << "). It gives no safety radius r, no CBF gain alpha, no kz of E10, no time "
        "step, no coordinates for its scenarios and no target regions for the random encounters. "
     << "Our scenario files use v = " << general(s.speed) << " m/s, d = " << general(s.damping) << " /s, a = "
     << general(s.self_weight) << ", gamma = " << general(s.other_weight) << ", k1 = " << general(s.k1)
     << " rad/s^2, k2 = " << general(s.k2) << " rad/s and noise " << general(s.noise_std)
     << (s.noise_per_sqrt_time ? " rad/sqrt(s)" : " rad per step") << " ("
     << (papers_gains ? "the paper's values" : "not all the paper's values") << "), and chose r = "
     << general(s.radius) << " m, CBF alpha = " << general(s.cbf_alpha) << " /s, kz = " << general(s.kz)
     << ", dt = " << general(s.dt) << " s and a " << general(s.estimate_tau) << " s low-pass on the estimate E11 ("
     << "the values of scenarios/blocking.toml, ";
  if (s.differences.empty()) {
    md << "the same in every scenario used";
  } else {
    md << "shared by every scenario used except that ";
    for (std::size_t i = 0; i < s.differences.size(); ++i) md << (i ? "; " : "") << s.differences[i];
  }
  md << "); the scenarios are designed to show each figure's behaviour (their coordinates are in the files). "
        "Percentages of flight time saved depend directly on how long the filter-only run blocks, which depends "
        "on these unknowns, so they can only match the paper in kind, not digit for digit. A run counts as "
        "blocked when an aircraft spends at least "
     << general(kBlockedAfter) << " s in blocking mode (Def. 1: desired heading unsafe and |bearing rate| < "
     << general(s.blocking_rate_eps) << " rad/s).\n\n";
}

// The closest approaches over the experiments, filter only and with opinions (m), and
// where separation was lost.
struct Closest {
  double filter = kInf, opinion = kInf;
  std::vector<std::string> lost;  // "3 symmetric flights", ...
};

Closest closest(const ReproductionResults& r) {
  Closest c;
  auto both = [&](double f, double o) { c.filter = std::min(c.filter, f), c.opinion = std::min(c.opinion, o); };
  auto count = [&](std::int64_t n, const std::string& what) {
    if (n > 0) c.lost.push_back(std::to_string(n) + " " + what);
  };
  both(r.symmetric.min_separation_filter, r.symmetric.min_separation_opinion);
  count(r.symmetric.flights_lost_separation, "symmetric-crossing flights");
  const double limit = r.settings.radius - r.settings.separation_tolerance;
  both(r.blocking.min_separation_filter, r.blocking.min_separation_opinion);
  count((r.blocking.min_separation_filter < limit) + (r.blocking.min_separation_opinion < limit), "blocking flights");
  c.opinion = std::min(c.opinion, r.biased.min_separation_biased);
  count(r.biased.min_separation_biased < limit, "biased flight");
  both(r.eight.min_separation_filter, r.eight.min_separation_opinion);
  count((r.eight.violation_steps_filter > 0) + (r.eight.violation_steps_opinion > 0), "eight-aircraft flights");
  std::int64_t runs = 0;
  for (const SweepRow& row : r.sweeps.paper)
    both(row.summary.min_separation_filter_only, row.summary.min_separation_with_opinion), runs += row.summary.safety_violations;
  const SweepSummary& wide = r.sweeps.wide.summary;
  both(wide.min_separation_filter_only, wide.min_separation_with_opinion);
  count(runs + wide.safety_violations, "sweep runs");
  return c;
}

void write_differences(std::ostringstream& md, const ReproductionResults& r) {
  const BlockingResult& b = r.blocking;
  const BlockingAircraft &a1 = b.aircraft[0], &a2 = b.aircraft[1];
  const SweepsResult& sw = r.sweeps;
  const SweepSummary& first = sw.paper.front().summary;
  const SymmetricResult& sym = r.symmetric;
  const TargetMapResult& map = r.target_map;
  const bool blocking_matches = similar_saving(a1.saving, paper::kBlockingSavingA1) &&
                                similar_saving(a2.saving, paper::kBlockingSavingA2);
  md << "\n## Differences from the paper, and why\n\n"
     << "- **Blocking encounter**: our savings (" << a1.name << " " << percent(a1.saving) << ", " << a2.name << " "
     << percent(a2.saving) << ") "
     << (blocking_matches ? "match" : "differ from") << " the paper's " << percent(paper::kBlockingSavingA1) << " / "
     << percent(paper::kBlockingSavingA2) << " (rule: " << (blocking_matches ? "both" : "not both") << " within "
     << general(kSimilarSavingPoints) << " percentage point). The paper's coordinates are not given, so the geometry is ours, chosen so that "
        "the filter alone blocks (here for "
     << seconds(b.longest_blocking_filter) << "), the behaviour of the paper's Fig. 3.\n";

  md << "- **Random encounters**: our mean saving, " << percent(first.mean_saving) << " (" << sw.paper.front().name
     << "), is " << (first.mean_saving < paper::kSweepMeanSaving ? "below" : "not below") << " the paper's "
     << percent(paper::kSweepMeanSaving) << ", and depends on where the target boxes are: the wider boxes of "
        "`sweep-wide.toml` give "
     << percent(sw.wide.summary.mean_saving) << ". On the map of " << map.moved << "'s target in section 7 (the "
     << "other target fixed) the best cell saves " << percent(map.best_saving.value) << " (mean of both aircraft)";
  if (map.cells_reaching_paper == 0)
    md << " and no cell reaches " << percent(paper::kSweepMeanSaving) << ", so no box on that map can average it";
  else
    md << " and " << map.cells_reaching_paper << " of " << map.valid_cells << " cells reach "
       << percent(paper::kSweepMeanSaving) << ", so only a box among them could average it";
  md << ". An explanation we have not tested: the paper's geometry blocks for longer relative to the flight "
        "time.\n";

  md << "- **\"No airplane entered blocking mode\"**: ";
  std::int64_t blocked = sw.wide.summary.blocked_runs_with_opinion;
  for (const SweepRow& row : sw.paper) blocked += row.summary.blocked_runs_with_opinion;
  md << (blocked == 0 ? "with opinions no sweep run blocks for " + general(kBlockedAfter) + " s or more"
                      : "with opinions " + std::to_string(blocked) + " sweep runs block for " +
                            general(kBlockedAfter) + " s or more")
     << ", but shorter spells occur (column \"longest blocking with opinions\"). The longest, "
     << seconds(sw.longest_blocking) << " (" << sw.longest_sweep << ", run " << sw.longest_run
     << "), flown again step by step: "
     << transient_sentence(sw.longest_transient, sw.names[0], sw.names[1], r.settings.dt)
     << ". In the exactly symmetric crossing (section 1) the longest spell is " << seconds(sym.longest_opinion_blocking)
     << " (seed " << sym.longest_seed << "), " << blocked_rule_clause(sym.longest_opinion_blocking)
     << (sym.longest_opinion_blocking > sw.longest_blocking ? ": the symmetric crossing is the harder case"
                                                            : ": no longer than in the sweeps")
     << ". The paper does not say how it judged the mode.\n";

  md << "- **Which way the symmetric pair swaps**: the paper says the noise decides at random. Ours: "
     << split_sentence(sym.anticlockwise, sym.seeds);
  if (splits_unevenly(sym.anticlockwise, sym.seeds))
    md << ". Something deterministic favours one sense; we have not traced it (candidates: the filter's "
          "explicit tie rule, bearing + Delta when the desired heading is exactly on the arc's axis, or an "
          "ordering asymmetry)";
  md << ".\n";

  md << "- **Opinion signs**: in " << sym.unequal_opinion_runs << " of " << sym.seeds
     << " symmetric runs with opinions one aircraft's integral of |z| dt is less than "
     << general(100 * kUnequalOpinionRatio) << " % of the other's"
     << (2 * sym.unequal_opinion_runs > sym.seeds ? ": in most runs the aircraft do not settle on opinions of equal "
                                                    "size"
                                                  : "")
     << "; so we judge the swap by its geometry (the turning sense of the line between the two), not by the "
        "signs of z.\n";

  const Closest c = closest(r);
  const double tolerance = r.settings.separation_tolerance, radius = r.settings.radius;
  md << "- **Safety**: a pair counts as too close only below radius - " << general(tolerance)
     << " m. With the filter alone the closest approach over these experiments is " << metres(c.filter) << ", "
     << fixed(1000 * (radius - c.filter), 1) << " mm " << (c.filter < radius ? "under" : "over") << " r = "
     << general(radius) << " m (heading noise acts after the filter, and time is discrete), "
     << (c.filter >= radius - tolerance ? "within" : "beyond") << " that tolerance; with opinions it is "
     << metres(c.opinion) << ". ";
  if (c.lost.empty()) {
    md << "No flight of any experiment loses separation.\n";
  } else {
    md << "Separation is lost in";
    for (std::size_t i = 0; i < c.lost.size(); ++i) md << (i ? ", " : " ") << c.lost[i];
    md << ".\n";
  }
}

}  // namespace

std::string report_text(const ReproductionResults& r) {
  std::ostringstream md;
  write_header(md, r);
  write_choices(md, r);
  write_symmetric(md, r);
  write_blocking(md, r);
  write_biased(md, r);
  write_eight(md, r);
  write_sweeps(md, r);
  write_bifurcation(md, r);
  write_maps(md, r);
  write_differences(md, r);
  return md.str();
}

}  // namespace sidestep::app::repro
