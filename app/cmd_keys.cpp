// sidestep keys: every scenario key with its unit, default, rule and meaning.
#include <cstdio>
#include <fstream>
#include <sstream>

#include "commands.h"
#include "core/param_doc.h"
#include "core/scenario_io.h"
#include "options.h"
#include "output_note.h"

namespace sidestep::app {

namespace {

constexpr const char* kHelp = R"(usage: sidestep keys [--markdown] [--update FILE]

Lists every key of a scenario file (top level, [sim], [model], [opinion] and
[[aircraft]]) with its unit, default, rule and meaning, from the one table of
parameters (core/params.h). Each is a --set key: SECTION.KEY=VALUE, or
aircraft.N.KEY=VALUE and aircraft.N.start_x / start_y / target_x / target_y.

options:
  --markdown     the key table of docs/scenario-format.md
  --update FILE  replace the generated key table in FILE (between its marker lines)
  --quiet        no "wrote" line on stderr
  --help         this text
)";

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError{path + ": cannot open"};
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

}  // namespace

int keys_command(const Args& args) {
  try {
    const Options opt(args, {"--help", "--markdown", "--quiet"}, {"--update"});
    if (opt.has("--help")) {
      std::fputs(kHelp, stdout);
      return 0;
    }
    if (!opt.positionals().empty()) throw UsageError{"takes no positional arguments"};
    if (const auto file = opt.value("--update")) {
      const auto updated = with_generated_part(read_text(*file), params_markdown());
      if (!updated) throw UsageError{*file + ": no generated key table (its marker lines are missing)"};
      if (const std::string e = write_file_atomically(*file, *updated); !e.empty()) throw UsageError{e};
      note_written("keys", *file, "its generated key table", opt.has("--quiet"));
      return 0;
    }
    std::fputs((opt.has("--markdown") ? params_markdown() : params_listing()).c_str(), stdout);
    return 0;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "sidestep keys: %s\n", e.message.c_str());
    return 2;
  }
}

}  // namespace sidestep::app
