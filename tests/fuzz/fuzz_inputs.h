#pragma once
// What the fuzz targets feed to core (tests/fuzz/fuzz_*.cpp), shared with the replay
// test that runs the stored corpus under the sanitizer suite. Each returns normally
// for any input; a broken property (below) aborts, which the fuzzer reports.
#include <string_view>

namespace sidestep::fuzz {

// The text as a scenario file and as a sweep spec; a scenario that loads must also
// load again from its to_toml text, to the same text.
void scenario_text(std::string_view text);

// Each line an override (--set SECTION.KEY=VALUE) of a fixed sweep spec.
void set_lines(std::string_view text);

// The text as a shard CSV; one that reads must write and read back to the same text,
// and merge with itself must refuse the second copy.
void shard_csv(std::string_view text);

}  // namespace sidestep::fuzz
