// The reproduction report's writer: its sentences cite the numbers its tables hold,
// no number in the prose is written by hand, and each claim flips with the numbers
// that decide it; the rules behind the claims. Results are built by hand here;
// test_commands_repro.cpp runs the real experiments.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cctype>
#include <regex>
#include <sstream>

#include "reproduce/claims.h"
#include "reproduce/paper.h"
#include "reproduce/report_text.h"
#include "report_reading.h"

namespace sidestep::app::repro {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using report_reading::lines_of;
using report_reading::table_row;

// Every number of the results scaled by (1 + 0.07 k) or shifted by k (counts): k = 0
// and k = 1 give two result sets that share no printed number and no verdict.
ReproductionResults example(int k) {
  auto v = [k](double base) { return base * (1.0 + 0.07 * k); };
  auto n = [k](int base) { return base + 3 * k; };
  ReproductionResults r;
  r.threads = n(2), r.wall_seconds = v(7.31), r.load_average = v(3.17);
  Settings& s = r.settings;
  s.speed = v(1.03), s.damping = v(3.07), s.self_weight = v(1.03), s.other_weight = v(4.07), s.k1 = v(2.07);
  s.k2 = v(0.107), s.noise_std = v(0.0107);
  s.radius = v(1.0013), s.cbf_alpha = v(1.37), s.kz = v(11.3), s.dt = v(0.0113), s.estimate_tau = v(0.0537);
  s.blocking_rate_eps = v(0.0531), s.separation_tolerance = v(0.0117), s.goal_tolerance = v(0.137);
  s.differences = {"eight.toml sets model.sensing_radius = " + std::to_string(n(7)) + " (blocking.toml: inf)"};

  SymmetricResult& y = r.symmetric;
  y.seeds = n(97), y.duration = v(213), y.radius = s.radius;
  y.blocked_filter = n(93), y.blocked_opinion = n(1), y.longest_opinion_blocking = v(1.13), y.longest_seed = n(43);
  y.anticlockwise = 46 + 2 * k, y.never_arrived_filter = n(23), y.mean_saving = v(0.213), y.saving_runs = n(71);
  y.flights_lost_separation = n(1), y.min_separation_filter = v(0.9917), y.min_separation_opinion = v(2.713);
  y.unequal_opinion_runs = n(89);
  y.scenario.aircraft.resize(2);
  y.scenario.aircraft[0].name = "A1", y.scenario.aircraft[1].name = "A2";
  SymmetricRun shown;
  shown.seed = n(2), shown.anticlockwise = true;
  shown.transient.formed = true;
  shown.transient.blocking_from = {v(11.93), v(11.93)};
  shown.transient.attention = {v(19.3), v(19.3)};
  shown.transient.first_opinion = {v(-0.193), v(0.193)};
  shown.transient.opinion_from = v(11.94);
  shown.transient.disagreement = v(0.283), shown.transient.sign_changes = n(7);
  y.shown.push_back(shown);

  BlockingResult& b = r.blocking;
  b.seed = static_cast<unsigned long long>(n(3));
  for (int i = 0; i < 2; ++i) {
    BlockingAircraft a;
    a.name = i ? "A2" : "A1";
    a.flight_filter = v(i ? 23.13 : 33.47), a.flight_opinion = v(i ? 18.37 : 30.83);
    a.saving = v(i ? 0.2053 : 0.0791), a.path_ratio = v(i ? 0.9953 : 1.0917);
    a.peak_opinion = v(i ? 0.173 : 1.043), a.peak_attention = v(i ? 1.73 : 3.43);
    a.seeds_mean_saving = v(i ? 0.2057 : 0.0787);
    a.seeds_lowest_saving = v(i ? 0.2031 : 0.0771), a.seeds_highest_saving = v(i ? 0.2071 : 0.0797);
    b.aircraft.push_back(a);
  }
  b.longest_blocking_filter = v(11.27), b.longest_blocking_opinion = v(0.317);
  b.min_separation_filter = v(0.9983), b.min_separation_opinion = v(2.9973);
  b.noise_seeds = n(9), b.blocked_opinion_runs = n(1);
  b.scenario.opinion.k1 = v(2.17);

  BiasedResult& c = r.biased;
  c.bias = v(-9.7), c.names = {"A1", "A2"};
  c.peak_unbiased = {v(1.043), v(0.173)}, c.peak_biased = {v(-3.543), v(-1.023)};
  c.flight_unbiased = {v(30.83), v(18.37)}, c.flight_biased = {v(28.57), v(21.37)};
  c.opinion_from_biased = {v(4.97), v(5.73)};
  c.longest_blocking_unbiased = v(0.217), c.longest_blocking_biased = v(0.237);
  c.min_separation_unbiased = v(2.9973), c.min_separation_biased = v(2.8473);

  EightResult& e = r.eight;
  e.aircraft = n(8), e.arrived_filter = e.arrived_opinion = e.aircraft;
  e.all_arrived_filter = e.all_arrived_opinion = true;
  e.longest_blocking_filter = v(27.43), e.longest_blocking_opinion = v(0.293);
  e.min_separation_filter = v(0.9971), e.min_separation_opinion = v(2.7731);
  e.end_filter = v(74.07), e.end_opinion = v(65.23);
  e.violation_steps_filter = 3 * k, e.violation_steps_opinion = n(2);  // 1 and 2 flights

  SweepsResult& w = r.sweeps;
  w.runs = n(197), w.first_sweep_seconds = v(0.117), w.threads = r.threads;
  w.names = {"A1", "A2"}, w.starts = {Vec2{v(10.3), v(-10.7)}, Vec2{v(3.3), v(-10.3)}};
  AircraftDraw d;
  d.id = 1, d.target_x = UniformRange{v(10.3), v(22.3)}, d.target_y = UniformRange{v(2.3), v(14.3)};
  w.draws = {d};
  for (int seed = 1; seed <= 2; ++seed) {
    SweepRow row{"sweep-paper, seed " + std::to_string(n(seed + 10)), {}};
    SweepSummary& m = row.summary;
    m.runs = w.runs, m.mean_saving = v(0.1153 + 0.001 * seed), m.median_saving = v(0.1287 + 0.001 * seed);
    m.mean_saving_blocked_runs = v(0.1163), m.blocked_runs_filter_only = n(191 + seed);
    m.max_blocking_with_opinion = v(0.213 * seed), m.min_separation = v(0.9963);
    m.blocked_runs_with_opinion = n(seed), m.safety_violations = n(seed + 2);
    m.min_separation_filter_only = v(0.9963), m.min_separation_with_opinion = v(2.6113);
    w.paper.push_back(row);
  }
  w.wide = {"sweep-wide, seed " + std::to_string(n(17)), {}};
  w.wide.summary.runs = w.runs, w.wide.summary.mean_saving = v(0.0613), w.wide.summary.median_saving = v(0.0323);
  w.wide.summary.mean_saving_blocked_runs = v(0.0783), w.wide.summary.blocked_runs_filter_only = n(161);
  w.wide.summary.max_blocking_with_opinion = v(0.193), w.wide.summary.min_separation = v(0.9967);
  w.wide.summary.blocked_runs_with_opinion = n(5), w.wide.summary.safety_violations = n(7);
  w.wide.summary.min_separation_filter_only = v(0.9967), w.wide.summary.min_separation_with_opinion = v(2.6313);
  w.longest_sweep = w.paper[1].name, w.longest_run = n(16), w.longest_blocking = v(0.427);
  w.longest_transient = shown.transient;

  BifurcationResult& f = r.bifurcation;
  f.unit.damping = v(1.03), f.unit.self_weight = v(1.07), f.unit.other_weight = v(1.09);
  f.u_high = v(1.53), f.u_values = n(301), f.seeds_per_axis = n(15);
  f.critical_unit = v(paper::kCriticalAttentionUnitGains), f.first_branch_u = v(0.507);
  f.model.damping = v(3.07), f.model.self_weight = v(1.03), f.model.other_weight = v(4.07);
  f.critical_model = v(0.6037), f.critical_model_closed_form = f.critical_model;
  f.blocking_attention = v(20.7) + k, f.dissensus_gamma = v(-4.07), f.dissensus = true;

  TargetMapResult& t = r.target_map;
  t.moved = "A2", t.moved_start = {v(0.3), v(-10.3)};
  t.x.count = n(21), t.x.from = v(-4.3), t.x.to = v(24.3), t.y.count = n(22), t.y.from = v(-10.3), t.y.to = v(18.3);
  t.cells = n(441), t.valid_cells = n(437), t.blocking_cells = n(171);
  t.longest_blocking = {v(22.3), v(13.3), v(17.93)};
  t.saving_in_blocking_cells = v(0.1037), t.saving_in_other_cells = v(-0.0237);
  t.best_saving = {v(22.7), v(11.3), v(0.2133)}, t.worst_saving = {v(4.3), v(-6.3), v(-0.3673)};
  t.cells_reaching_paper = n(5), t.loss_threshold = v(-0.0113);
  t.losing_cells = n(97), t.losing_blocking_cells = n(21), t.worst_from_start = v(5.713);
  t.longest_opinion_blocking = {v(20.3), v(9.3), v(0.213)};

  GainsMapResult& g = r.gains;
  g.gamma.count = n(13), g.gamma.from = v(-4.3), g.gamma.to = v(8.3);
  g.k1.count = n(14), g.k1.from = v(0.0103), g.k1.to = v(0.403);
  g.k2 = v(0.103), g.duration = y.duration;
  g.negative_cells = n(53), g.negative_unarrived = n(47), g.negative_longest_blocking = v(194.3);
  g.zero_cells = n(13), g.zero_largest_saving = v(0.0137);
  g.bias_probe = v(0.0103), g.bias_probe_saving = v(0.1643);
  g.model_gamma = v(4.07), g.top_k1 = g.k1.to, g.top_row_saving = v(0.1503);
  g.low_k1 = g.k1.from, g.low_attention = v(0.1003);
  g.low_row_blocking_min = v(1.723), g.low_row_blocking_max = v(1.867), g.other_rows_blocking_max = v(0.0637);
  g.longest_opinion_blocking = {v(-2.3), v(0.1073), v(194.3)};
  return r;
}

// The numbers of a text, each with the few characters before it: a number glued to
// a letter or a dot (A1, E8, aircraft.0) is part of a name, not a number.
std::vector<std::string> numbers(const std::string& text) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const bool starts = std::isdigit(static_cast<unsigned char>(text[i])) &&
                        (i == 0 || !(std::isalnum(static_cast<unsigned char>(text[i - 1])) || text[i - 1] == '.' ||
                                     text[i - 1] == '_' || text[i - 1] == '^' || text[i - 1] == '*'));
    if (!starts) continue;
    std::size_t j = i;
    while (j < text.size() && (std::isdigit(static_cast<unsigned char>(text[j])) || text[j] == '.' ||
                               (text[j] == 'e' && j + 1 < text.size() && text[j + 1] == '-') ||
                               (text[j] == '-' && j > i && text[j - 1] == 'e')))
      ++j;
    while (j > i && text[j - 1] == '.') --j;  // a full stop ends the sentence, not the number
    if (j < text.size() && std::isalpha(static_cast<unsigned char>(text[j])) && text[j] != 'e') {
      i = j;
      continue;  // 6a, 1st: a name
    }
    out.push_back(text.substr(i, j - i));
    i = j;
  }
  return out;
}

