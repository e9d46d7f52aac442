#pragma once
// The report's sections, written by report_text (internal to app/reproduce).
#include <sstream>
#include <string>

#include "results.h"

namespace sidestep::app::repro {

void write_symmetric(std::ostringstream& md, const ReproductionResults& r);
void write_blocking(std::ostringstream& md, const ReproductionResults& r);
void write_biased(std::ostringstream& md, const ReproductionResults& r);
void write_eight(std::ostringstream& md, const ReproductionResults& r);
void write_sweeps(std::ostringstream& md, const ReproductionResults& r);
void write_bifurcation(std::ostringstream& md, const ReproductionResults& r);
void write_maps(std::ostringstream& md, const ReproductionResults& r);

// "Both aircraft enter blocking mode at t = ... ; their first opinions ... they
// disagree for ... s": what a transient measured, names[i] for aircraft i.
std::string transient_sentence(const OpinionTransient& t, const std::string& name0,
                               const std::string& name1, double dt);

// "counted as blocked by the 1 s rule" or "under the 1 s rule".
std::string blocked_rule_clause(double longest_blocking_s);

// The binomial test on the swap senses, in words, with its verdict.
std::string split_sentence(int anticlockwise, int runs);

}  // namespace sidestep::app::repro
