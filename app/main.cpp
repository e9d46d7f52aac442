// sidestep: the headless command line.
#include <cstdio>
#include <cstring>
#include <new>
#include <string>

#include "commands.h"
#include "core/temp_files.h"
#include "keep_freed_memory.h"

namespace {

struct Command {
  const char* name;
  int (*handler)(const sidestep::app::Args&);
  const char* summary;
};

constexpr Command kCommands[] = {
    {"run", sidestep::app::run_command, "simulate a scenario and summarise it"},
    {"render", sidestep::app::render_command, "draw a scenario: .mp4 video, .png frame or figure"},
    {"sweep", sidestep::app::sweep_command, "Monte Carlo encounters, filter only vs opinions"},
    {"merge", sidestep::app::merge_command, "join the CSV files of sharded sweeps"},
    {"map", sidestep::app::map_command, "heat maps of blocking and saving over two values"},
    {"reproduce", sidestep::app::reproduce_command, "rerun the paper's experiments, write a report"},
    {"bifurcation", sidestep::app::bifurcation_command, "equilibria of the opinion dynamics vs attention"},
    {"crowds", sidestep::app::crowds_command, "the conflict benchmark set: rings, streams, dense airspace"},
    {"inspect", sidestep::app::inspect_command, "one aircraft step by step: its neighbours' arcs, free headings"},
    {"bench", sidestep::app::bench_command, "time the step on a dense crowd"},
    {"keys", sidestep::app::keys_command, "every scenario key: unit, default, rule, meaning"},
};

void usage(std::FILE* to) {
  std::fprintf(to,
               "sidestep %s: opinion-guided safety filters for airplane encounters\n\n"
               "usage: sidestep COMMAND [options]   (sidestep help COMMAND for more)\n\n"
               "commands:\n",
               SIDESTEP_VERSION);
  for (const Command& c : kCommands) std::fprintf(to, "  %-13s %s\n", c.name, c.summary);
}

}  // namespace

int main(int argc, char** argv) {
  sidestep::app::keep_freed_memory_mapped();
  sidestep::remove_temps_on_signals();  // no OUT.tmp.PID left behind by Ctrl-C or a timeout
  if (argc < 2) {
    usage(stderr);
    return 2;
  }
  const std::string first = argv[1];
  if (first == "help" && argc > 2) {  // sidestep help CMD = sidestep CMD --help
    for (const Command& c : kCommands)
      if (argv[2] == std::string(c.name)) return c.handler({"--help"});
    std::fprintf(stderr, "sidestep help: unknown command '%s'\n\n", argv[2]);
    usage(stderr);
    return 2;
  }
  if (first == "--help" || first == "-h" || first == "help") {
    usage(stdout);
    return 0;
  }
  if (first == "--version") {
    std::printf("sidestep %s\n", SIDESTEP_VERSION);
    return 0;
  }
  for (const Command& c : kCommands) {
    if (first != c.name) continue;
    try {
      return c.handler(sidestep::app::Args(argv + 2, argv + argc));
    } catch (const std::bad_alloc&) {  // a last resort: the limits should refuse first
      std::fprintf(stderr, "sidestep %s: out of memory (docs/reliability.md, \"Limits\")\n", c.name);
      return 2;
    }
  }
  std::fprintf(stderr, "sidestep: unknown command '%s'\n\n", first.c_str());
  usage(stderr);
  return 2;
}
