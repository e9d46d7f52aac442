#include "sweep_csv.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

namespace sidestep {

namespace {

constexpr const char* kAircraftColumns[] = {
    "start_x",         "start_y",          "target_x",         "target_y", "flight_filter",
    "flight_opinion",  "blocking_filter",  "blocking_opinion", "saving"};

std::string exact(double v) {
  if (std::isnan(v)) return "";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// "a3_": the prefix of aircraft 3's columns (built with += to dodge a GCC 12
// -Wrestrict false positive on "a" + std::to_string(i)).
std::string aircraft_prefix(std::size_t i) {
  std::string p = "a";
  p += std::to_string(i);
  p += '_';
  return p;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

struct CsvError {
  std::string message;
};

}  // namespace

void write_sweep_csv(std::ostream& out, const std::vector<RunRecord>& records,
                     std::size_t aircraft_count) {
  out << "run,sweep_seed,seed";
  for (std::size_t i = 0; i < aircraft_count; ++i)
    for (const char* c : kAircraftColumns) out << ",a" << i << "_" << c;
  out << ",min_sep_filter,min_sep_opinion,violations_filter,violations_opinion,"
         "blocked_filter,blocked_opinion\n";
  for (const RunRecord& r : records) {
    out << r.run << "," << r.sweep_seed << "," << r.seed;
    for (const AircraftOutcome& a : r.aircraft)
      out << "," << exact(a.start[0]) << "," << exact(a.start[1]) << "," << exact(a.target[0])
          << "," << exact(a.target[1]) << "," << exact(a.flight_filter) << ","
          << exact(a.flight_opinion) << "," << exact(a.blocking_filter) << ","
          << exact(a.blocking_opinion) << "," << exact(saving(a));
    out << "," << exact(r.min_sep_filter) << "," << exact(r.min_sep_opinion) << ","
        << r.violations_filter << "," << r.violations_opinion << "," << blocked_filter(r) << ","
        << blocked_opinion(r) << "\n";
  }
}

SweepCsvLoad read_sweep_csv(std::istream& in, const std::string& source_name) {
  SweepCsvLoad out;
  std::string line;
  if (!std::getline(in, line)) {
    out.error = source_name + ": empty file (expected a sweep CSV header)";
    return out;
  }
  const std::vector<std::string> header = split(line);
  std::map<std::string, std::size_t> column;
  for (std::size_t c = 0; c < header.size(); ++c) column[header[c]] = c;
  while (column.count(aircraft_prefix(out.aircraft_count) + "start_x"))
    ++out.aircraft_count;
  int line_no = 1;
  try {
    auto index = [&](const std::string& name) {
      const auto it = column.find(name);
      if (it == column.end())
        throw CsvError{source_name + ":1: " + name + ": missing column (not a sweep CSV?)"};
      return it->second;
    };
    if (out.aircraft_count == 0) index("a0_start_x");
    std::vector<std::string> cells;
    auto text = [&](const std::string& name) -> const std::string& {
      return cells[index(name)];
    };
    auto number = [&](const std::string& name) {
      const std::string& t = text(name);
      if (t.empty()) return std::nan("");
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(t.c_str(), &end);
      if (end != t.c_str() + t.size())
        throw CsvError{source_name + ":" + std::to_string(line_no) + ": " + name +
                       ": expected a number, got '" + t + "'"};
      return v;
    };
    auto integer = [&](const std::string& name) {
      const std::string& t = text(name);
      char* end = nullptr;
      const unsigned long long v = std::strtoull(t.c_str(), &end, 10);
      if (t.empty() || end != t.c_str() + t.size())
        throw CsvError{source_name + ":" + std::to_string(line_no) + ": " + name +
                       ": expected a non-negative integer, got '" + t + "'"};
      return v;
    };
    while (std::getline(in, line)) {
      ++line_no;
      if (line.empty()) continue;
      cells = split(line);
      if (cells.size() != header.size())
        throw CsvError{source_name + ":" + std::to_string(line_no) + ": expected " +
                       std::to_string(header.size()) + " columns, got " +
                       std::to_string(cells.size())};
      RunRecord r;
      r.run = static_cast<std::int64_t>(integer("run"));
      r.sweep_seed = integer("sweep_seed");
      r.seed = integer("seed");
      for (std::size_t i = 0; i < out.aircraft_count; ++i) {
        const std::string p = aircraft_prefix(i);
        AircraftOutcome a;
        a.start = {number(p + "start_x"), number(p + "start_y")};
        a.target = {number(p + "target_x"), number(p + "target_y")};
        a.flight_filter = number(p + "flight_filter");
        a.flight_opinion = number(p + "flight_opinion");
        a.blocking_filter = number(p + "blocking_filter");
        a.blocking_opinion = number(p + "blocking_opinion");
        r.aircraft.push_back(a);
      }
      r.min_sep_filter = number("min_sep_filter");
      r.min_sep_opinion = number("min_sep_opinion");
      r.violations_filter = static_cast<std::int64_t>(integer("violations_filter"));
      r.violations_opinion = static_cast<std::int64_t>(integer("violations_opinion"));
      out.records.push_back(std::move(r));
    }
  } catch (const CsvError& e) {
    out.error = e.message;
  }
  return out;
}

}  // namespace sidestep
