#pragma once
// Per-run sweep records as CSV, written so that reading them back gives the same
// doubles bit for bit (%.17g): `sidestep merge` recomputes the summary from them.
#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "sweep.h"

namespace sidestep {

// Header then one row per record; aircraft columns are a0_*, a1_*, ...
// (flight times empty where the aircraft did not arrive).
void write_sweep_csv(std::ostream& out, const std::vector<RunRecord>& records,
                     std::size_t aircraft_count);

struct SweepCsvLoad {
  std::vector<RunRecord> records;
  std::size_t aircraft_count = 0;
  std::string error;  // "FILE:LINE: column: what"; empty on success
  bool ok() const { return error.empty(); }
};

SweepCsvLoad read_sweep_csv(std::istream& in, const std::string& source_name);

}  // namespace sidestep
