#pragma once
// A TOML number as a double. toml++'s value<double>() refuses an integer that a
// double cannot hold exactly (9007199254740993): this rounds it to the nearest double.
#include <optional>
#include <toml++/toml.h>

namespace sidestep {

// The number, or nullopt if the node is no integer or float.
inline std::optional<double> toml_number(const toml::node& n) {
  if (const auto* i = n.as_integer()) return static_cast<double>(i->get());
  if (const auto* f = n.as_floating_point()) return f->get();
  return std::nullopt;
}

}  // namespace sidestep
