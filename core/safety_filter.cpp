#include "safety_filter.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#if defined(__x86_64__)
#include <emmintrin.h>
#endif

namespace sidestep {

double barrier(Vec2 p_i, Vec2 p_j, double radius) {
  const double dx = p_i[0] - p_j[0], dy = p_i[1] - p_j[1];
  return dx * dx + dy * dy - radius * radius;
}

double cbf_condition(Vec2 p_i, Vec2 p_j, double theta, double speed, double radius,
                     double alpha) {
  const SinCos u = batch_sincos_one(theta);
  return cbf_condition_toward(barrier(p_i, p_j, radius), p_i[0] - p_j[0], p_i[1] - p_j[1],
                              u.cos, u.sin, speed, alpha);
}

UnsafeArc unsafe_arc(Vec2 p_i, Vec2 p_j, double speed, double radius, double alpha) {
  const double dist = std::hypot(p_j[0] - p_i[0], p_j[1] - p_i[1]);
  return unsafe_arc_from(batch_atan2_one(p_j[1] - p_i[1], p_j[0] - p_i[0]), dist,
                         barrier(p_i, p_j, radius), speed, alpha);
}

static bool inside_any(std::span<const UnsafeArc> arcs, double theta) {
  return std::any_of(arcs.begin(), arcs.end(),
                     [theta](const UnsafeArc& a) { return inside(a, theta); });
}

// A threat's margin as a function of the heading, offset - amplitude cos(theta - bearing):
// the least-violating heading's terms.
struct Sinusoid {
  double bearing = 0.0;  // rad
  double offset = 0.0;
  double amplitude = 0.0;
  SinCos unit;  // of the bearing
};

// The barrier a step ahead, in m^2: offset h = d^2 - r^2 (E4 now), amplitude 2 tau v d.
// E6 solved for d: alpha d^2 - 4 v cos(Delta) d - alpha r^2 = 0, its positive root. An
// arc that E6's clamp made the whole circle (the threat nearer than the root at
// cos(Delta) = -1) reads as that root: its h a little less negative than the truth.
// c: cos(Delta), unit: the bearing's.
static Sinusoid barrier_ahead(const UnsafeArc& arc, double c, SinCos unit, const Lookahead& ahead,
                              double v) {
  const double a = ahead.alpha, r = ahead.radius;
  const double d = (2.0 * v * c + std::sqrt(4.0 * v * v * c * c + a * a * r * r)) / a;
  return {arc.bearing, d * d - r * r, 2.0 * ahead.horizon * v * d, unit};
}

// The normalised CBF margin of E5, g / (2 v d) = cos(Delta) - cos(theta - bearing).
static Sinusoid normalised_margin(const UnsafeArc& arc, double c, SinCos unit) {
  return {arc.bearing, c, 1.0, unit};
}

// The least term at theta: the value every choice is made by.
// The cosines go through batch_cos, up to 16 at a time: four to a call on AVX, with the
// bits of one at a time (tests/test_batch_math.cpp).
static double least_of(std::span<const Sinusoid> terms, double theta) {
  constexpr std::size_t kBatch = 16;
  double angle[kBatch], cosine[kBatch];
  double m = std::numeric_limits<double>::infinity();
  for (std::size_t from = 0; from < terms.size(); from += kBatch) {
    const std::size_t n = std::min(kBatch, terms.size() - from);
    for (std::size_t k = 0; k < n; ++k) angle[k] = theta - terms[from + k].bearing;
    batch_cos(angle, cosine, n);
    for (std::size_t k = 0; k < n; ++k) {
      const Sinusoid& t = terms[from + k];
      m = std::min(m, t.offset - t.amplitude * cosine[k]);
    }
  }
  return m;
}

// least_of without a cos per term: cos(theta - b) as cos theta cos b + sin theta sin b,
// within `slack` of least_of. It only rules out headings; least_of decides, so the
// choices keep least_of's bits.
// On x86-64 (up to 64 terms) two terms at a time on SSE2, from the terms copied into lanes
// once: each term by the same operations, so the same least term.
struct QuickLeast {
  std::span<const Sinusoid> terms;
  double slack = 0.0;  // a bound on |quick - least_of|, with a margin of 1e5

