// Peer benchmark, outside the normal build: RVO2's (ORCA's) "circle" matched to sidestep's
// rings (scenarios/ring-1000.toml, docs/model.md): N agents evenly on a circle of radius R, each
// flying to the antipodal point; or any of sidestep's crowds, its starts and targets read from a
// CSV (--agents). Build and figures: tests/bench/peers/README.md.
//
// Matching: agent radius 0.5 m (centres 1 m apart = model.radius), max speed 1 m/s, preferred
// velocity the unit vector to the goal times 1 m/s (no slow-down near the goal), neighbour
// distance 6.35 m (model.sensing_radius), dt 0.01 s, arrival within 0.1 m
// (model.goal_tolerance). RVO2 cannot remove agents, so an arrived agent is made inert: zero
// velocity, no neighbours, and parked at (1e6 + i, 1e6), far from everyone still flying.
#include <RVO.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <limits>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr float kAgentRadius = 0.5F;        // m; two agents touch at 1 m between centres
constexpr float kSpeed = 1.0F;              // m/s
constexpr float kNeighbourDistance = 6.35F;  // m
constexpr std::size_t kMaxNeighbours = 64;
constexpr float kTimeStep = 0.01F;            // s
constexpr double kGoalTolerance = 0.1;        // m
constexpr double kSeparation = 1.0;           // m between centres
constexpr double kSeparationTolerance = 0.01;  // m; a loss is a pair closer than 0.99 m
constexpr double kSlowSpeed = 0.5;            // m/s; an agent-step below it counts as slowed
// Def. 1 of docs/model.md, as sidestep's summary counts it: an agent is blocking when the CBF
// unsafe arc (E6, alpha from --cbf-alpha, default 1 /s; speed 1 m/s) of some neighbour covers
// its desired heading (to its goal) while their line of sight turns slower than eps (E7, from
// this step's velocities).
constexpr double kBlockingRateEps = 0.05;  // rad/s, model.blocking_rate_eps

// One crowd: the agents' starts and goals and each one's straight-line time |goal - start| / v.
struct Case {
  std::string name;  // "ring R 200 m" or the --agents file's name
  std::vector<RVO::Vector2> start, goal;
  std::vector<double> straight_s;
  double longest_straight_s = 0;  // makespans are over it, as sidestep's crowd table has them
  int count() const { return int(start.size()); }
};

struct Options {
  std::vector<Case> cases;
  float time_horizon_s = 10.0F;
  float max_speed_mps = kSpeed;  // RVO2's Circle example allows twice its preferred speed
  bool constant_speed = false;  // rescale every new velocity to 1 m/s (our aircraft cannot slow)
  float perturb_mps = 0;  // random preferred-velocity offset up to this; RVO2's Blocks: 1e-4
  double cbf_alpha = 1.0;  // 1/s: the CBF whose arcs Def. 1 judges (model.cbf_alpha of our crowd)
  int repetitions = 3;
  double max_time_factor = 3.0;  // stop at this many straight-line times
  std::string positions_file;    // CSV of positions at the snapshot times (one case only)
  std::vector<double> snapshot_fractions;  // of the straight-line time
};

struct RunResult {
  int arrived = 0;
  double last_arrival_s = 0;
  double mean_flight_ratio = 0;  // mean over the arrived agents of flight / straight line
  double closest_m = std::numeric_limits<double>::infinity();  // exact when below the cell size
  long loss_steps = 0;
  std::size_t loss_pairs = 0;
  double longest_blocking_s = 0;  // the longest unbroken spell of any agent (Def. 1)
  long blocking_agent_steps = 0;
  int agents_blocking_1s = 0;  // agents whose longest spell reached 1 s
  double slowed_fraction = 0;  // of agent-steps
  double do_step_ns = 0;      // steady_clock around doStep
  double do_step_cpu_ns = 0;  // this thread's CPU time around doStep: less sensitive to load
  long agent_steps = 0;  // flying agents summed over steps
  long steps = 0;
  double wall_s = 0;
};

[[noreturn]] void fail(const std::string& message) {
  std::fprintf(stderr, "orca_circle: %s\n", message.c_str());
  std::exit(2);
}