// Removes every occurrence of each phrase: the constants the report names on
// purpose (the paper's figures, the rules' thresholds, section headings).
std::string without(std::string text, const std::vector<std::string>& phrases) {
  for (const std::string& p : phrases)
    for (std::size_t at; (at = text.find(p)) != std::string::npos;) text.erase(at, p.size());
  return text;
}

// The constants a report states by design, not as measurements.
std::vector<std::string> stated_constants() {
  return {
      // the paper, quoted
      "The paper fixes v = 1, d = 3, alpha (our a) = 1, gamma = 4, k1 = 2, k2 = 0.1 and heading noise N(0, 0.01)",
      "| paper | 200 | 19.7 % | - | (\"prone to blocking\") | 0 | - | 0 | - |", "(the paper's values)", "5.0 %",
      "22.3 %", "19.7 %", "(paper Sec. V: 200 encounters)", "Fig. 3", "Fig. 4", "Fig. 5",
      "Fig. 6a", "Fig. 6b", "Fig. 7", "Def. 1",
      // the rules of claims.h and core/sweep.h, named where they decide
      ">= 1 s", "at least 1 s", "1 s rule", "1 s or more", "at the 5 % level", "within 1 percentage point",
      "1 percentage point", "less than 50 % of", "a relative 1e-06", "(at least 10 times)", "1-minute",
      // the experiments' design: seeds counted from 1, the u range from 0, the probes
      "seeds 1-", "from 0 to", "at u = 2 u*", "gamma = 0", "z = 0", "|saving|", "--set opinion.other_weight=0",
      "the first second", "gamma < 0", "gamma > 0",
      // cross-references
      "section 1", "section 2", "section 6", "section 7"};
}

