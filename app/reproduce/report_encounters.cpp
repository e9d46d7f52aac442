// Sections 1-4 of the report: the paper's encounters.
#include <cmath>

#include "claims.h"
#include "core/sweep.h"
#include "figure_files.h"
#include "paper.h"
#include "report_format.h"
#include "report_sections.h"

namespace sidestep::app::repro {

namespace {

std::string side_sign(double z) { return z > 0 ? "positive" : z < 0 ? "negative" : "zero"; }

}  // namespace

std::string blocked_rule_clause(double longest_blocking_s) {
  return counts_as_blocked(longest_blocking_s)
             ? "counted as blocked by the " + general(kBlockedAfter) + " s rule"
             : "under the " + general(kBlockedAfter) + " s rule";
}

std::string split_sentence(int anticlockwise, int runs) {
  const double p = binomial_two_sided_p(anticlockwise, runs);
  return std::to_string(anticlockwise) + " anticlockwise / " + std::to_string(runs - anticlockwise) +
         " clockwise over " + std::to_string(runs) +
         " seeds; a two-sided exact binomial test against a fair coin gives p = " + p_value(p) + ", so at the " +
         general(100 * kSplitTestLevel) + " % level the split is " +
         (splits_unevenly(anticlockwise, runs) ? "uneven (the test rejects a fair coin)"
                                               : "consistent with a fair coin (the test does not reject it)");
}

std::string transient_sentence(const OpinionTransient& t, const std::string& a, const std::string& b,
                               double dt) {
  if (!t.formed) return "no opinion forms";
  std::string s;
  const bool both = std::isfinite(t.blocking_from[0]) && std::isfinite(t.blocking_from[1]);
  if (both && t.blocking_from[0] == t.blocking_from[1])
    s = "both aircraft enter blocking mode on the same step, at t = " + seconds(t.blocking_from[0]) +
        ", with attention " + fixed(t.attention[0], 1) + " and " + fixed(t.attention[1], 1) + " /s";
  else
    for (int i = 0; i < 2; ++i)
      s += std::string(i ? "; " : "") + (i ? b : a) +
           (std::isfinite(t.blocking_from[i])
                ? " enters blocking mode at t = " + seconds(t.blocking_from[i]) + " (attention " +
                      fixed(t.attention[i], 1) + " /s)"
                : " never enters blocking mode");
  const double u = std::fmax(std::isfinite(t.attention[0]) ? t.attention[0] : 0.0,
                             std::isfinite(t.attention[1]) ? t.attention[1] : 0.0);
  if (u > 0)
    s += " (the attention term alone then moves z by up to u dt = " + fixed(u * dt, 2) + " per step of " +
         general(dt) + " s)";
  s += "; their first opinions are " + signed_fixed(t.first_opinion[0], 2) + " and " +
       signed_fixed(t.first_opinion[1], 2) + " (" +
       (t.first_opinion[0] * t.first_opinion[1] < 0 ? "opposite signs" : "not of opposite signs") + ")";
  if (t.disagreement > 0)
    s += ", and their signs disagree for " + seconds(t.disagreement) + " (" + std::to_string(t.sign_changes) +
         " sign changes) before they agree";
  else
    s += ", and their signs agree from then on";
  return s;
}

void write_symmetric(std::ostringstream& md, const ReproductionResults& r) {
  const SymmetricResult& s = r.symmetric;
  md << "## 1. Symmetric crossing (paper Fig. 5)\n\n"
     << "Paper: with the filter alone the mirror-image pair blocks; with opinions the pair swaps, "
        "clockwise or anticlockwise at random as the heading noise decides.\n\n"
     << "Ours, `scenarios/symmetric.toml`, seeds 1-" << s.seeds << ":\n\n"
     << "| | result |\n|---|---|\n"
     << "| runs blocked filter-only (>= " << general(kBlockedAfter) << " s blocking) | " << s.blocked_filter
     << " / " << s.seeds << " |\n"
     << "| runs blocked with opinions | " << s.blocked_opinion << " / " << s.seeds << " |\n"
     << "| longest blocking with opinions | " << seconds(s.longest_opinion_blocking) << " (seed "
     << s.longest_seed << ") |\n"
     << "| anticlockwise / clockwise swaps | " << s.anticlockwise << " / " << s.seeds - s.anticlockwise << " |\n"
     << "| filter-only runs in which an aircraft never arrived within " << general(s.duration)
     << " s (the deadlock the paper calls catastrophic) | " << s.never_arrived_filter << " / " << s.seeds << " |\n"
     << "| mean flight time saved per aircraft (runs where both modes arrived) | " << percent(s.mean_saving)
     << " (" << s.saving_runs << " runs) |\n"
     << "| flights with separation lost | " << s.flights_lost_separation << " / " << 2 * s.seeds << " |\n"
     << "| closest approach, filter only / with opinions | " << metres(s.min_separation_filter) << " / "
     << metres(s.min_separation_opinion) << " (radius " << general(s.radius) << " m) |\n\n"
     << "Swaps: " << split_sentence(s.anticlockwise, s.seeds) << ". The longest blocking with opinions, "
     << seconds(s.longest_opinion_blocking) << " (seed " << s.longest_seed << "), is "
     << blocked_rule_clause(s.longest_opinion_blocking) << ".\n";
  const std::string a = s.scenario.aircraft[0].name, b = s.scenario.aircraft[1].name;
  for (const SymmetricRun& run : s.shown) {
    const std::string sense = run.anticlockwise ? "anticlockwise" : "clockwise";
    figure(md, figure_files::symmetric_swap(run.anticlockwise),
           "Symmetric crossing, seed " + std::to_string(run.seed) + " (" + sense +
               "): dashed, the filter alone; solid, with opinions.");
  }
  if (!s.shown.empty()) {
    const SymmetricRun& run = s.shown.front();
    std::string caption = "Opinions in the " + std::string(run.anticlockwise ? "anticlockwise" : "clockwise") +
                          " swap, seed " + std::to_string(run.seed);
    if (run.transient.formed) caption += "; the inset enlarges the first second after the first opinion (shaded)";
    caption += ". In this run " + transient_sentence(run.transient, a, b, r.settings.dt) + ".";
    figure(md, figure_files::kSymmetricOpinions, caption);
  }
}

void write_blocking(std::ostringstream& md, const ReproductionResults& r) {
  const BlockingResult& b = r.blocking;
  const BlockingAircraft &a1 = b.aircraft[0], &a2 = b.aircraft[1];
  md << "\n## 2. The blocking encounter (paper Fig. 3 and 6a)\n\n"
     << "Paper: with opinions A2 keeps nearly its path and saves " << percent(paper::kBlockingSavingA2)
     << " of its flight time; A1 takes a selfless detour and still saves " << percent(paper::kBlockingSavingA1)
     << ".\n\n"
     << "Ours, `scenarios/blocking.toml` (seed " << b.seed << "):\n\n"
     << "| | filter only | with opinions | saved | paper |\n|---|---|---|---|---|\n";
  const double paper_saving[2] = {paper::kBlockingSavingA1, paper::kBlockingSavingA2};
  for (std::size_t i = 0; i < 2; ++i) {
    const BlockingAircraft& a = b.aircraft[i];
    md << "| " << a.name << " flight time | " << seconds(a.flight_filter) << " | " << seconds(a.flight_opinion)
       << " | " << percent(a.saving) << " | " << percent(paper_saving[i]) << " |\n";
  }
  md << "| longest blocking | " << seconds(b.longest_blocking_filter) << " | "
     << seconds(b.longest_blocking_opinion) << " | | |\n"
     << "| closest approach | " << metres(b.min_separation_filter) << " | " << metres(b.min_separation_opinion)
     << " | | |\n\n"
     << "Over noise seeds 1-" << b.noise_seeds << ": " << a1.name << " saves " << percent(a1.seeds_mean_saving)
     << " on average (" << percent(a1.seeds_lowest_saving) << " to " << percent(a1.seeds_highest_saving) << "), "
     << a2.name << " " << percent(a2.seeds_mean_saving) << " (" << percent(a2.seeds_lowest_saving) << " to "
     << percent(a2.seeds_highest_saving) << "); " << b.blocked_opinion_runs << " of " << b.noise_seeds
     << " opinion runs block. With opinions " << a1.name << "'s path is " << fixed(a1.path_ratio, 3) << " times "
     << "the straight distance from start to target and " << a2.name << "'s " << fixed(a2.path_ratio, 3)
     << " (arrival counts within " << general(r.settings.goal_tolerance) << " m of the target): "
     << (a2.path_ratio < a1.path_ratio ? a2.name + " keeps closer to its path and " + a1.name + " detours"
                                       : a2.name + " does not keep closer to its path than " + a1.name)
     << "; " << (a2.saving > a1.saving && a1.saving > 0 ? "both save, " + a2.name + " the most, as in the paper"
                                                          : "unlike the paper, not both save with " + a2.name +
                                                                " saving the most")
     << ".\n";
  figure(md, figure_files::kBlockingTrajectories,
         "Blocking encounter: dashed, the filter alone (the longest blocking " +
             seconds(b.longest_blocking_filter) + "); solid, with opinions.");
  std::string caption = "Opinions in the blocking encounter: ";
  for (std::size_t i = 0; i < 2; ++i) {
    const BlockingAircraft& a = b.aircraft[i];
    caption += (i ? "; " : "") + a.name + "'s strongest opinion is " + signed_fixed(a.peak_opinion, 2) +
               " and its largest attention " + fixed(a.peak_attention, 1) + " /s";
    if (a.peak_opinion == 0.0 && a.peak_attention == 0.0)
      caption += " (by E9 the attention is nonzero only while the desired heading is unsafe: " + a.name +
                 "'s never is, and it forms no opinion)";
  }
  figure(md, figure_files::kBlockingOpinions, caption + ".");
}

void write_biased(std::ostringstream& md, const ReproductionResults& r) {
  const BiasedResult& b = r.biased;
  const std::string &a1 = b.names[0], &a2 = b.names[1];
  md << "\n## 3. The biased encounter (paper Fig. 6b)\n\n"
     << "Paper: a bias on A1 forces it to pass on the other side; A2 adapts its decision in time.\n\n"
     << "Ours, `scenarios/biased.toml` (the blocking encounter with b1 = " << general(b.bias) << "):\n\n"
     << "| | unbiased (blocking.toml) | biased |\n|---|---|---|\n"
     << "| " << a1 << "'s strongest opinion (its sign: the side) | " << signed_fixed(b.peak_unbiased[0], 2)
     << " | " << signed_fixed(b.peak_biased[0], 2) << " |\n"
     << "| " << a2 << "'s strongest opinion | " << signed_fixed(b.peak_unbiased[1], 2) << " | "
     << signed_fixed(b.peak_biased[1], 2) << " |\n"
     << "| " << a1 << " / " << a2 << " flight time with opinions | " << fixed(b.flight_unbiased[0], 2) << " / "
     << seconds(b.flight_unbiased[1]) << " | " << fixed(b.flight_biased[0], 2) << " / "
     << seconds(b.flight_biased[1]) << " |\n"
     << "| longest blocking with opinions | " << seconds(b.longest_blocking_unbiased) << " | "
     << seconds(b.longest_blocking_biased) << " |\n"
     << "| closest approach with opinions | " << metres(b.min_separation_unbiased) << " | "
     << metres(b.min_separation_biased) << " |\n\n";
  const bool other_side = b.peak_biased[0] * b.peak_unbiased[0] < 0;
  const bool follows = b.peak_biased[1] * b.peak_biased[0] > 0;
  md << "With the bias " << a1 << "'s strongest opinion is " << side_sign(b.peak_biased[0]) << " against "
     << side_sign(b.peak_unbiased[0]) << " unbiased: it passes on "
     << (other_side ? "the other side, as in the paper" : "the same side, unlike the paper") << ". "
     << (follows                    ? a2 + "'s strongest opinion has the same sign as " + a1 + "'s: it adapts to it"
         : b.peak_biased[1] == 0.0 ? a2 + " forms no opinion"
                                   : a2 + "'s strongest opinion has the opposite sign to " + a1 + "'s")
     << ".\n";
  figure(md, figure_files::kBiasedTrajectories,
         "Biased encounter (b1 = " + general(b.bias) + "): dashed, the filter alone; solid, with opinions.");
  std::string caption = "Opinions in the biased encounter: " + a1 + "'s opinion becomes nonzero at t = " +
                        seconds(b.opinion_from_biased[0]) + ", " + a2 + "'s at t = " +
                        seconds(b.opinion_from_biased[1]);
  if (b.opinion_from_biased[0] < b.opinion_from_biased[1] && follows)
    caption += ": " + a1 + " decides first and " + a2 + " follows";
  figure(md, figure_files::kBiasedOpinions, caption + ".");
}

void write_eight(std::ostringstream& md, const ReproductionResults& r) {
  const EightResult& e = r.eight;
  auto end = [&](double t, bool all, int arrived) {
    return seconds(t) + (all ? " (all arrived)" : " (time limit; " + std::to_string(e.aircraft - arrived) +
                                                     " still flying)");
  };
  md << "\n## 4. Eight aircraft (paper Fig. 7)\n\n"
     << "Paper: eight aircraft swap positions, each meeting three others; all encounters are resolved "
        "smoothly and safely.\n\n"
     << "Ours, `scenarios/eight.toml`:\n\n"
     << "| | filter only | with opinions |\n|---|---|---|\n"
     << "| aircraft arrived | " << e.arrived_filter << " / " << e.aircraft << " | " << e.arrived_opinion << " / "
     << e.aircraft << " |\n"
     << "| longest blocking | " << seconds(e.longest_blocking_filter) << " | " << seconds(e.longest_blocking_opinion)
     << " |\n"
     << "| closest approach | " << metres(e.min_separation_filter) << " | " << metres(e.min_separation_opinion)
     << " |\n"
     << "| steps with separation lost | " << e.violation_steps_filter << " | " << e.violation_steps_opinion
     << " |\n"
     << "| run ends at | " << end(e.end_filter, e.all_arrived_filter, e.arrived_filter) << " | "
     << end(e.end_opinion, e.all_arrived_opinion, e.arrived_opinion) << " |\n\n"
     << "With opinions " << (e.all_arrived_opinion ? "all " + std::to_string(e.aircraft) + " arrive"
                                                   : std::to_string(e.arrived_opinion) + " of " +
                                                         std::to_string(e.aircraft) + " arrive")
     << ", " << (e.violation_steps_opinion == 0 ? "no step loses separation" : "separation is lost")
     << " and the longest blocking is " << seconds(e.longest_blocking_opinion) << ", "
     << blocked_rule_clause(e.longest_blocking_opinion) << ".\n";
  figure(md, figure_files::kEightTrajectories, "Eight aircraft with opinions.");
}

}  // namespace sidestep::app::repro
