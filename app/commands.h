#pragma once
// The sidestep subcommands. Each takes the arguments after its name and returns
// the exit code: 0 success, 1 a requested check failed, 2 bad usage or input.
#include <string>
#include <vector>

namespace sidestep::app {

using Args = std::vector<std::string>;

int run_command(const Args& args);
int bench_command(const Args& args);
int render_command(const Args& args);
int sweep_command(const Args& args);
int merge_command(const Args& args);
int bifurcation_command(const Args& args);
int map_command(const Args& args);
int reproduce_command(const Args& args);
int keys_command(const Args& args);
int crowds_command(const Args& args);
int inspect_command(const Args& args);

}  // namespace sidestep::app
