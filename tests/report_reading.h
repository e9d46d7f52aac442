#pragma once
// Reading a generated REPORT.md back in tests: its lines and its table rows.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace sidestep::report_reading {

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The cells of the first table row whose first cell is `label` (empty if none).
inline std::vector<std::string> table_row(const std::string& text, const std::string& label) {
  for (const std::string& line : lines_of(text))
    if (line.rfind("| " + label + " |", 0) == 0) {
      std::vector<std::string> cells;
      std::string cell;
      std::istringstream in(line.substr(1));
      while (std::getline(in, cell, '|')) cells.push_back(cell.size() >= 2 ? cell.substr(1, cell.size() - 2) : cell);
      return cells;
    }
  return {};
}

// "46 / 51" -> "46 anticlockwise / 51 clockwise".
inline std::string swap_words(const std::string& cell) {
  const std::size_t slash = cell.find(" / ");
  return cell.substr(0, slash) + " anticlockwise / " + cell.substr(slash + 3) + " clockwise";
}

// The sentences that cite a table cite its cells digit for digit.
inline void expect_prose_cites_its_tables(const std::string& text) {
  using ::testing::HasSubstr;
  const std::vector<std::string> longest = table_row(text, "longest blocking with opinions");
  ASSERT_EQ(longest.size(), 2u) << text;
  EXPECT_THAT(text, HasSubstr("The longest blocking with opinions, " + longest[1] + ", is"));
  EXPECT_THAT(text, HasSubstr("the longest spell is " + longest[1] + ","));
  const std::vector<std::string> swaps = table_row(text, "anticlockwise / clockwise swaps");
  ASSERT_EQ(swaps.size(), 2u);
  EXPECT_THAT(text, HasSubstr("Swaps: " + swap_words(swaps[1])));
  EXPECT_THAT(text, HasSubstr("Ours: " + swap_words(swaps[1])));
  const std::vector<std::string> blocking = table_row(text, "longest blocking");
  ASSERT_GE(blocking.size(), 3u);
  EXPECT_THAT(text, HasSubstr("(here for " + blocking[1] + ")"));
  EXPECT_THAT(text, HasSubstr("(the longest blocking " + blocking[1] + ")"));
  const std::vector<std::string> a1 = table_row(text, "A1 flight time"), a2 = table_row(text, "A2 flight time");
  ASSERT_EQ(a1.size(), 5u);
  ASSERT_EQ(a2.size(), 5u);
  EXPECT_THAT(text, HasSubstr("our savings (A1 " + a1[3] + ", A2 " + a2[3] + ")"));
  // The first sweep row after the paper's is the one the prose compares.
  const std::vector<std::string> lines = lines_of(text);
  std::string first_sweep;
  for (std::size_t i = 0; i + 1 < lines.size() && first_sweep.empty(); ++i)
    if (lines[i].rfind("| paper | ", 0) == 0) first_sweep = lines[i + 1].substr(2, lines[i + 1].find(" |") - 2);
  const std::vector<std::string> sweep = table_row(text, first_sweep);
  ASSERT_EQ(sweep.size(), 9u) << first_sweep;
  EXPECT_THAT(text, HasSubstr("our mean saving, " + sweep[2] + " (" + first_sweep + ")"));
  // The biased encounter: the side claim follows the signs in the table.
  const std::vector<std::string> side = table_row(text, "A1's strongest opinion (its sign: the side)");
  ASSERT_EQ(side.size(), 3u);
  auto sign = [](const std::string& cell) { return cell[0] == '-' ? -1 : cell[0] == '+' ? 1 : 0; };
  EXPECT_THAT(text, HasSubstr(sign(side[1]) * sign(side[2]) < 0 ? "it passes on the other side"
                                                                 : "it passes on the same side"));
}

}  // namespace sidestep::report_reading