// visit(a, b) once for every pair of flying agents in the same or neighbouring cells of a
// uniform grid of `cell_m`: every pair closer than cell_m, and some further apart.
template <class Visit>
void for_close_pairs(const std::vector<RVO::Vector2>& position, const std::vector<int>& flying,
                     double cell_m, const Visit& visit) {
  if (flying.size() < 2) return;
  double min_x = std::numeric_limits<double>::infinity(), min_y = min_x;
  double max_x = -min_x, max_y = -min_x;
  for (int i : flying) {
    min_x = std::min(min_x, double(position[i].x()));
    max_x = std::max(max_x, double(position[i].x()));
    min_y = std::min(min_y, double(position[i].y()));
    max_y = std::max(max_y, double(position[i].y()));
  }
  const int nx = int((max_x - min_x) / cell_m) + 1, ny = int((max_y - min_y) / cell_m) + 1;
  auto cell_of = [&](int i) {
    const int cx = std::min(nx - 1, int((position[i].x() - min_x) / cell_m));
    const int cy = std::min(ny - 1, int((position[i].y() - min_y) / cell_m));
    return std::pair{cx, cy};
  };
  // Counting sort of the flying agents by cell.
  std::vector<int> start(std::size_t(nx) * ny + 1, 0);
  for (int i : flying) {
    auto [cx, cy] = cell_of(i);
    ++start[std::size_t(cy) * nx + cx + 1];
  }
  for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  std::vector<int> sorted(flying.size());
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int i : flying) {
    auto [cx, cy] = cell_of(i);
    sorted[fill[std::size_t(cy) * nx + cx]++] = i;
  }
  for (int cy = 0; cy < ny; ++cy) {
    for (int cx = 0; cx < nx; ++cx) {
      const std::size_t own = std::size_t(cy) * nx + cx;
      for (int s = start[own]; s < start[own + 1]; ++s) {
        for (int t = s + 1; t < start[own + 1]; ++t) visit(sorted[s], sorted[t]);
        // The four forward neighbour cells, so that each pair of cells is visited once.
        const int forward[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
        for (const auto& f : forward) {
          const int ox = cx + f[0], oy = cy + f[1];
          if (ox < 0 || ox >= nx || oy >= ny) continue;
          const std::size_t other = std::size_t(oy) * nx + ox;
          for (int t = start[other]; t < start[other + 1]; ++t) visit(sorted[s], sorted[t]);
        }
      }
    }
  }
}

// The closest pair among the flying agents, exact whenever it is closer than `cell_m`. Pairs
// closer than `loss_m` are added to `losses` as (lower id, higher id).
double closest_pair(const std::vector<RVO::Vector2>& position, const std::vector<int>& flying,
                    double cell_m, double loss_m, std::set<std::pair<int, int>>& losses) {
  double closest = std::numeric_limits<double>::infinity();
  for_close_pairs(position, flying, cell_m, [&](int a, int b) {
    const double dx = double(position[a].x()) - position[b].x();
    const double dy = double(position[a].y()) - position[b].y();
    const double d = std::sqrt(dx * dx + dy * dy);
    closest = std::min(closest, d);
    if (d < loss_m) losses.insert({std::min(a, b), std::max(a, b)});
  });
  return closest;
}

// Whether a neighbour at offset (rx, ry) = p_j - p_i (m) covers the desired heading (ux, uy)
// (a unit vector) with its unsafe arc: E5 negative there, alpha h / 2 < 2 v (p_j - p_i) . u.
bool arc_covers(double rx, double ry, double ux, double uy, double alpha) {
  const double h = rx * rx + ry * ry - kSeparation * kSeparation;  // E4
  return alpha * h / 2.0 < 2.0 * kSpeed * (rx * ux + ry * uy);
}

