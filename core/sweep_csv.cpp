#include "sweep_csv.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <map>
#include <sstream>

namespace sidestep {

namespace {

constexpr const char* kAircraftColumns[] = {
    "start_x",         "start_y",          "target_x",         "target_y", "flight_filter",
    "flight_opinion",  "blocking_filter",  "blocking_opinion", "saving"};
constexpr const char* kMagic = "# sidestep sweep";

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

// Header values stay on their line: backslash, newline and carriage return escaped.
std::string escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '\\') out += "\\\\";
    else if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else out += c;
  }
  return out;
}

std::string unescaped(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '\\' || i + 1 == s.size()) {
      out += s[i];
      continue;
    }
    const char c = s[++i];
    out += c == 'n' ? '\n' : c == 'r' ? '\r' : c;
  }
  return out;
}

struct CsvError {
  std::string message;
};

// A whole decimal integer in [min, max] (no sign, blanks or exponent), or nullopt.
template <class T>
std::optional<T> whole_number(const std::string& t, T min, T max) {
  T v{};
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || t[0] == '-' || t[0] == '+' || ec != std::errc{} || ptr != t.data() + t.size() ||
      v < min || v > max)
    return std::nullopt;
  return v;
}

// "# key: value" lines into the header; throws CsvError naming the line.
ShardHeader read_header(const std::vector<std::string>& lines, std::size_t& next,
                        const std::string& source) {
  if (lines.empty() || lines[0] != kMagic)
    throw CsvError{source + ":1: expected the line '" + kMagic +
                   "' (not a CSV of sidestep sweep --csv?)"};
  ShardHeader h;
  std::map<std::string, int> seen;
  next = 1;
  for (; next < lines.size() && lines[next].rfind("# ", 0) == 0; ++next) {
    const std::string& line = lines[next];
    const std::string where = source + ":" + std::to_string(next + 1) + ": ";
    const auto colon = line.find(": ");
    if (colon == std::string::npos) throw CsvError{where + "expected '# key: value'"};
    const std::string key = line.substr(2, colon - 2), value = unescaped(line.substr(colon + 2));
    if (key != "set" && seen[key]++) throw CsvError{where + key + ": given twice"};
    auto bad = [&](const char* what) { return CsvError{where + key + ": expected " + what}; };
    if (key == "spec") {
      h.spec = value;
    } else if (key == "spec_hash") {  // text_hash's 16 lowercase hex digits, nothing else
      if (value.size() != 16 || value.find_first_not_of("0123456789abcdef") != std::string::npos)
        throw bad("16 hexadecimal digits (text_hash of the spec)");
      h.spec_hash = value;
    } else if (key == "set") {
      h.sets.push_back(value);
    } else if (key == "seed") {
      const auto v = whole_number<unsigned long long>(value, 0, ~0ULL);
      if (!v) throw bad("a non-negative integer");
      h.seed = *v;
    } else if (key == "runs") {
      const auto v = whole_number<std::int64_t>(value, 1, INT64_MAX);
      if (!v) throw bad("a positive integer");
      h.runs = *v;
    } else if (key == "shard") {
      const auto slash = value.find('/');
      const auto k = whole_number<int>(value.substr(0, slash), 1, kMaxShards);
      const auto n = slash == std::string::npos
                         ? std::nullopt
                         : whole_number<int>(value.substr(slash + 1), 1, kMaxShards);
      if (!k || !n || *k > *n) throw bad("K/N with 1 <= K <= N");
      h.shard = *k, h.shards = *n;
    } else {
      throw CsvError{where + key + ": unknown header key"};
    }
  }
  for (const char* key : {"spec_hash", "seed", "runs", "shard"})
    if (!seen.count(key))
      throw CsvError{source + ": header line '# " + key + ": ...' is missing (truncated?)"};
  return h;
}

}  // namespace

std::string text_hash(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) h = (h ^ c) * 0x100000001b3ULL;
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

