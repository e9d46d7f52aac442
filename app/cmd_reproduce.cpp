// sidestep reproduce --out DIR: every experiment of the paper, figures and REPORT.md.
// The experiments (reproduce/experiments.h) measure; the writers (report_text.h,
// report_figures.h) turn their results into the report and its figures.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "commands.h"
#include "core/scenario_io.h"
#include "options.h"
#include "output_files.h"
#include "output_note.h"
#include "reproduce/experiments.h"
#include "reproduce/report_figures.h"
#include "reproduce/report_text.h"

namespace sidestep::app {

namespace {

constexpr const char* kHelp = R"(usage: sidestep reproduce --out DIR [options]

Reruns every experiment of the paper (symmetric swap over seeds, the blocking
encounter, the biased encounter, the eight aircraft, the random encounters, the
bifurcation diagram) plus the blocking and gain maps, and writes the figures and
DIR/REPORT.md with the paper's numbers beside ours. Every number and claim of the
report is computed by the run that writes it, including its own wall time.

options:
  --out DIR          where REPORT.md and the figures go (created)
  --scenarios DIR    the scenario files (default: the source tree's scenarios/)
  --threads T        worker threads (default: the number of cores)
  --quick            fewer seeds and coarser maps (a smoke test)
  --help             this text
)";

namespace fs = std::filesystem;
using namespace repro;

// Runs one experiment and shows a dot for it on stderr.
template <typename Result>
Result step(Result (*experiment)(const Inputs&), const Inputs& in) {
  Result r = experiment(in);
  std::fputc('.', stderr);
  return r;
}

ReproductionResults run_experiments(const Inputs& in) {
  ReproductionResults r;
  r.quick = in.quick, r.threads = in.threads;
  r.settings = step(settings_experiment, in);
  r.symmetric = step(symmetric_experiment, in);
  r.blocking = step(blocking_experiment, in);
  r.biased = step(biased_experiment, in);
  r.eight = step(eight_experiment, in);
  r.sweeps = step(sweeps_experiment, in);
  r.bifurcation = step(bifurcation_experiment, in);
  r.target_map = step(target_map_experiment, in);
  r.gains = step(gains_map_experiment, in);
  std::fputc('\n', stderr);
  return r;
}

}  // namespace

int reproduce_command(const Args& args) {
  try {
    const Options opt(args, {"--quick", "--help"}, {"--out", "--scenarios", "--threads"});
    if (opt.has("--help")) {
      std::fputs(kHelp, stdout);
      return 0;
    }
    if (!opt.value("--out")) throw UsageError{"give --out DIR"};
    check_output_paths({{"--out", *opt.value("--out"), true}});
    const fs::path dir = *opt.value("--out");
    Inputs in;
    in.scenarios = opt.value("--scenarios").value_or(SIDESTEP_SCENARIOS);
    in.quick = opt.has("--quick");
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    in.threads = thread_count(opt, cores);
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw UsageError{dir.string() + ": cannot create the folder: " + ec.message()};
    std::string err;
    const chart::Font font = chart::Font::load(chart::default_font_path(), err);
    if (!err.empty()) throw UsageError{err};

    double load[1];
    const bool have_load = getloadavg(load, 1) == 1;
    const auto t0 = std::chrono::steady_clock::now();
    ReproductionResults results = run_experiments(in);
    const std::vector<Figure> figures = report_figures(results, font);
    for (const Figure& f : figures)
      if (const std::string e = chart::write_png((dir / f.file).string(), f.image); !e.empty()) throw UsageError{e};
    results.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (have_load) results.load_average = load[0];
    const fs::path report = dir / "REPORT.md";
    if (const std::string e = write_file_atomically(report.string(), report_text(results)); !e.empty())
      throw UsageError{e};
    // One line per file, as every command says what it wrote (app/output_note.h).
    for (const Figure& f : figures) note_written("reproduce", (dir / f.file).string(), "figure", false);
    char what[96];
    std::snprintf(what, sizeof what, "the report, with its %zu figures, in %.1f s", figures.size(),
                  results.wall_seconds);
    note_written("reproduce", report.string(), what, false);
    return 0;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "sidestep reproduce: %s\n", e.message.c_str());
    return 2;
  } catch (const std::exception& e) {  // e.g. run_sweep naming an invalid draw
    std::fprintf(stderr, "sidestep reproduce: %s\n", e.what());
    return 2;
  }
}

}  // namespace sidestep::app
