#pragma once
// Joining the CSV files of `sidestep sweep --shard K/N` runs into the whole sweep.
#include <string>
#include <vector>

#include "sweep_csv.h"

namespace sidestep {

struct ShardFile {
  std::string path;
  SweepCsvLoad load;  // read_sweep_csv, already ok()
};

struct MergedSweep {
  ShardHeader header;  // the sweep's, as shard 1/1
  std::vector<RunRecord> records;  // every run, in order
  std::size_t aircraft_count = 0;
  std::string error;  // names the file and the field that differs, or the missing shards
  bool ok() const { return error.empty(); }
};

// The shards (any order) of one sweep: same spec, --set overrides, seed, runs and N,
// each of shards 1..N exactly once.
MergedSweep merge_shards(const std::vector<ShardFile>& shards);

}  // namespace sidestep
