// sidestep inspect SCENARIO: one aircraft step by step, with its neighbours' arcs.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "core/inspect.h"
#include "core/run.h"
#include "core/scenario_io.h"
#include "options.h"
#include "output_files.h"
#include "output_note.h"
#include "progress_bar.h"
#include "run_progress.h"
#include "scenario_options.h"

namespace sidestep::app {

namespace {

constexpr const char* kHelp = R"(usage: sidestep inspect SCENARIO (--aircraft A [--time T] | --longest) [options]

Fly the scenario and print, for each step of a window, what one aircraft saw and
decided: its mode (Def. 1), desired, nominal and safe headings, the opinion that
steered it, the headings its unsafe arcs leave free, and for every neighbour the
pair found (nearest first) the distance, bearing, the arc's half-width, whether
the arc covers the desired heading, the line of sight's rate beta_dot, whether
the pair blocks (covers with |beta_dot| < model.blocking_rate_eps), the
neighbour's heading and the aircraft's opinion z, estimate zhat and attention u
about the pair after the step. Angles in rad, counter-clockwise from +x.

options:
  --aircraft A             the aircraft: its index (from 0, as in run --json) or name
  --time T                 the window's first step (s, default 0)
  --duration D             the window's length (s, default 0.1)
  --longest                the longest blocking spell of the run (of --aircraft A if
                           given), from the step before it to the step after it;
                           runs the scenario twice
  --every K                every K-th step of the window (default 1)
  --no-opinion             the safety filter alone
  --seed N                 override sim.seed
  --set SECTION.KEY=VALUE  override a value of the file (repeatable)
  --max-work N             accept up to N aircraft-steps (default 1e10)
  --json FILE              the rows as JSON ('-' is standard output)
  --quiet                  no table on stdout, no progress or "wrote" lines on stderr
  --help                   this text

At most 10000 rows. A window past the run's end (everyone arrived, or sim.duration)
is cut there.

exit codes: 0 success, 2 bad usage or input.
)";

constexpr long kMaxRows = 10000;

// The aircraft named by --aircraft: an index from 0 or a name.
int aircraft_named(const Scenario& s, const std::string& file, const std::string& given) {
  const std::size_t n = s.aircraft.size();
  for (std::size_t i = 0; i < n; ++i)
    if (s.aircraft[i].name == given) return static_cast<int>(i);
  char* end = nullptr;
  const long index = std::strtol(given.c_str(), &end, 10);
  if (!given.empty() && *end == '\0' && index >= 0 && static_cast<std::size_t>(index) < n)
    return static_cast<int>(index);
  throw UsageError{"--aircraft: " + file + " has no aircraft '" + given + "' (names, or indices 0 to " +
                   std::to_string(n - 1) + ")"};
}

std::string angle(double rad) {
  char b[32];
  std::snprintf(b, sizeof b, "%+.3f", rad);
  return b;
}

void print_view(std::FILE* to, const Scenario& s, const AircraftView& v) {
  std::fprintf(to, "t = %.2f s  aircraft %d (%s): %s%s  heading %s  desired %s  nominal %s  safe %s  z %+.2f  u %.2f\n",
               v.time, v.id, s.aircraft[static_cast<std::size_t>(v.id)].name.c_str(), mode_name(v.mode),
               v.infeasible ? " (infeasible)" : "", angle(v.heading).c_str(), angle(v.desired).c_str(),
               angle(v.nominal).c_str(), angle(v.safe).c_str(), v.opinion, v.attention);
  std::fprintf(to, "  free headings:");
  if (v.free.empty()) std::fprintf(to, " none (the arcs cover the circle)");
  for (const HeadingInterval& f : v.free) std::fprintf(to, " [%s, %s]", angle(f.from).c_str(), angle(f.to).c_str());
  std::fprintf(to, "\n");
  if (v.neighbours.empty()) return;
  std::fprintf(to, "  %-18s %6s %8s %8s %6s %9s %5s %8s %6s %6s %6s\n", "neighbour", "dist", "bearing",
               "half-w", "covers", "beta_dot", "blocks", "heading", "z", "zhat", "u");
  for (const NeighbourView& n : v.neighbours) {
    const std::string who = std::to_string(n.id) + " (" + s.aircraft[static_cast<std::size_t>(n.id)].name + ")";
    std::fprintf(to, "  %-18s %6.2f %8s %8.3f %6s %+9.4f %5s %8s %+6.2f %+6.2f %6.2f\n", who.c_str(),
                 n.distance, angle(n.bearing).c_str(), n.half_width, n.covers_desired ? "yes" : "no",
                 n.bearing_rate, n.blocking ? "yes" : "no", angle(n.heading).c_str(), n.opinion, n.estimate,
                 n.attention);
  }
}

}  // namespace

