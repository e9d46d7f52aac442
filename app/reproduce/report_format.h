#pragma once
// How the report writes numbers: one function per kind, so a table cell and the
// sentence that cites it print the same digits. NaN prints as "-".
#include <sstream>
#include <string>

namespace sidestep::app::repro {

std::string fixed(double v, int decimals);       // 12.35
std::string signed_fixed(double v, int decimals);  // +1.04, -0.20; 0.00 for exactly 0
std::string general(double v);                   // shortest exact form: 0.01, 200, -4
std::string percent(double fraction);            // 0.1234 -> "12.3 %"
std::string seconds(double s);                   // "1.09 s"
std::string metres(double m);                    // "0.996 m"
std::string point(double x, double y);           // "(22.6, 11.0) m"
std::string p_value(double p);                   // "0.62", "0.0021", "< 0.0001"

// A figure: the image, then its caption in italics.
void figure(std::ostringstream& md, const std::string& file, const std::string& caption);

}  // namespace sidestep::app::repro