// Marks blocking[i] for each flying agent in Def. 1's blocking mode (see kBlockingRateEps),
// with the arcs of a CBF of gain alpha (1/s).
void mark_blocking(const std::vector<RVO::Vector2>& position, const std::vector<RVO::Vector2>& velocity,
                   const std::vector<RVO::Vector2>& goal, const std::vector<int>& flying,
                   double alpha, std::vector<char>& blocking) {
  for (int i : flying) blocking[i] = 0;
  auto desired = [&](int i) { return RVO::normalize(goal[i] - position[i]); };
  for_close_pairs(position, flying, kNeighbourDistance, [&](int a, int b) {
    const double rx = double(position[b].x()) - position[a].x();
    const double ry = double(position[b].y()) - position[a].y();
    const double vx = double(velocity[b].x()) - velocity[a].x();
    const double vy = double(velocity[b].y()) - velocity[a].y();
    const double d2 = rx * rx + ry * ry;
    const double rate = d2 > 0 ? (rx * vy - ry * vx) / d2 : 0.0;  // E7
    if (std::abs(rate) >= kBlockingRateEps) return;
    const RVO::Vector2 ua = desired(a), ub = desired(b);
    if (arc_covers(rx, ry, ua.x(), ua.y(), alpha)) blocking[a] = 1;
    if (arc_covers(-rx, -ry, ub.x(), ub.y(), alpha)) blocking[b] = 1;
  });
}

double thread_cpu_ns() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e9 + double(t.tv_nsec);
}

RVO::Vector2 toward(const RVO::Vector2& from, const RVO::Vector2& to, float speed_mps) {
  return RVO::normalize(to - from) * speed_mps;
}

