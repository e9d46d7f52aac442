// core/cpu_lanes.h follows glibc's tunables, so the CTest entry GoldenHashesWithoutFmaOrAvx
// (which sets them) runs whole golden scenarios on the scalar code: if the lanes asked the
// CPU instead, that entry would silently test the AVX code twice.
#include "core/cpu_lanes.h"  // first: the header must find glibc's on its own

#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <string>

namespace sidestep {
namespace {

// Whether GLIBC_TUNABLES's glibc.cpu.hwcaps list switches `feature` off ("-AVX").
bool tunables_switch_off(const std::string& feature) {
  const char* env = std::getenv("GLIBC_TUNABLES");
  if (env == nullptr) return false;
  const std::string all = env, key = "glibc.cpu.hwcaps=";
  const std::size_t at = all.find(key);
  if (at == std::string::npos) return false;
  std::stringstream list(all.substr(at + key.size(), all.find(':', at) - at - key.size()));
  for (std::string item; std::getline(list, item, ',');)
    if (item == "-" + feature) return true;
  return false;
}

TEST(CpuLanes, FollowGlibcTunables) {
  if (!tunables_switch_off("AVX")) GTEST_SKIP() << "GLIBC_TUNABLES does not switch AVX off";
  EXPECT_FALSE(cpu_runs_avx());
  EXPECT_FALSE(cpu_runs_avx2());  // AVX2's lanes need AVX's registers
}

}  // namespace
}  // namespace sidestep
