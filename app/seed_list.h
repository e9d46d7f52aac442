#pragma once
// A list of seeds on the command line: "1-8", "3", "1,4,9-12" (sidestep crowds --seeds).
#include <string>
#include <vector>

namespace sidestep::app {

// The seeds in the order given; throws UsageError naming `option` for an item that is no
// non-negative integer or range A-B with A <= B, a seed given twice, or more than kMostSeeds.
inline constexpr std::size_t kMostSeeds = 1000;
std::vector<unsigned long long> parse_seed_list(const std::string& option, const std::string& text);

}  // namespace sidestep::app
