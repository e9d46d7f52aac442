#pragma once
// A number printed with a printf format, "-" for NaN (no value): the tables of the
// crowd benchmark and of the reproduction report.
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

}  // namespace sidestep