RunResult fly_case(const Case& crowd, const Options& options, std::ofstream* positions_out) {
  const auto wall_start = std::chrono::steady_clock::now();
  const double straight_s = crowd.longest_straight_s;
  RVO::RVOSimulator sim;
  sim.setTimeStep(kTimeStep);
  // Obstacle horizon irrelevant (no obstacles); agents start flying toward their goals.
  sim.setAgentDefaults(kNeighbourDistance, kMaxNeighbours, options.time_horizon_s,
                       options.time_horizon_s, kAgentRadius, options.max_speed_mps);
  const std::vector<RVO::Vector2>& goal = crowd.goal;
  const std::size_t n = crowd.start.size();
  std::vector<RVO::Vector2> heading(n);  // last non-zero velocity direction
  std::vector<int> flying(n);
  for (std::size_t i = 0; i < n; ++i) {
    sim.addAgent(crowd.start[i]);
    sim.setAgentVelocity(i, toward(crowd.start[i], goal[i], kSpeed));
    heading[i] = RVO::normalize(sim.getAgentVelocity(i));
    flying[i] = int(i);
  }
  std::vector<RVO::Vector2> position(n), velocity(n);
  std::vector<char> blocking(n, 0);
  std::vector<double> spell_s(n, 0.0);  // each agent's current spell
  std::vector<double> longest_s(n, 0.0);
  std::set<std::pair<int, int>> losses;
  std::mt19937 perturbation_rng(1);  // RVO2's example uses std::rand(); a seeded one is repeatable
  std::uniform_real_distribution<float> unit(0.0F, 1.0F);
  std::vector<double> snapshots;
  for (double f : options.snapshot_fractions) snapshots.push_back(f * straight_s);
  std::size_t next_snapshot = 0;

  RunResult r;
  double flight_ratio_sum = 0;
  long slowed = 0;
  auto measure = [&] {
    for (int i : flying) position[i] = sim.getAgentPosition(std::size_t(i));
    for (int i : flying) velocity[i] = sim.getAgentVelocity(std::size_t(i));
    mark_blocking(position, velocity, goal, flying, options.cbf_alpha, blocking);
    for (int i : flying) {
      spell_s[i] = blocking[i] ? spell_s[i] + kTimeStep : 0.0;
      longest_s[i] = std::max(longest_s[i], spell_s[i]);
      r.longest_blocking_s = std::max(r.longest_blocking_s, spell_s[i]);
      r.blocking_agent_steps += blocking[i];
    }
    std::set<std::pair<int, int>> step_losses;
    r.closest_m = std::min(r.closest_m, closest_pair(position, flying, kNeighbourDistance,
                                                     kSeparation - kSeparationTolerance,
                                                     step_losses));
    if (!step_losses.empty()) ++r.loss_steps;
    losses.insert(step_losses.begin(), step_losses.end());
  };
  auto write_snapshots = [&](double t_s) {
    while (positions_out && next_snapshot < snapshots.size() &&
           t_s + 0.5 * kTimeStep >= snapshots[next_snapshot]) {
      for (int i : flying) {
        *positions_out << snapshots[next_snapshot] / straight_s << ',' << i << ','
                       << position[i].x() << ',' << position[i].y() << '\n';
      }
      ++next_snapshot;
    }
  };
  measure();
  write_snapshots(0.0);
  while (!flying.empty() && sim.getGlobalTime() < options.max_time_factor * straight_s) {
    for (int i : flying) {
      RVO::Vector2 preferred = toward(sim.getAgentPosition(i), goal[i], kSpeed);
      if (options.perturb_mps > 0) {
        const float angle = unit(perturbation_rng) * float(2.0 * kPi);
        const float dist = unit(perturbation_rng) * options.perturb_mps;
        preferred = preferred + dist * RVO::Vector2(std::cos(angle), std::sin(angle));
      }
      sim.setAgentPrefVelocity(std::size_t(i), preferred);
    }
    const double cpu_before = thread_cpu_ns();
    const auto before = std::chrono::steady_clock::now();
    sim.doStep();
    const auto after = std::chrono::steady_clock::now();
    r.do_step_cpu_ns += thread_cpu_ns() - cpu_before;
    r.do_step_ns += double(std::chrono::duration_cast<std::chrono::nanoseconds>(after - before).count());
    r.agent_steps += long(flying.size());
    ++r.steps;
    for (int i : flying) {
      const RVO::Vector2 v = sim.getAgentVelocity(std::size_t(i));
      const float speed = RVO::abs(v);
      if (speed > 1e-6F) heading[i] = v / speed;
      if (options.constant_speed) {
        // doStep already moved the agent by v dt: move it as if it had flown at 1 m/s instead,
        // and let the others see that velocity in the next step.
        const RVO::Vector2 v_constant = heading[i] * kSpeed;
        sim.setAgentPosition(std::size_t(i), sim.getAgentPosition(i) + (v_constant - v) * kTimeStep);
        sim.setAgentVelocity(std::size_t(i), v_constant);
      } else if (speed < kSlowSpeed) {
        ++slowed;
      }
    }
    const double t_s = sim.getGlobalTime();
    std::vector<int> still_flying;
    for (int i : flying) {
      if (RVO::abs(sim.getAgentPosition(i) - goal[i]) <= kGoalTolerance) {
        ++r.arrived;
        r.last_arrival_s = t_s;
        flight_ratio_sum += t_s / crowd.straight_s[i];
        sim.setAgentPosition(std::size_t(i), RVO::Vector2(1e6F + float(i), 1e6F));
        sim.setAgentVelocity(std::size_t(i), RVO::Vector2());
        sim.setAgentPrefVelocity(std::size_t(i), RVO::Vector2());
        sim.setAgentMaxNeighbors(std::size_t(i), 0);
      } else {
        still_flying.push_back(i);
      }
    }
    flying.swap(still_flying);
    measure();
    write_snapshots(t_s);
  }
  r.mean_flight_ratio = r.arrived > 0 ? flight_ratio_sum / r.arrived : 0.0;
  constexpr double kSlack = 1e-9;  // s: a spell is a sum of dt
  for (double l : longest_s) r.agents_blocking_1s += l >= 1.0 - kSlack ? 1 : 0;
  r.loss_pairs = losses.size();
  r.slowed_fraction = r.agent_steps > 0 ? double(slowed) / double(r.agent_steps) : 0.0;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return r;
}

bool same_flight(const RunResult& a, const RunResult& b) {
  return a.arrived == b.arrived && a.last_arrival_s == b.last_arrival_s &&
         a.mean_flight_ratio == b.mean_flight_ratio && a.closest_m == b.closest_m &&
         a.loss_steps == b.loss_steps && a.loss_pairs == b.loss_pairs && a.steps == b.steps &&
         a.longest_blocking_s == b.longest_blocking_s && a.agents_blocking_1s == b.agents_blocking_1s;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// RVO2's circle: `count` agents evenly on a circle of radius_m, each to the antipodal point.
Case ring_case(int count, double radius_m) {
  Case c;
  char name[64];
  std::snprintf(name, sizeof name, "ring R %g m", radius_m);
  c.name = name;
  for (int i = 0; i < count; ++i) {
    const double angle = 2.0 * kPi * i / count;
    const RVO::Vector2 start(float(radius_m * std::cos(angle)), float(radius_m * std::sin(angle)));
    c.start.push_back(start);
    c.goal.push_back(-start);
    c.straight_s.push_back(2.0 * radius_m / kSpeed);
  }
  c.longest_straight_s = 2.0 * radius_m / kSpeed;
  return c;
}

double parse_number(const std::string& option, const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value)) {
    fail(option + ": expected a number, got '" + text + "'");
  }
  return value;
}