TEST(ReportText, NoNumberInTheTextIsWrittenByHand) {
  const std::vector<std::string> a = lines_of(report_text(example(0))), b = lines_of(report_text(example(1)));
  ASSERT_EQ(a.size(), b.size()) << "the two example results should give the same sentences";
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].rfind("Paper:", 0) == 0 || a[i].rfind("#", 0) == 0) continue;  // quotations and headings
    const std::vector<std::string> na = numbers(without(a[i], stated_constants())),
                                   nb = numbers(without(b[i], stated_constants()));
    ASSERT_EQ(na.size(), nb.size()) << a[i] << "\n" << b[i];
    for (std::size_t j = 0; j < na.size(); ++j)
      EXPECT_NE(na[j], nb[j]) << "the same number from two different results, so not from either: '" << na[j]
                              << "' in\n" << a[i];
  }
}

TEST(ReportText, SentencesCiteTheNumbersOfTheirTables) {
  for (int k : {0, 1}) report_reading::expect_prose_cites_its_tables(report_text(example(k)));
}

TEST(ReportText, PerturbingTheLongestSeedMovesTableAndProseTogether) {
  ReproductionResults r = example(0);
  r.symmetric.longest_seed = 56, r.symmetric.longest_opinion_blocking = 1.01;
  std::string text = report_text(r);
  EXPECT_THAT(table_row(text, "longest blocking with opinions")[1], "1.01 s (seed 56)");
  EXPECT_THAT(text, HasSubstr("the longest spell is 1.01 s (seed 56), counted as blocked by the 1 s rule"));
  r.symmetric.longest_seed = 48, r.symmetric.longest_opinion_blocking = 0.97;
  text = report_text(r);
  EXPECT_THAT(table_row(text, "longest blocking with opinions")[1], "0.97 s (seed 48)");
  EXPECT_THAT(text, HasSubstr("the longest spell is 0.97 s (seed 48), under the 1 s rule"));
  EXPECT_THAT(text, Not(HasSubstr("seed 56")));
}

