// Paper Fig. 4: equilibria of E8 against the shared attention u.
#include <cmath>

#include "core/opinion.h"
#include "experiments.h"

namespace sidestep::app::repro {

BifurcationResult bifurcation_experiment(const Inputs& in) {
  BifurcationResult r;
  r.unit.damping = r.unit.self_weight = r.unit.other_weight = 1.0;
  r.u_high = 1.5;
  constexpr int kSteps = 300;
  r.u_values = kSteps + 1, r.seeds_per_axis = kNewtonSeedsPerAxis;
  r.diagram = bifurcation_diagram(r.unit, 0.0, r.u_high, kSteps);
  r.critical_unit = r.diagram.critical_attention, r.first_branch_u = r.diagram.first_branch_u;
  r.model = load_scenario(in, "blocking.toml").opinion;
  r.critical_model = find_critical_attention(r.model, 0.0, 10.0);
  r.critical_model_closed_form = critical_attention(r.model);
  r.blocking_attention = r.model.k1 / r.model.k2;
  // Dissensus: with gamma < 0 the stable nonzero equilibria above u* disagree in sign.
  OpinionParams negative = r.model;
  r.dissensus_gamma = negative.other_weight = -std::abs(r.model.other_weight);
  int stable_nonzero = 0, disagreeing = 0;
  for (const Equilibrium& e : equilibria_at(negative, 2.0 * critical_attention(negative)))
    if (e.stable() && (std::abs(e.z1) > 1e-7 || std::abs(e.z2) > 1e-7))
      ++stable_nonzero, disagreeing += e.z1 * e.z2 < 0.0;
  r.dissensus = stable_nonzero > 0 && disagreeing == stable_nonzero;
  return r;
}

}  // namespace sidestep::app::repro
