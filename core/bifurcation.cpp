#include "bifurcation.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "opinion.h"

namespace sidestep {

namespace {

Eigen::Vector2d rate(const OpinionParams& p, double u, const Eigen::Vector2d& z) {
  return {opinion_rate(p, z[0], z[1], u, 0.0), opinion_rate(p, z[1], z[0], u, 0.0)};
}

// d(rate)/dz of E8: -d I + u sech^2(a z_i + gamma z_j) [a gamma; gamma a] row-wise.
Eigen::Matrix2d jacobian(const OpinionParams& p, double u, const Eigen::Vector2d& z) {
  const double s1 = 1.0 / std::cosh(p.self_weight * z[0] + p.other_weight * z[1]);
  const double s2 = 1.0 / std::cosh(p.self_weight * z[1] + p.other_weight * z[0]);
  Eigen::Matrix2d j;
  j << -p.damping + u * p.self_weight * s1 * s1, u * p.other_weight * s1 * s1,
      u * p.other_weight * s2 * s2, -p.damping + u * p.self_weight * s2 * s2;
  return j;
}

// Newton's method with a step limit; true once the step is negligible (so a slow,
// linear approach near a degenerate root does not stop at a spurious point).
bool newton(const OpinionParams& p, double u, Eigen::Vector2d& z) {
  for (int it = 0; it < 400; ++it) {
    const Eigen::Vector2d f = rate(p, u, z);
    const Eigen::Matrix2d j = jacobian(p, u, z);
    if (f.norm() == 0.0) return true;
    if (std::abs(j.determinant()) < 1e-300) return false;
    Eigen::Vector2d step = j.fullPivLu().solve(f);
    const double n = step.norm();
    if (n > 0.5) step *= 0.5 / n;  // damped: stay in the basin of the nearest root
    z -= step;
    if (!z.allFinite()) return false;
    if (n < 1e-13) return rate(p, u, z).norm() < 1e-12;
  }
  return false;
}

int sign_of(double v) { return v > 1e-7 ? 1 : v < -1e-7 ? -1 : 0; }

}  // namespace

double max_real_eigenvalue(const OpinionParams& p, double u, double z1, double z2) {
  const Eigen::EigenSolver<Eigen::Matrix2d> es(jacobian(p, u, {z1, z2}), false);
  return es.eigenvalues().real().maxCoeff();
}

std::vector<Equilibrium> equilibria_at(const OpinionParams& p, double u) {
  // Every equilibrium has |z_i| = u |tanh(.)| / d <= u / d: seed a grid a bit wider.
  const double reach = u / p.damping + 0.1;
  constexpr int kSeeds = kNewtonSeedsPerAxis;
  std::vector<Equilibrium> out;
  for (int a = 0; a < kSeeds; ++a)
    for (int b = 0; b < kSeeds; ++b) {
      Eigen::Vector2d z(-reach + 2 * reach * a / (kSeeds - 1), -reach + 2 * reach * b / (kSeeds - 1));
      if (!newton(p, u, z)) continue;
      const bool seen = std::any_of(out.begin(), out.end(), [&](const Equilibrium& e) {
        return std::hypot(e.z1 - z[0], e.z2 - z[1]) < 1e-5;
      });
      if (!seen) out.push_back({u, z[0], z[1], max_real_eigenvalue(p, u, z[0], z[1])});
    }
  std::sort(out.begin(), out.end(), [](const Equilibrium& a, const Equilibrium& b) {
    return std::tie(a.z1, a.z2) < std::tie(b.z1, b.z2);
  });
  return out;
}

double find_critical_attention(const OpinionParams& p, double lo, double hi, double tol) {
  auto unstable = [&](double u) {
    Eigen::Vector2d z(0.0, 0.0);  // the neutral equilibrium, confirmed by Newton
    newton(p, u, z);
    return max_real_eigenvalue(p, u, z[0], z[1]) > 0.0;
  };
  if (unstable(lo) == unstable(hi)) return std::nan("");
  const bool lo_unstable = unstable(lo);
  while (hi - lo > tol) {
    const double mid = 0.5 * (lo + hi);
    (unstable(mid) == lo_unstable ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

BifurcationDiagram bifurcation_diagram(const OpinionParams& p, double u_low, double u_high,
                                       int steps) {
  BifurcationDiagram d;
  std::map<std::tuple<int, int, bool>, Branch> by_kind;
  d.first_branch_u = std::nan("");
  for (int k = 0; k <= steps; ++k) {
    const double u = u_low + (u_high - u_low) * k / steps;
    for (const Equilibrium& e : equilibria_at(p, u)) {
      const int s1 = sign_of(e.z1), s2 = sign_of(e.z2);
      if ((s1 || s2) && std::isnan(d.first_branch_u)) d.first_branch_u = u;
      Branch& b = by_kind[{s1, s2, e.stable()}];
      b.sign1 = s1, b.sign2 = s2, b.stable = e.stable();
      b.points.push_back(e);
    }
  }
  for (auto& [kind, b] : by_kind) d.branches.push_back(std::move(b));
  d.critical_attention = find_critical_attention(p, u_low, u_high);
  return d;
}

}  // namespace sidestep