  explicit QuickLeast(std::span<const Sinusoid> t) : terms(t) {
    double scale = 0.0;
    for (const Sinusoid& s : t) scale = std::max(scale, std::abs(s.offset) + s.amplitude);
    // Both ways to the cosine err by a few ulp: a term differs by ~1e-14 scale at most.
    slack = 1e-9 * scale + 1e-300;
#if defined(__x86_64__)
    if (t.size() > kLanes) return;
    lanes_ = t.size() + t.size() % 2;
    for (std::size_t k = 0; k < t.size(); ++k)
      offset_[k] = t[k].offset, amplitude_[k] = t[k].amplitude, cos_[k] = t[k].unit.cos, sin_[k] = t[k].unit.sin;
    if (t.size() % 2 != 0)  // a term that is never the least: inf - 0 (0 + 0)
      offset_[t.size()] = kInf, amplitude_[t.size()] = cos_[t.size()] = sin_[t.size()] = 0.0;
#endif
  }
  double operator()(SinCos u) const {
#if defined(__x86_64__)
    if (lanes_ > 0) {
      const __m128d uc = _mm_set1_pd(u.cos), us = _mm_set1_pd(u.sin);
      __m128d m = _mm_set1_pd(kInf);
      for (std::size_t k = 0; k < lanes_; k += 2) {
        const __m128d dot = _mm_add_pd(_mm_mul_pd(uc, _mm_load_pd(cos_ + k)), _mm_mul_pd(us, _mm_load_pd(sin_ + k)));
        const __m128d term = _mm_sub_pd(_mm_load_pd(offset_ + k), _mm_mul_pd(_mm_load_pd(amplitude_ + k), dot));
        m = _mm_min_pd(term, m);  // a NaN term leaves m, as std::min(m, term) does
      }
      return std::min(_mm_cvtsd_f64(m), _mm_cvtsd_f64(_mm_unpackhi_pd(m, m)));
    }
#endif
    double m = std::numeric_limits<double>::infinity();
    for (const Sinusoid& t : terms)
      m = std::min(m, t.offset - t.amplitude * (u.cos * t.unit.cos + u.sin * t.unit.sin));
    return m;
  }

