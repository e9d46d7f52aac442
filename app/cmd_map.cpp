// sidestep map SCENARIO --x KEY=FROM:TO:N --y KEY=FROM:TO:N: heat maps of blocking and saving.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <thread>

#include "commands.h"
#include "core/scenario_io.h"
#include "map_run.h"
#include "options.h"
#include "output_files.h"
#include "output_note.h"

namespace sidestep::app {

namespace {

namespace fs = std::filesystem;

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
                           ('-': standard output)
  --max-work N             accept up to N aircraft-steps (default 1e10;
                           docs/reliability.md)
  --threads T              worker threads (default: the number of cores)
  --quiet                  no text on stdout, no "wrote" lines on stderr
  --help                   this text

Each file written is named on stderr as "sidestep map: wrote FILE ...".
)";

}  // namespace

int map_command(const Args& args) {
  try {
    const Options opt(args, {"--help", "--quiet"}, {"--x", "--y", "--csv", "--threads", "--max-work"}, {"--set", "--png"});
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
    std::vector<std::string> metrics;  // of the --png outputs, in order
    std::vector<OutputPath> paths;
    for (const std::string& p : opt.values("--png")) {
      const auto eq = p.find('=');
      const std::string metric = p.substr(0, eq);
      if (eq == std::string::npos || std::find(kMapMetrics.begin(), kMapMetrics.end(), metric) == kMapMetrics.end())
        throw UsageError{"--png " + p + ": expected METRIC=FILE with METRIC one of blocking, "
                         "opinion_blocking, saving, min_separation, min_separation_filter"};
      const std::string file = p.substr(eq + 1);
      if (file != "-" && fs::path(file).extension() != ".png")
        throw UsageError{"--png " + p + ": the file name must end in .png (the heat map is a PNG)"};
      metrics.push_back(metric);
      paths.push_back({"--png " + metric, file, true});
    }
    if (const auto csv = opt.value("--csv")) paths.push_back({"--csv", *csv});
    if (paths.empty()) throw UsageError{"give --png and/or --csv"};
    check_output_paths(paths);
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const int threads = thread_count(opt, cores);
    chart::Font font;
    if (!metrics.empty()) {
      font = chart::Font::load(chart::default_font_path(), error);
      if (!error.empty()) throw UsageError{error};
    }
    const WorkLimits limits = work_limits(max_work(opt));
    // Work and outputs are checked before any cell is flown.
    const ScenarioLoad base =
        load_scenario_file(opt.positionals()[0], opt.values("--set"), {}, limits.aircraft_steps);
    if (!base.ok()) throw UsageError{base.error};
    const double cells = static_cast<double>(x.count) * y.count;
    if (const std::string e = flights_over_limit(base.scenario, 2 * cells, limits); !e.empty())
      throw UsageError{e};
    OutputFiles outputs(paths);
    const MapResult m = compute_map(opt.positionals()[0], x, y, opt.values("--set"), threads);
    const bool quiet = opt.has("--quiet");
    for (std::size_t k = 0; k < metrics.size(); ++k) {
      const std::string bytes = chart::png_bytes(chart::draw_heat_map(map_chart(m, metrics[k]), font));
      if (bytes.empty()) throw UsageError{paths[k].path + ": cannot encode the PNG"};
      outputs.stream(k) << bytes;
    }
    if (opt.has("--csv")) write_map_csv(outputs.stream(paths.size() - 1), m);
    outputs.commit();
    for (std::size_t k = 0; k < paths.size(); ++k)
      note_written("map", paths[k].path, k < metrics.size() ? "heat map of " + metrics[k] : "one row per cell", quiet);
    if (!outputs.any_to_stdout() && !quiet)
      std::printf("map of %d x %d cells (%d simulations)\n", x.count, y.count, 2 * x.count * y.count);
    return 0;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "sidestep map: %s\n", e.message.c_str());
    return 2;
  }
}

}  // namespace sidestep::app