// A crowd from a CSV with the header start_x,start_y,target_x,target_y (m), one agent a row.
Case agents_case(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail("--agents: cannot read '" + path + "'");
  std::string line;
  if (!std::getline(in, line) || line != "start_x,start_y,target_x,target_y") {
    fail(path + ":1: expected the header start_x,start_y,target_x,target_y");
  }
  Case c;
  c.name = path.substr(path.find_last_of('/') + 1);
  for (int row = 2; std::getline(in, line); ++row) {
    const std::string where = path + ":" + std::to_string(row);  // file:line, for every error
    std::stringstream fields(line);
    double v[4];
    for (double& x : v) {
      std::string field;
      if (!std::getline(fields, field, ',')) fail(where + ": expected 4 numbers");
      x = parse_number(where, field);
    }
    if (std::string rest; std::getline(fields, rest)) fail(where + ": more than 4 numbers");
    const double straight_m = std::hypot(v[2] - v[0], v[3] - v[1]);
    if (!(straight_m > kGoalTolerance)) fail(where + ": target within 0.1 m of start");
    c.start.emplace_back(float(v[0]), float(v[1]));
    c.goal.emplace_back(float(v[2]), float(v[3]));
    c.straight_s.push_back(straight_m / kSpeed);
    c.longest_straight_s = std::max(c.longest_straight_s, straight_m / kSpeed);
  }
  if (c.count() < 2) fail(path + ": needs at least 2 agents");
  return c;
}