 private:
#if defined(__x86_64__)
  static constexpr std::size_t kLanes = 64;
  std::size_t lanes_ = 0;  // terms in the lanes, padded to even; 0: none, `terms` is read
  alignas(16) double offset_[kLanes], amplitude_[kLanes], cos_[kLanes], sin_[kLanes];
#endif
};

// Whether every barrier a step ahead is 0 or more at theta, least_of's answer.
struct KeepsEvery {
  QuickLeast quick;
  bool operator()(double theta, SinCos u) const {
    const double q = quick(u);
    if (q > quick.slack) return true;
    if (q < -quick.slack) return false;
    return least_of(quick.terms, theta) >= 0.0;
  }
};

// The unit vectors of the two headings where two terms cross, psi + off and psi - off.
struct Crossings {
  SinCos plus, minus;
  double sine_off = 0.0;  // sin(off): near 0 the two headings meet (a tangency)
};

// The heading with the largest least term among those `allowed` accepts: theta_nom, the
// `edges` (accepted as they are) and the headings where the maximum of a minimum of
// sinusoids lies, where one peaks (theta = bearing + pi, straight away from that threat)
// or two cross: A_a cos(theta - b_a) - A_b cos(theta - b_b) = o_a - o_b, which is
// R cos(theta - psi) = o_a - o_b with (R cos psi, R sin psi) = (A_a cos b_a - A_b cos b_b,
// A_a sin b_a - A_b sin b_b). Exact (up to rounding) over the allowed headings when they
// are closed intervals whose ends are the edges; no grid.
// A heading that QuickLeast shows cannot beat the best so far is neither asked `allowed`
// nor evaluated by least_of (nor, for a crossing, found by atan2 and acos): the same
// choice, without k cosines per heading.
template <class Allowed>
static double max_of_least(std::span<const Sinusoid> terms, double theta_nom,
                           std::span<const double> edges, const Allowed& allowed) {
  const QuickLeast quick(terms);
  const SinCos u_nom = batch_sincos_one(theta_nom);
  double best = theta_nom, best_m = allowed(theta_nom, u_nom) ? least_of(terms, theta_nom) : -kInf;
  // u: theta's unit vector, to ~1e-15 (QuickLeast's slack allows 1e-9).
  auto may_beat = [&](SinCos u) { return quick(u) + quick.slack > best_m; };  // else least_of <= best_m
  auto decide = [&](double th, SinCos u, bool must_be_allowed) {
    if (must_be_allowed && !allowed(th, u)) return;
    const double m = least_of(terms, th);
    if (m > best_m) best_m = m, best = th;
  };
  for (double th : edges)
    if (const SinCos u = batch_sincos_one(th); may_beat(u)) decide(th, u, false);
  for (std::size_t a = 0; a < terms.size(); ++a) {
    const SinCos ua = terms[a].unit;
    if (const SinCos u = {-ua.sin, -ua.cos}; may_beat(u)) decide(terms[a].bearing + kPi, u, true);
    for (std::size_t b = a + 1; b < terms.size(); ++b) {
      const SinCos ub = terms[b].unit;
      const double aa = terms[a].amplitude, ab = terms[b].amplitude;
      const double px = aa * ua.cos - ab * ub.cos, py = aa * ua.sin - ab * ub.sin;
      const double c = terms[a].offset - terms[b].offset;
      // The crossings' unit vectors need no trig: psi's is (px, py) / r, and off's cosine is
      // x = c / r, its sine sqrt((1 - x)(1 + x)) (one factor is exact where the other is
      // small). Screened first with sqrt for hypot, so that atan2 and acos are spent only on
      // a crossing that may win; not near a tangency (sine < 1e-4), where the headings move
      // by more than QuickLeast's slack per ulp of x.
      const auto crossings = [&](double r) {
        const double x = std::clamp(c / r, -1.0, 1.0), cp = px / r, sp = py / r;
        const double so = std::sqrt((1.0 - x) * (1.0 + x));
        return Crossings{{sp * x + cp * so, cp * x - sp * so}, {sp * x - cp * so, cp * x + sp * so}, so};
      };
      const double r_quick = std::sqrt(px * px + py * py);
      if (r_quick > 1e-100) {
        if (std::abs(c) > r_quick * (1.0 + 1e-12)) continue;  // then |c| > r too: no crossing
        const Crossings q = crossings(r_quick);
        if (q.sine_off >= 1e-4 && !may_beat(q.plus) && !may_beat(q.minus)) continue;
      }
      const double r = std::hypot(px, py);
      if (r <= 0.0 || std::abs(c) > r) continue;
      const Crossings u = crossings(r);
      const double psi = batch_atan2_one(py, px), off = batch_acos_one(c / r);
      if (may_beat(u.plus)) decide(psi + off, u.plus, true);
      if (may_beat(u.minus)) decide(psi - off, u.minus, true);
    }
  }
  return wrap(best);
}

// Where the arcs cover the circle: among the headings that keep every barrier a step
// ahead at 0 or more (no separation lost at the next step by the aircraft's own motion),
// the one with the largest least normalised margin; if there are none, the one with the
// largest least barrier a step ahead, the nearest threats first.
static double least_violating(std::span<const UnsafeArc> arcs, double theta_nom,
                              const Lookahead& ahead, double speed) {
  const std::size_t n = arcs.size();
  std::vector<Sinusoid> barriers(n), margins(n);
  std::vector<UnsafeArc> losing;  // per threat, the headings that lose it a step ahead
  bool lost_anyway = false;       // some threat is lost a step ahead on every heading
  // Each threat's cos(Delta) and bearing unit vector, in batches (the bits of one at a time).
  std::vector<double> trig(5 * n);
  double *const half = trig.data(), *const cos_half = half + n, *const bearing = cos_half + n;
  double *const sin_b = bearing + n, *const cos_b = sin_b + n;
  for (std::size_t k = 0; k < n; ++k) half[k] = arcs[k].half_width, bearing[k] = arcs[k].bearing;
  batch_cos(half, cos_half, n);
  batch_sincos(bearing, sin_b, cos_b, n);
  for (std::size_t k = 0; k < n; ++k) {
    const double c = cos_half[k];
    const SinCos unit{sin_b[k], cos_b[k]};
    const Sinusoid& b = barriers[k] = barrier_ahead(arcs[k], c, unit, ahead, speed);
    margins[k] = normalised_margin(arcs[k], c, unit);
    if (b.offset >= b.amplitude) continue;  // kept on every heading
    if (b.offset <= -b.amplitude) lost_anyway = true;
    else losing.push_back({b.bearing, batch_acos_one(b.offset / b.amplitude)});
  }
  auto any = [](double, SinCos) { return true; };
  if (!lost_anyway && losing.empty()) return max_of_least(margins, theta_nom, {}, any);
  const std::vector<HeadingInterval> keep = lost_anyway ? std::vector<HeadingInterval>{} : free_headings(losing);
  if (keep.empty()) return max_of_least(barriers, theta_nom, {}, any);
  std::vector<double> edges;
  for (const HeadingInterval& h : keep) edges.push_back(h.from), edges.push_back(h.to);
  return max_of_least(margins, theta_nom, edges, KeepsEvery{QuickLeast(barriers)});
}

// Which arcs contain a heading, as inside() answers, one arc at a time.
struct ArcTests {
  std::span<const UnsafeArc> arcs;
  bool any(double theta) const { return inside_any(arcs, theta); }
  bool other(std::size_t self, double theta) const {  // some arc but arcs[self]
    for (std::size_t k = 0; k < arcs.size(); ++k)
      if (k != self && inside(arcs[k], theta)) return true;
    return false;
  }
};

#if defined(__x86_64__)
// The same answers two arcs at a time on SSE2: inside()'s operations lane by lane (wrap's
// turn as a select), for up to 64 arcs whose bearings and headings lie in [-pi, pi], where
// wrap() never needs fmod. Where they do not, ArcTests.
class ArcLanes {
 public:
  static constexpr std::size_t kMost = 64;
  // False (and unusable) for more than kMost arcs or a bearing outside [-pi, pi].
  bool load(std::span<const UnsafeArc> arcs) {
    if (arcs.size() > kMost) return false;
    count_ = arcs.size();
    for (std::size_t k = 0; k < count_; ++k) {
      bearing_[k] = arcs[k].bearing, half_[k] = arcs[k].half_width;
      if (!(std::abs(bearing_[k]) <= kPi)) return false;
    }
    if (count_ % 2 != 0) bearing_[count_] = 0.0, half_[count_] = 0.0;  // an empty arc
    return true;
  }
  // Bit k: arcs[k] contains theta (theta in [-pi, pi]).
  std::uint64_t containing(double theta) const {
    const __m128d pi = _mm_set1_pd(kPi), two_pi = _mm_set1_pd(2.0 * kPi), zero = _mm_setzero_pd();
    const __m128d minus_two_pi = _mm_set1_pd(-2.0 * kPi), sign = _mm_set1_pd(-0.0);
    const __m128d t = _mm_set1_pd(theta);
    std::uint64_t mask = 0;
    for (std::size_t k = 0; k < count_; k += 2) {
      const __m128d h = _mm_loadu_pd(half_ + k);
      const __m128d shifted = _mm_add_pd(_mm_sub_pd(t, _mm_loadu_pd(bearing_ + k)), pi);
      const __m128d turn = _mm_or_pd(_mm_and_pd(_mm_cmplt_pd(shifted, zero), two_pi),
                                     _mm_and_pd(_mm_cmpge_pd(shifted, two_pi), minus_two_pi));
      const __m128d off = _mm_andnot_pd(sign, _mm_sub_pd(_mm_add_pd(shifted, turn), pi));
      const __m128d in = _mm_and_pd(_mm_cmpgt_pd(h, zero), _mm_cmplt_pd(off, h));
      mask |= static_cast<std::uint64_t>(_mm_movemask_pd(in)) << k;
    }
    return mask;
  }