TEST(ReportText, ClaimsFlipWhenTheirNumbersDo) {
  ReproductionResults r = example(0);
  r.symmetric.seeds = 100, r.symmetric.anticlockwise = 47;
  EXPECT_THAT(report_text(r), HasSubstr("47 anticlockwise / 53 clockwise over 100 seeds; a two-sided exact binomial "
                                        "test against a fair coin gives p = 0.62, so at the 5 % level the split is "
                                        "consistent with a fair coin"));
  EXPECT_THAT(report_text(r), Not(HasSubstr("Something deterministic favours one sense")));
  r.symmetric.anticlockwise = 35;
  EXPECT_THAT(report_text(r), HasSubstr("the split is uneven"));
  EXPECT_THAT(report_text(r), HasSubstr("Something deterministic favours one sense"));

  r.biased.peak_biased[0] = 2.0;  // the bias no longer moves A1 to the other side
  EXPECT_THAT(report_text(r), HasSubstr("it passes on the same side, unlike the paper"));
  r.biased.peak_biased[0] = -2.0;
  EXPECT_THAT(report_text(r), HasSubstr("it passes on the other side, as in the paper"));

  EXPECT_THAT(report_text(r), Not(HasSubstr("forms no opinion")));
  r.blocking.aircraft[1].peak_opinion = 0.0, r.blocking.aircraft[1].peak_attention = 0.0;
  EXPECT_THAT(report_text(r), HasSubstr("A2's never is, and it forms no opinion"));

  EXPECT_THAT(report_text(r), HasSubstr("both save, A2 the most, as in the paper"));
  r.blocking.aircraft[1].saving = 0.01;
  EXPECT_THAT(report_text(r), HasSubstr("unlike the paper, not both save with A2 saving the most"));

  r.symmetric.flights_lost_separation = 0, r.eight.violation_steps_filter = r.eight.violation_steps_opinion = 0;
  for (SweepRow& row : r.sweeps.paper) row.summary.safety_violations = 0;
  r.sweeps.wide.summary.safety_violations = 0;
  EXPECT_THAT(report_text(r), HasSubstr("No flight of any experiment loses separation"));
  r.symmetric.flights_lost_separation = 3;
  EXPECT_THAT(report_text(r), HasSubstr("Separation is lost in 3 symmetric-crossing flights"));

  EXPECT_THAT(report_text(r), Not(HasSubstr("every flight is the filter-only one")));
  r.gains.zero_largest_saving = 0.0;
  EXPECT_THAT(report_text(r), HasSubstr("is 0.0 %: every flight is the filter-only one"));

  r.target_map.cells_reaching_paper = 0;
  EXPECT_THAT(report_text(r), HasSubstr("no cell reaches 19.7 %, so no box on that map can average it"));
}

TEST(Claims, BinomialTestMatchesTheBinomialDistribution) {
  // Brute force: P(X = i) = C(n, i) / 2^n summed over the counts at least as far from n/2.
  for (int n : {1, 6, 13, 100})
    for (int k = 0; k <= n; ++k) {
      double p = 0, c = 1;  // C(n, i) by the product rule
      for (int i = 0; i <= n; ++i) {
        if (std::abs(i - n / 2.0) >= std::abs(k - n / 2.0) - 1e-9) p += c / std::pow(2.0, n);
        c = c * (n - i) / (i + 1);
      }
      EXPECT_NEAR(binomial_two_sided_p(k, n), std::min(1.0, p), 1e-9) << k << " of " << n;
    }
  EXPECT_NEAR(binomial_two_sided_p(47, 100), 0.6173, 1e-4);  // tables of the binomial distribution
  EXPECT_NEAR(binomial_two_sided_p(40, 100), 0.0569, 1e-4);
  EXPECT_FALSE(splits_unevenly(40, 100));
  EXPECT_TRUE(splits_unevenly(39, 100));
}

}  // namespace
}  // namespace sidestep::app::repro
