// sidestep map SCENARIO --x KEY=FROM:TO:N --y KEY=FROM:TO:N: heat maps of blocking and saving.
#include <algorithm>
#include <cstdio>
#include <sstream>
#include <thread>

#include "commands.h"
#include "core/scenario_io.h"
#include "map_run.h"
#include "options.h"
#include "output_note.h"

namespace sidestep::app {

namespace {

constexpr const char* kHelp = R"(usage: sidestep map SCENARIO --x KEY=FROM:TO:N --y KEY=FROM:TO:N [options]

Flies the scenario once per cell of a grid over two values, filter only and
with opinions (same noise seed), and maps where blocking happens and where the
opinions save flight time. KEY is any --set key (opinion.other_weight, opinion.k1,
model.cbf_alpha, ...) or a coordinate aircraft.N.start_x / start_y / target_x /
target_y (m).

examples:
  sidestep map scenarios/blocking.toml --x aircraft.1.target_x=0:24:25 \
      --y aircraft.1.target_y=-8:16:25 --png blocking=blocking.png --png saving=saving.png
  sidestep map scenarios/blocking.toml --x opinion.other_weight=0.5:8:16 \
      --y opinion.k1=0.25:8:16 --png saving=gains.png --csv gains.csv

options:
  --x KEY=FROM:TO:N, --y KEY=FROM:TO:N   the two axes (N values each, 2..1000)
  --set SECTION.KEY=VALUE  override a scenario value (repeatable)
  --png METRIC=FILE        a heat map (repeatable); METRIC is blocking (filter-only
                           blocking time, s), opinion_blocking, saving (% flight
                           time saved), min_separation (with opinions, m) or
                           min_separation_filter
  --csv FILE               one row per cell with every metric and flight time
  --threads T              worker threads (default: the number of cores)
  --quiet                  no text on stdout, no "wrote" lines on stderr
  --help                   this text

Each file written is named on stderr as "sidestep map: wrote FILE ...".
)";

}  // namespace

int map_command(const Args& args) {
  try {
    const Options opt(args, {"--help", "--quiet"}, {"--x", "--y", "--csv", "--threads"}, {"--set", "--png"});
    if (opt.has("--help")) {
      std::fputs(kHelp, stdout);
      return 0;
    }
    if (opt.positionals().size() != 1) throw UsageError{"expected one scenario file (sidestep map --help)"};
    if (!opt.has("--x") || !opt.has("--y")) throw UsageError{"give both --x and --y"};
    std::string error;
    const GridAxis x = parse_grid_axis(*opt.value("--x"), error);
    if (!error.empty()) throw UsageError{"--x " + error};
    const GridAxis y = parse_grid_axis(*opt.value("--y"), error);
    if (!error.empty()) throw UsageError{"--y " + error};
    if (same_axis_key(x.key, y.key))
      throw UsageError{"--x and --y both vary " + x.key + " (give two different keys)"};
    std::vector<std::pair<std::string, std::string>> pngs;
    for (const std::string& p : opt.values("--png")) {
      const auto eq = p.find('=');
      const std::string metric = p.substr(0, eq);
      if (eq == std::string::npos || std::find(kMapMetrics.begin(), kMapMetrics.end(), metric) == kMapMetrics.end())
        throw UsageError{"--png " + p + ": expected METRIC=FILE with METRIC one of blocking, "
                         "opinion_blocking, saving, min_separation, min_separation_filter"};
      pngs.emplace_back(metric, p.substr(eq + 1));
    }
    if (pngs.empty() && !opt.has("--csv")) throw UsageError{"give --png and/or --csv"};
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const int threads = static_cast<int>(opt.integer("--threads", 1).value_or(cores));
    chart::Font font;
    if (!pngs.empty()) {
      font = chart::Font::load(chart::default_font_path(), error);
      if (!error.empty()) throw UsageError{error};
    }
    const MapResult m = compute_map(opt.positionals()[0], x, y, opt.values("--set"), threads);
    const bool quiet = opt.has("--quiet");
    for (const auto& [metric, file] : pngs) {
      if (const std::string e = chart::write_png(file, chart::draw_heat_map(map_chart(m, metric), font)); !e.empty())
        throw UsageError{e};
      note_written("map", file, "heat map of " + metric, quiet);
    }
    if (const auto csv = opt.value("--csv")) {
      std::ostringstream text;
      write_map_csv(text, m);
      if (const std::string e = write_file_atomically(*csv, text.str()); !e.empty()) throw UsageError{e};
      note_written("map", *csv, "one row per cell", quiet);
    }
    if (!quiet)
      std::printf("map of %d x %d cells (%d simulations)\n", x.count, y.count, 2 * x.count * y.count);
    return 0;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "sidestep map: %s\n", e.message.c_str());
    return 2;
  }
}

}  // namespace sidestep::app
