#pragma once
// The report's text (REPORT.md) from the experiments' results. Every number is a
// field of the results or a quotation of the paper (paper.h); every qualitative
// claim is granted by a rule of claims.h, named in the text beside it.
#include <string>

#include "results.h"

namespace sidestep::app::repro {

std::string report_text(const ReproductionResults& r);

}  // namespace sidestep::app::repro
