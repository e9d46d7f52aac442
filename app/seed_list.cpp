#include "seed_list.h"

#include <algorithm>
#include <charconv>

#include "options.h"

namespace sidestep::app {

namespace {

unsigned long long seed_of(const std::string& option, const std::string& item, const std::string& digits) {
  unsigned long long out = 0;
  const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), out);
  if (digits.empty() || ec != std::errc{} || ptr != digits.data() + digits.size())
    throw UsageError{option + ": expected seeds like 1-8 or 1,3,5, got '" + item + "'"};
  return out;
}

}  // namespace

std::vector<unsigned long long> parse_seed_list(const std::string& option, const std::string& text) {
  std::vector<unsigned long long> seeds;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    const std::size_t dash = item.find('-');
    const unsigned long long first = seed_of(option, item, item.substr(0, dash));
    const unsigned long long last =
        dash == std::string::npos ? first : seed_of(option, item, item.substr(dash + 1));
    if (last < first) throw UsageError{option + ": the range '" + item + "' runs backwards"};
    if (last - first >= kMostSeeds - seeds.size())
      throw UsageError{option + ": at most " + std::to_string(kMostSeeds) + " seeds"};
    for (unsigned long long s = first;; ++s) {
      if (std::find(seeds.begin(), seeds.end(), s) != seeds.end())
        throw UsageError{option + ": seed " + std::to_string(s) + " given twice"};
      seeds.push_back(s);
      if (s == last) break;
    }
    start = comma + 1;
  }
  return seeds;
}

}  // namespace sidestep::app