 private:
  double bearing_[kMost], half_[kMost];  // rad
  std::size_t count_ = 0;
};

struct LaneTests {
  const ArcLanes& lanes;
  bool any(double theta) const { return lanes.containing(theta) != 0; }
  bool other(std::size_t self, double theta) const {
    return (lanes.containing(theta) & ~(std::uint64_t{1} << self)) != 0;
  }
};
#endif

// The nearest safe heading is an arc end that no other arc covers. An end is not tested
// against its own arc: rounding in wrap() can put it a hair inside. Whether an end is
// covered is asked only of an end nearer than the best so far.
template <class Tests>
static FilterResult nearest_free_end(std::span<const UnsafeArc> arcs, double theta_nom,
                                     const Tests& tests, const Lookahead& ahead, double speed) {
  if (!tests.any(theta_nom)) return {theta_nom, false, true};
  bool found = false;
  double best = 0.0, best_dist = 0.0, best_signed = 0.0;
  for (std::size_t k = 0; k < arcs.size(); ++k) {
    const UnsafeArc& a = arcs[k];
    if (a.half_width <= 0.0) continue;
    for (double side : {+1.0, -1.0}) {
      const double c = wrap(a.bearing + side * a.half_width);
      const double signed_dist = wrap(c - theta_nom);
      const double dist = std::abs(signed_dist);
      if (found && !(dist < best_dist || (dist == best_dist && signed_dist > best_signed)))
        continue;
      if (!tests.other(k, c)) found = true, best = c, best_dist = dist, best_signed = signed_dist;
    }
  }
  if (!found) return {least_violating(arcs, theta_nom, ahead, speed), true, false};
  return {best, true, true};
}

FilterResult filter_union(std::span<const UnsafeArc> arcs, double theta_nom,
                          const Lookahead& ahead, double speed) {
#if defined(__x86_64__)
  ArcLanes lanes;
  if (std::abs(theta_nom) <= kPi && lanes.load(arcs))
    return nearest_free_end(arcs, theta_nom, LaneTests{lanes}, ahead, speed);
#endif
  return nearest_free_end(arcs, theta_nom, ArcTests{arcs}, ahead, speed);
}

std::vector<HeadingInterval> free_headings(std::span<const UnsafeArc> arcs) {
  constexpr double kTwoPi = 2.0 * kPi;
  struct Span {
    double from, to;  // rad, unwrapped, from the origin: the arc is the open (from, to)
  };
  std::vector<Span> spans;
  double origin = 0.0;  // rad, the start of the first arc: every span is measured from it
  for (const UnsafeArc& a : arcs) {
    if (!(a.half_width > 0.0)) continue;
    if (spans.empty()) origin = a.bearing - a.half_width;
    const double from = std::fmod(std::fmod(a.bearing - a.half_width - origin, kTwoPi) + kTwoPi, kTwoPi);
    spans.push_back({from, from + 2.0 * a.half_width});
  }
  if (spans.empty()) return {{-kPi, kPi}};
  std::sort(spans.begin(), spans.end(), [](const Span& a, const Span& b) { return a.from < b.from; });
  std::vector<Span> gaps;  // closed, from the origin
  double covered_to = spans.front().to;
  for (std::size_t k = 1; k < spans.size(); ++k) {
    if (spans[k].from >= covered_to) gaps.push_back({covered_to, spans[k].from});  // = : one heading
    covered_to = std::max(covered_to, spans[k].to);
  }
  if (covered_to <= kTwoPi) gaps.push_back({covered_to, kTwoPi});  // up to the first arc's start
  // An arc that runs past a full turn covers the first gaps again.
  const double over = covered_to - kTwoPi;
  std::vector<HeadingInterval> out;
  for (const Span& g : gaps) {
    if (g.to < over) continue;
    out.push_back({wrap(origin + std::max(g.from, over)), wrap(origin + g.to)});
  }
  return out;
}

}  // namespace sidestep
