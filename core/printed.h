#pragma once
// Numbers as text: with a printf format, "-" for NaN (no value), for the tables of the
// crowd benchmark and of the reproduction report; or the shortest text that reads back
// to the same double (0.5, 1e-06), for messages and the parameter table.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

namespace sidestep {

inline std::string printed(const char* format, double v) {
  if (std::isnan(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

inline std::string shortest(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

}  // namespace sidestep
