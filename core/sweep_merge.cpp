#include "sweep_merge.h"

#include <algorithm>

namespace sidestep {

namespace {

// The first field in which b's sweep differs from a's, or "".
std::string differing_field(const ShardFile& a, const ShardFile& b) {
  const ShardHeader &x = a.load.header, &y = b.load.header;
  if (x.spec_hash != y.spec_hash)
    return "the spec (" + y.spec + " with hash " + y.spec_hash + ", not " + x.spec + " with " +
           x.spec_hash + ")";
  if (x.sets != y.sets) return "the --set overrides";
  if (x.seed != y.seed)
    return "the seed (" + std::to_string(y.seed) + ", not " + std::to_string(x.seed) + ")";
  if (x.runs != y.runs)
    return "the number of runs (" + std::to_string(y.runs) + ", not " + std::to_string(x.runs) + ")";
  if (x.shards != y.shards)
    return "the number of shards (" + std::to_string(y.shards) + ", not " +
           std::to_string(x.shards) + ")";
  if (a.load.aircraft_count != b.load.aircraft_count) return "the number of aircraft";
  return "";
}

}  // namespace

MergedSweep merge_shards(const std::vector<ShardFile>& shards) {
  MergedSweep out;
  if (shards.empty()) {
    out.error = "no shards";
    return out;
  }
  const ShardFile& first = shards.front();
  const int n = first.load.header.shards;
  std::vector<const ShardFile*> by_number(static_cast<std::size_t>(n) + 1, nullptr);
  for (const ShardFile& s : shards) {
    if (const std::string field = differing_field(first, s); !field.empty()) {
      out.error = s.path + ": comes from another sweep than " + first.path + ": " + field;
      return out;
    }
    const ShardFile*& slot = by_number[static_cast<std::size_t>(s.load.header.shard)];
    if (slot) {
      out.error = s.path + ": shard " + std::to_string(s.load.header.shard) + "/" +
                  std::to_string(n) + " is given twice (also " + slot->path + ")";
      return out;
    }
    slot = &s;
  }
  std::string missing;
  int missing_count = 0;
  for (int k = 1; k <= n; ++k)
    if (!by_number[static_cast<std::size_t>(k)] && missing_count++ < 20)
      missing += (missing.empty() ? "" : ", ") + std::to_string(k);
  if (missing_count > 0) {
    out.error = (missing_count == 1 ? "shard " : "shards ") + missing +
                (missing_count > 20 ? ", ..." : "") + " of " + std::to_string(n) +
                (missing_count == 1 ? " is" : " are") + " missing (" +
                std::to_string(missing_count) + " of " + std::to_string(n) + ")";
    return out;
  }
  out.header = first.load.header;
  out.header.shard = out.header.shards = 1;
  out.aircraft_count = first.load.aircraft_count;
  for (int k = 1; k <= n; ++k) {
    const std::vector<RunRecord>& r = by_number[static_cast<std::size_t>(k)]->load.records;
    out.records.insert(out.records.end(), r.begin(), r.end());
  }
  return out;
}

}  // namespace sidestep