void write_sweep_csv(std::ostream& out, const ShardHeader& h,
                     const std::vector<RunRecord>& records, std::size_t aircraft_count) {
  out << kMagic << "\n# spec: " << escaped(h.spec) << "\n# spec_hash: " << h.spec_hash << "\n";
  for (const std::string& s : h.sets) out << "# set: " << escaped(s) << "\n";
  out << "# seed: " << h.seed << "\n# runs: " << h.runs << "\n# shard: " << h.shard << "/"
      << h.shards << "\n";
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
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  try {
    if (text.empty()) throw CsvError{source_name + ": empty file (expected a sweep CSV)"};
    if (text.back() != '\n')
      throw CsvError{source_name + ": the last line is cut short (a truncated file?)"};
    std::vector<std::string> lines;
    std::stringstream ss(text);
    for (std::string line; std::getline(ss, line);) lines.push_back(line);
    std::size_t at = 0;
    out.header = read_header(lines, at, source_name);
    if (at == lines.size()) throw CsvError{source_name + ": no column names (truncated?)"};
    const std::vector<std::string> header = split(lines[at]);
    const int header_line = static_cast<int>(at) + 1;
    std::map<std::string, std::size_t> column;
    for (std::size_t c = 0; c < header.size(); ++c) column[header[c]] = c;
    while (column.count(aircraft_prefix(out.aircraft_count) + "start_x")) ++out.aircraft_count;
    int line_no = header_line;
    auto fail = [&](const std::string& name, const std::string& what) {
      return CsvError{source_name + ":" + std::to_string(line_no) + ": " + name + ": " + what};
    };
    auto index = [&](const std::string& name) {
      const auto it = column.find(name);
      if (it == column.end())
        throw CsvError{source_name + ":" + std::to_string(header_line) + ": " + name +
                       ": missing column (not a sweep CSV?)"};
      return it->second;
    };
    if (out.aircraft_count == 0) index("a0_start_x");
    std::vector<std::string> cells;
    auto number = [&](const std::string& name) {
      const std::string& t = cells[index(name)];
      if (t.empty()) return std::nan("");
      char* end = nullptr;
      const double v = std::strtod(t.c_str(), &end);
      if (end != t.c_str() + t.size()) throw fail(name, "expected a number, got '" + t + "'");
      return v;
    };
    auto integer = [&](const std::string& name) {
      const std::string& t = cells[index(name)];
      const auto v = whole_number<std::int64_t>(t, 0, INT64_MAX);
      if (!v) throw fail(name, "expected a non-negative integer, got '" + t + "'");
      return *v;
    };
    const RunBlock block = shard_block(out.header.runs, out.header.shard, out.header.shards);
    std::int64_t expected = block.first;
    for (std::size_t k = at + 1; k < lines.size(); ++k) {
      line_no = static_cast<int>(k) + 1;
      if (lines[k].empty()) continue;
      cells = split(lines[k]);
      if (cells.size() != header.size())
        throw CsvError{source_name + ":" + std::to_string(line_no) + ": expected " +
                       std::to_string(header.size()) + " columns, got " +
                       std::to_string(cells.size())};
      RunRecord r;
      r.run = integer("run");
      if (r.run != expected)
        throw fail("run", "expected run " + std::to_string(expected) + " (shard " +
                              std::to_string(out.header.shard) + "/" +
                              std::to_string(out.header.shards) + " holds runs " +
                              std::to_string(block.first) + " to " +
                              std::to_string(block.last - 1) + ")");
      ++expected;
      const auto sweep_seed = whole_number<unsigned long long>(cells[index("sweep_seed")], 0, ~0ULL);
      if (!sweep_seed || *sweep_seed != out.header.seed)
        throw fail("sweep_seed", "expected the header's seed " + std::to_string(out.header.seed));
      r.sweep_seed = *sweep_seed;
      const auto seed = whole_number<unsigned long long>(cells[index("seed")], 0, ~0ULL);
      if (!seed || *seed != run_seed(r.sweep_seed, r.run))
        throw fail("seed", "is not the seed of run " + std::to_string(r.run) + " of this sweep");
      r.seed = *seed;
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
      r.violations_filter = integer("violations_filter");
      r.violations_opinion = integer("violations_opinion");
      out.records.push_back(std::move(r));
    }
    if (expected != block.last)
      throw CsvError{source_name + ": holds " + std::to_string(expected - block.first) +
                     " runs, but shard " + std::to_string(out.header.shard) + "/" +
                     std::to_string(out.header.shards) + " of " + std::to_string(out.header.runs) +
                     " runs has " + std::to_string(block.last - block.first) + " (truncated?)"};
  } catch (const CsvError& e) {
    out.error = e.message;
  }
  return out;
}

}  // namespace sidestep
