#include "toml_bounds.h"

namespace sidestep {

namespace {

bool bare_key_char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
         c == '_' || c == '-';
}

bool blank(char c) { return c == ' ' || c == '\t'; }

// Whether the table header opening at text[i] (a '[' outside any value) starts with
// what toml++ reads as a key: a bare key character, a quote, or ']' (its own error).
bool header_starts_with_key(std::string_view text, std::size_t i) {
  const std::size_t n = text.size();
  ++i;
  while (i < n && blank(text[i])) ++i;
  if (i < n && text[i] == '[') ++i;  // [[array of tables]]
  while (i < n && blank(text[i])) ++i;
  return i == n || bare_key_char(text[i]) || text[i] == '"' || text[i] == '\'' || text[i] == ']';
}

}  // namespace

// A light scan, not a parser: comments and strings (basic, literal, multi-line) are
// skipped; a run of bare words, strings, blanks and dots is counted as one dotted
// key. A float such as 1.5 is a run with one dot, so values never come near the bound.
// A '[' first on its line outside any array opens a table header.
std::string toml_bound_problem(std::string_view text, const std::string& source_name) {
  if (text.size() > kMaxTomlBytes)
    return source_name + ": the file is larger than " + std::to_string(kMaxTomlBytes >> 20) +
           " MiB";
  std::size_t line = 1, dots = 0;
  long depth = 0;          // open '[' of arrays and headers
  bool line_start = true;  // nothing but blanks so far on this line
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n; ++i) {
    const char c = text[i];
    if (c == '[' && depth == 0 && line_start && !header_starts_with_key(text, i))
      return source_name + ":" + std::to_string(line) +
             ": a table header must start with a key (a bare word or a quoted string)";
    if (c == '[') ++depth;
    if (c == ']') depth = depth > 0 ? depth - 1 : 0;
    line_start = c == '\n' || (line_start && blank(c));
    if (c == '\n') {
      ++line, dots = 0;
    } else if (c == '#') {
      while (i + 1 < n && text[i + 1] != '\n') ++i;
    } else if (c == '"' || c == '\'') {
      const bool multi = text.substr(i, 3) == std::string_view(c == '"' ? "\"\"\"" : "'''");
      const std::string_view close = multi ? text.substr(i, 3) : text.substr(i, 1);
      i += close.size();
      for (; i < n; ++i) {
        if (text[i] == '\n') ++line;
        if (c == '"' && text[i] == '\\') {  // an escape: skip the next character
          if (i + 1 < n && text[i + 1] == '\n') ++line;
          ++i;
          continue;
        }
        if (text.substr(i, close.size()) == close) break;
      }
      if (multi) i += 2;
      while (multi && i + 1 < n && text[i + 1] == c) ++i;  // """a"""" ends with a quote
    } else if (c == '.') {
      if (++dots > kMaxKeyParts)
        return source_name + ":" + std::to_string(line) + ": a dotted key of more than " +
               std::to_string(kMaxKeyParts) + " parts";
    } else if (!bare_key_char(c) && c != ' ' && c != '\t') {
      dots = 0;
    }
  }
  return "";
}

}  // namespace sidestep
