#pragma once
// Bounds on TOML text checked before toml++ parses it: toml++ recurses once per part
// of a dotted key, so a key of 50,000 parts overflows the stack (SIGSEGV); and toml++
// 3.3 assumes a table header starts with a key ("[}" fails its assertion, and is
// undefined behaviour where assertions are off).
#include <cstddef>
#include <string>
#include <string_view>

namespace sidestep {

inline constexpr std::size_t kMaxTomlBytes = 64u << 20;  // 64 MiB: a 500k-aircraft list
inline constexpr std::size_t kMaxKeyParts = 64;          // parts of one dotted key

// "" if text is within the bounds, else "SOURCE:LINE: what" (no line for the size).
std::string toml_bound_problem(std::string_view text, const std::string& source_name);

}  // namespace sidestep
