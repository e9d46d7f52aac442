#pragma once
// Per-run sweep records as CSV, written so that reading them back gives the same
// doubles bit for bit (%.17g): `sidestep merge` recomputes the summary from them.
// A header of '#' lines names the sweep the rows belong to (docs/sweep-format.md).
#include <cstdint>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "sweep.h"

namespace sidestep {

inline constexpr int kMaxShards = 1000000;  // largest N of --shard K/N

// Which sweep, and which part of it, a CSV holds. Merge joins only files whose
// fields agree but for `shard`.
struct ShardHeader {
  std::string spec;               // the spec's path as given to sweep (for people)
  std::string spec_hash;          // 16 hex digits, FNV-1a of the spec file: its identity
  std::vector<std::string> sets;  // the --set overrides, in order
  unsigned long long seed = 0;    // sweep seed
  std::int64_t runs = 0;          // runs of the whole sweep
  int shard = 1, shards = 1;      // this is block `shard` of `shards` (shard_block)
};

// FNV-1a 64 of text as 16 hex digits.
std::string text_hash(const std::string& text);

// Header, column names, then one row per record; aircraft columns are a0_*, a1_*, ...
// (flight times empty where the aircraft did not arrive).
void write_sweep_csv(std::ostream& out, const ShardHeader& header,
                     const std::vector<RunRecord>& records, std::size_t aircraft_count);

struct SweepCsvLoad {
  ShardHeader header;
  std::vector<RunRecord> records;
  std::size_t aircraft_count = 0;
  std::string error;  // "FILE:LINE: column: what"; empty on success
  bool ok() const { return error.empty(); }
};

// Checks the header, every cell, that each row is the run its place in the shard
// says (so a truncated or shuffled file is an error) and that the file ends whole.
SweepCsvLoad read_sweep_csv(std::istream& in, const std::string& source_name);

}  // namespace sidestep