Options parse(int argc, char** argv) {
  Options o;
  auto value = [&](int& k) -> std::string {
    if (k + 1 >= argc) fail(std::string(argv[k]) + ": missing value");
    return argv[++k];
  };
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--tau") {
      o.time_horizon_s = float(parse_number(a, value(k)));
      if (!(o.time_horizon_s > 0)) fail("--tau: must be > 0 s");
    } else if (a == "--max-speed") {
      o.max_speed_mps = float(parse_number(a, value(k)));
      if (!(o.max_speed_mps >= kSpeed)) fail("--max-speed: must be >= the preferred 1 m/s");
    } else if (a == "--constant-speed") {
      o.constant_speed = true;
    } else if (a == "--perturb") {
      o.perturb_mps = float(parse_number(a, value(k)));
      if (!(o.perturb_mps >= 0)) fail("--perturb: must be >= 0 m/s");
    } else if (a == "--cbf-alpha") {
      o.cbf_alpha = parse_number(a, value(k));
      if (!(o.cbf_alpha > 0)) fail("--cbf-alpha: must be > 0 /s");
    } else if (a == "--reps") {
      o.repetitions = int(parse_number(a, value(k)));
      if (o.repetitions < 1) fail("--reps: must be >= 1");
    } else if (a == "--max-time-factor") {
      o.max_time_factor = parse_number(a, value(k));
      if (!(o.max_time_factor > 0)) fail("--max-time-factor: must be > 0");
    } else if (a == "--case") {
      const std::string v = value(k);
      const auto colon = v.find(':');
      if (colon == std::string::npos) fail("--case: expected N:R, got '" + v + "'");
      const int count = int(parse_number(a, v.substr(0, colon)));
      const double radius_m = parse_number(a, v.substr(colon + 1));
      if (count < 2 || !(radius_m > 0)) fail("--case: needs N >= 2 and R > 0, got '" + v + "'");
      o.cases.push_back(ring_case(count, radius_m));
    } else if (a == "--agents") {
      o.cases.push_back(agents_case(value(k)));
    } else if (a == "--positions") {
      o.positions_file = value(k);
    } else if (a == "--at") {
      std::stringstream list(value(k));
      for (std::string item; std::getline(list, item, ',');) {
        o.snapshot_fractions.push_back(parse_number(a, item));
      }
    } else {
      fail("unknown option '" + a +
           "' (options: --case N:R ... --agents FILE ... --tau S --max-speed V --constant-speed --perturb V --cbf-alpha A --reps K "
           "--max-time-factor F --positions FILE --at f1,f2,...)");
    }
  }
  if (o.cases.empty()) {
    for (auto [count, radius_m] : {std::pair{8, 20.0}, {32, 50.0}, {100, 100.0}, {250, 200.0}, {1000, 300.0}})
      o.cases.push_back(ring_case(count, radius_m));
  }
  if (!o.positions_file.empty() && o.cases.size() != 1) fail("--positions: give exactly one --case or --agents");
  if (!o.positions_file.empty() && o.snapshot_fractions.empty()) fail("--positions: needs --at");
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  std::ofstream positions;
  const std::string partial = o.positions_file + ".partial";
  if (!o.positions_file.empty()) {
    positions.open(partial);
    if (!positions) fail("--positions: cannot write '" + partial + "'");
    positions << "t_over_straight,agent,x_m,y_m\n";
  }
  std::printf("RVO2, tau %.3g s, max speed %.3g m/s, %s speed, preferred velocity "
              "perturbed by up to %.3g m/s, dt %.3g s, %d repetition(s), Def. 1 on the arcs of "
              "a CBF of alpha %.3g /s; times over the "
              "straight-line time (the makespan over the longest, each flight over its own)\n\n",
              double(o.time_horizon_s), double(o.max_speed_mps),
              o.constant_speed ? "constant" : "free", double(o.perturb_mps), double(kTimeStep),
              o.repetitions, o.cbf_alpha);
  std::printf("| N | case | arrived | makespan / straight | mean flight / straight | closest m | "
              "steps < 0.99 m | pairs < 0.99 m | longest blocking s | agents blocking >= 1 s | "
              "blocking agent-steps | "
              "agent-steps < 0.5 m/s | ns per agent-step (median; min-max) | CPU ns per "
              "agent-step (median) | wall s (median) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Case& crowd : o.cases) {
    std::vector<RunResult> runs;
    for (int rep = 0; rep < o.repetitions; ++rep) {
      runs.push_back(fly_case(crowd, o, rep == 0 && positions.is_open() ? &positions : nullptr));
      std::fprintf(stderr, "%s, N %d, rep %d: %.1f s wall\n", crowd.name.c_str(), crowd.count(), rep + 1,
                   runs.back().wall_s);
      if (!same_flight(runs.front(), runs.back())) fail("repetitions differ: RVO2 not deterministic?");
    }
    std::vector<double> ns, cpu_ns, wall;
    for (const RunResult& r : runs) {
      ns.push_back(r.do_step_ns / double(r.agent_steps));
      cpu_ns.push_back(r.do_step_cpu_ns / double(r.agent_steps));
      wall.push_back(r.wall_s);
    }
    const RunResult& r = runs.front();
    const double straight_s = crowd.longest_straight_s;
    char closest[32];
    if (std::isfinite(r.closest_m)) {
      std::snprintf(closest, sizeof closest, "%.4f", r.closest_m);
    } else {
      std::snprintf(closest, sizeof closest, "> %.2f", double(kNeighbourDistance));
    }
    std::printf("| %d | %s | %d | %.3f | %.3f | %s | %ld | %zu | %.2f | %d | %ld | %.1f%% | %.0f; %.0f-%.0f | %.0f | %.2f |\n",
                crowd.count(), crowd.name.c_str(), r.arrived, r.last_arrival_s / straight_s,
                r.mean_flight_ratio, closest, r.loss_steps, r.loss_pairs,
                r.longest_blocking_s, r.agents_blocking_1s, r.blocking_agent_steps,
                100.0 * r.slowed_fraction, median(ns), *std::min_element(ns.begin(), ns.end()),
                *std::max_element(ns.begin(), ns.end()), median(cpu_ns), median(wall));
    std::fflush(stdout);
  }
  if (positions.is_open()) {
    positions.close();
    if (!positions || std::rename(partial.c_str(), o.positions_file.c_str()) != 0) {
      fail("--positions: cannot write '" + o.positions_file + "'");
    }
  }
  return 0;
}