int inspect_command(const Args& args) {
  try {
    const Options opt = with_scenario_options(
        args, {"--longest", "--quiet", "--help"},
        {"--aircraft", "--time", "--duration", "--every", "--json", "--max-work"});
    if (opt.has("--help")) {
      std::fputs(kHelp, stdout);
      return 0;
    }
    if (opt.positionals().size() != 1)
      throw UsageError{"expected one scenario file (sidestep inspect --help)"};
    const bool longest = opt.has("--longest");
    if (longest && (opt.has("--time") || opt.has("--duration")))
      throw UsageError{"--longest picks the window; it takes neither --time nor --duration"};
    if (!longest && !opt.has("--aircraft"))
      throw UsageError{"give --aircraft A (with --time T), or --longest"};
    const double start = opt.number("--time", 0.0).value_or(0.0);
    const double length = opt.number("--duration", 0.0).value_or(0.1);
    const long every = static_cast<long>(opt.integer("--every", 1).value_or(1));
    std::vector<OutputPath> paths;
    if (const auto path = opt.value("--json")) paths.push_back({"--json", *path});
    check_output_paths(paths);

    const WorkLimits limits = work_limits(max_work(opt));
    const std::string file = opt.positionals()[0];
    const ScenarioLoad load = load_scenario_file(file, scenario_overrides(opt), {}, limits.aircraft_steps);
    if (!load.ok()) {
      std::fprintf(stderr, "sidestep inspect: %s\n", load.error.c_str());
      return 2;
    }
    const Scenario& s = load.scenario;
    if (const std::string e = flights_over_limit(s, longest ? 2 : 1, limits); !e.empty()) throw UsageError{e};
    std::optional<int> chosen;
    if (const auto given = opt.value("--aircraft")) chosen = aircraft_named(s, file, *given);
    const double dt = s.sim.dt;
    const double rows = std::floor(length / dt / static_cast<double>(every)) + 1.0;
    if (!longest && rows > static_cast<double>(kMaxRows))
      throw UsageError{"--duration " + opt.value("--duration").value_or("") + " gives more than " +
                       std::to_string(kMaxRows) + " rows; shorten it or raise --every"};

    const bool quiet = opt.has("--quiet");
    InspectWindow window{chosen.value_or(0), start, start + length, every};
    bool no_spell = false;  // --longest found no spell: no rows
    if (longest) {
      ProgressBar bar("finding the longest spell", static_cast<long>(max_steps(s)), progress_style(quiet));
      const Summary summary = run(s, {}, 1, progress_of(bar)).summary;
      const std::optional<InspectWindow> found = longest_spell_window(s, summary, chosen.value_or(-1), every);
      if (!found) {
        const std::string who = chosen ? "aircraft " + std::to_string(*chosen) + " never blocked"
                                       : "no aircraft blocked";
        std::fprintf(stderr, "sidestep inspect: %s\n", who.c_str());
        no_spell = true;
      } else {
        window = *found;
        if ((window.to - window.from) / dt / static_cast<double>(every) + 1.0 > static_cast<double>(kMaxRows))
          throw UsageError{"the longest spell gives more than " + std::to_string(kMaxRows) +
                           " rows; raise --every"};
      }
    }
    const bool nobody = no_spell && !chosen;  // no aircraft to name in the JSON

    OutputFiles files(paths);
    ProgressBar bar("flying to the window",
                    static_cast<long>(std::min<double>(static_cast<double>(max_steps(s)), window.to / dt + 1.0)),
                    progress_style(quiet));
    const std::vector<AircraftView> views =
        no_spell ? std::vector<AircraftView>{} : inspect_window(s, window, progress_of(bar));
    nlohmann::json list = nlohmann::json::array();
    for (const AircraftView& v : views) {
      if (!quiet && !files.any_to_stdout()) print_view(stdout, s, v);
      list.push_back(aircraft_view_json(v));
    }
    if (views.empty() && !no_spell)
      std::fprintf(stderr, "sidestep inspect: no step of the run lies in the window (a run ends when "
                           "everyone has arrived, or at sim.duration)\n");
    if (!paths.empty()) {
      const auto& named = s.aircraft[static_cast<std::size_t>(window.aircraft)];
      const nlohmann::json out = {{"scenario", s.name},
                                  {"aircraft", nobody ? nlohmann::json(nullptr) : nlohmann::json(window.aircraft)},
                                  {"name", nobody ? nlohmann::json(nullptr) : nlohmann::json(named.name)},
                                  {"rows", list}};
      files.stream(0) << out.dump(2) << "\n";
    }
    files.commit();
    if (!paths.empty()) note_written("inspect", *opt.value("--json"), "rows JSON", quiet);
    return 0;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "sidestep inspect: %s\n", e.message.c_str());
    return 2;
  }
}

}  // namespace sidestep::app
