#include "report_format.h"

#include <cmath>
#include <cstdio>

#include "core/printed.h"

namespace sidestep::app::repro {

std::string fixed(double v, int decimals) {
  if (std::isnan(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string signed_fixed(double v, int decimals) {
  if (std::isnan(v)) return "-";
  if (v == 0.0) return fixed(0.0, decimals);  // exactly zero: no sign to show
  char buf[64];
  std::snprintf(buf, sizeof buf, "%+.*f", decimals, v);
  return buf;
}

std::string general(double v) { return printed("%.6g", v); }
std::string percent(double fraction) { return std::isnan(fraction) ? "-" : fixed(100.0 * fraction, 1) + " %"; }
std::string seconds(double s) { return std::isnan(s) ? "-" : fixed(s, 2) + " s"; }
std::string metres(double m) { return std::isnan(m) ? "-" : fixed(m, 3) + " m"; }
std::string point(double x, double y) {
  std::string s = "(";  // appended, not "(" + ...: GCC 12 warns falsely (-Wrestrict) on that
  s += fixed(x, 1), s += ", ", s += fixed(y, 1), s += ") m";
  return s;
}

std::string p_value(double p) {
  if (std::isnan(p)) return "-";
  if (p < 1e-4) return "< 0.0001";
  return p >= 0.01 ? fixed(p, 2) : printed("%.2g", p);
}

void figure(std::ostringstream& md, const std::string& file, const std::string& caption) {
  md << "\n![" << caption << "](" << file << ")\n\n*" << caption << "*\n";
}

}  // namespace sidestep::app::repro
