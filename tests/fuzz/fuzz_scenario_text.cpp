// libFuzzer entry point: sidestep::fuzz::scenario_text (tests/fuzz/fuzz_inputs.h).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_inputs.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sidestep::fuzz::scenario_text(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
