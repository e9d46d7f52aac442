// sidestep bifurcation: the equilibria of E8 against shared attention u.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "bifurcation_plot.h"
#include "commands.h"
#include "core/bifurcation_json.h"
#include "core/opinion.h"
#include "options.h"
#include "output_files.h"
#include "output_note.h"
#include "summary_output.h"

namespace sidestep::app {

namespace {

constexpr const char* kHelp = R"(usage: sidestep bifurcation [options]

Equilibria of the two-agent opinion dynamics E8 with b = 0 and shared attention
u1 = u2 = u, over a range of u: Newton's method from a grid of seeds at each u,
stability from the Jacobian's eigenvalues, and u* (where z = 0 loses stability)
by bisection on the largest eigenvalue. Nothing uses the closed form u* = d/(a+|gamma|)
except the JSON key critical_attention_closed_form, for comparison.

options:
  --set opinion.KEY=VALUE  damping, self_weight, other_weight (repeatable;
                           default: the model's d = 3, a = 1, gamma = 4)
  --u-max U                largest u (1/s; default 3 u* of the closed form)
  --steps N                number of u intervals (default 300)
  --json FILE              equilibria, branches and critical_attention ('-': stdout)
  --out FILE.png           the diagram
  --quiet                  no text on stdout, no "wrote" lines on stderr
  --help                   this text

Each file written is named on stderr as "sidestep bifurcation: wrote FILE ...".
)";

}  // namespace

int bifurcation_command(const Args& args) {
  try {
    const Options opt(args, {"--help", "--quiet"}, {"--u-max", "--steps", "--json", "--out"}, {"--set"});
    if (opt.has("--help")) {
      std::fputs(kHelp, stdout);
      return 0;
    }
    if (!opt.positionals().empty()) throw UsageError{"takes no positional arguments"};
    if (!opt.has("--json") && !opt.has("--out")) throw UsageError{"give --json and/or --out"};
    std::vector<OutputPath> paths;
    if (const auto out = opt.value("--out")) {
      if (*out != "-" && !out->empty() && std::filesystem::path(*out).extension() != ".png")
        throw UsageError{"--out " + *out + ": the file name must end in .png"};
      paths.push_back({"--out", *out, true});
    }
    if (const auto json = opt.value("--json")) paths.push_back({"--json", *json});
    check_output_paths(paths);
    std::string params_error;
    const OpinionParams p = outputs::bifurcation_params(opt.values("--set"), params_error);
    if (!params_error.empty()) throw UsageError{params_error};
    const double u_max = opt.number("--u-max", 1e-9).value_or(3.0 * critical_attention(p));
    const int steps = static_cast<int>(opt.integer("--steps", 2).value_or(300));
    const BifurcationDiagram d = bifurcation_diagram(p, 0.0, u_max, steps);
    if (const auto out = opt.value("--out")) {
      std::string error;
      const chart::Font font = chart::Font::load(chart::default_font_path(), error);
      if (!error.empty()) throw UsageError{error};
      error = chart::write_png(*out, chart::draw_line_chart(bifurcation_chart(p, d), font));
      if (!error.empty()) throw UsageError{error};
      note_written("bifurcation", *out, "diagram", opt.has("--quiet"));
    }
    if (const auto json = opt.value("--json")) {
      const std::string error = write_json(*json, outputs::bifurcation_json(p, d, 0.0, u_max));
      if (!error.empty()) throw UsageError{error};
      note_written("bifurcation", *json, "equilibria and branches", opt.has("--quiet"));
    }
    if (opt.value("--json") != "-" && !opt.has("--quiet"))
      std::printf("critical attention u* = %.6f 1/s (numerical; closed form d/(a+|gamma|) = %.6f)\n",
                  d.critical_attention, critical_attention(p));
    return 0;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "sidestep bifurcation: %s\n", e.message.c_str());
    return 2;
  }
}

}  // namespace sidestep::app
