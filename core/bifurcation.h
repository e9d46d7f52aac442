#pragma once
// Equilibria of the two-agent opinion dynamics (E8) with b = 0 and shared attention
// u1 = u2 = u, found numerically (Newton from many seeds), with their stability from
// the Jacobian's eigenvalues, over a range of u: the paper's bifurcation diagram.
#include <vector>

#include "params.h"

namespace sidestep {

struct Equilibrium {
  double u = 0.0;               // 1/s, shared attention
  double z1 = 0.0, z2 = 0.0;    // opinions
  double max_real_eigenvalue = 0.0;  // 1/s, of the Jacobian there
  bool stable() const { return max_real_eigenvalue < 0.0; }
};

// A branch: equilibria of one kind (same signs of z1, z2 and same stability) in u order.
struct Branch {
  int sign1 = 0, sign2 = 0;  // -1, 0 or +1: the signs of z1 and z2 along the branch
  bool stable = false;
  std::vector<Equilibrium> points;
};

struct BifurcationDiagram {
  std::vector<Branch> branches;
  double critical_attention = 0.0;  // 1/s, u where z = 0 loses stability (bisection)
  double first_branch_u = 0.0;      // 1/s, smallest grid u with a nonzero equilibrium
};

// equilibria_at starts Newton's method from a kNewtonSeedsPerAxis^2 grid of (z1, z2).
inline constexpr int kNewtonSeedsPerAxis = 15;

// Every equilibrium at one u (duplicates removed), each with its stability.
std::vector<Equilibrium> equilibria_at(const OpinionParams& p, double u);

// Largest real part of the Jacobian's eigenvalues at (z1, z2), in 1/s.
double max_real_eigenvalue(const OpinionParams& p, double u, double z1, double z2);

// The zero equilibrium changes stability at u* in [u_low, u_high]: bisection on the
// sign of the largest eigenvalue there, to tolerance tol (1/s). NaN if no change.
double find_critical_attention(const OpinionParams& p, double u_low, double u_high,
                               double tol = 1e-12);

// Equilibria on `steps` + 1 values of u in [u_low, u_high], grouped into branches.
BifurcationDiagram bifurcation_diagram(const OpinionParams& p, double u_low, double u_high,
                                       int steps);

}  // namespace sidestep
