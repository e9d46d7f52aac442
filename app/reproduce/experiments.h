#pragma once
// The experiments of `sidestep reproduce`, one function each: each runs the
// simulations it needs and returns what it measured. None writes text or files.
#include "experiment_common.h"
#include "results.h"

namespace sidestep::app::repro {

// The settings of scenarios/blocking.toml, compared with the other files used.
Settings settings_experiment(const Inputs& in);

// Paper Fig. 5: the mirror-image pair over noise seeds, filter only and with opinions.
SymmetricResult symmetric_experiment(const Inputs& in);

// Paper Fig. 3 and 6a: the blocking encounter, and its savings over noise seeds.
BlockingResult blocking_experiment(const Inputs& in);

// Paper Fig. 6b: the blocking encounter with a bias on the first aircraft.
BiasedResult biased_experiment(const Inputs& in);

// Paper Fig. 7: eight aircraft.
EightResult eight_experiment(const Inputs& in);

// Paper Sec. V: the random encounters of sweep-paper.toml (several sweep seeds) and
// sweep-wide.toml, and the longest opinion blocking among them flown step by step.
SweepsResult sweeps_experiment(const Inputs& in);

// Paper Fig. 4: the bifurcation diagram for unit gains, u* for the scenarios' gains.
BifurcationResult bifurcation_experiment(const Inputs& in);

// Beyond the paper: the second aircraft's target moved over a grid, and the gains
// gamma x k1 (with the saving at the paper's own gains for comparison).
TargetMapResult target_map_experiment(const Inputs& in);
GainsMapResult gains_map_experiment(const Inputs& in);

}  // namespace sidestep::app::repro
