#pragma once
// The rules that decide every qualitative claim of the report ("uneven", "similar",
// "counts as blocked"...). The report names the rule beside the claim; nothing in
// the text asserts a claim these functions did not grant.
namespace sidestep::app::repro {

// Two-sided exact binomial test of k successes in n trials against a fair coin:
// the probability under p = 1/2 of a count at least as far from n/2 as k.
double binomial_two_sided_p(int k, int n);

// The level of that test: the swap senses split unevenly when p < this.
inline constexpr double kSplitTestLevel = 0.05;
bool splits_unevenly(int anticlockwise, int runs);

// docs/model.md's rule (core/sweep.h kBlockedAfter): at least 1 s in blocking mode.
bool counts_as_blocked(double longest_blocking_s);

// Two savings (fractions) are similar when they differ by at most this many
// percentage points; else they differ.
inline constexpr double kSimilarSavingPoints = 1.0;
bool similar_saving(double a, double b);

// Two aircraft's opinions are unequal in a run when the smaller integral of |z| dt
// is below this fraction of the larger.
inline constexpr double kUnequalOpinionRatio = 0.5;
bool opinions_unequal(double integral_a, double integral_b);

// A closed form agrees with a numerical value to this relative tolerance.
inline constexpr double kClosedFormTolerance = 1e-6;
bool agrees_with_closed_form(double numerical, double closed_form);

// An attention is far above the bifurcation point when at least this many times u*.
inline constexpr double kFarAboveFactor = 10.0;
bool far_above(double attention, double critical_attention);

}  // namespace sidestep::app::repro
