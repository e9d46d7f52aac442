// Scenario -> TOML (every key, units as comments) and atomic file writes.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "atomic_file.h"
#include "scenario_io.h"

namespace sidestep {

namespace {

// Shortest text that reads back as the same double; TOML spells infinity `inf`.
std::string num(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (std::isnan(v)) return "nan";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, res.ptr);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";  // keep it a float
  return s;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\', out += c;
    else if (c == '\n') out += "\\n";
    else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else out += c;
  }
  return out + "\"";
}

const char* flag(bool b) { return b ? "true" : "false"; }

}  // namespace

std::string to_toml(const Scenario& s) {
  std::ostringstream o;
  const SimParams& sim = s.sim;
  const ModelParams& m = s.model;
  const OpinionParams& p = s.opinion;
  o << "name = " << quoted(s.name) << "\n\n";
  o << "[sim]\n"
    << "dt = " << num(sim.dt) << "  # s, integration step\n"
    << "duration = " << num(sim.duration) << "  # s, stop even if not everyone has arrived\n"
    << "seed = " << sim.seed << "  # heading noise seed\n\n";
  o << "[model]\n"
    << "speed = " << num(m.speed) << "  # m/s, v\n"
    << "radius = " << num(m.radius) << "  # m, r, safety margin\n"
    << "cbf_alpha = " << num(m.cbf_alpha) << "  # 1/s, CBF class-K gain\n"
    << "heading_gain = " << num(m.heading_gain) << "  # 1/s, k; inf: heading = safe heading\n"
    << "max_turn_rate = " << num(m.max_turn_rate) << "  # rad/s; inf: no limit\n"
    << "noise_std = " << num(m.noise_std) << "  # rad per step (rad/sqrt(s) if per sqrt time)\n"
    << "noise_per_sqrt_time = " << flag(m.noise_per_sqrt_time) << "\n"
    << "goal_tolerance = " << num(m.goal_tolerance) << "  # m\n"
    << "blocking_rate_eps = " << num(m.blocking_rate_eps) << "  # rad/s\n"
    << "sensing_radius = " << num(m.sensing_radius) << "  # m; inf: every pair interacts\n"
    << "separation_tolerance = " << num(m.separation_tolerance) << "  # m\n\n";
  o << "[opinion]\n"
    << "enabled = " << flag(p.enabled) << "\n"
    << "communication = " << flag(p.communication) << "  # false: estimate (E11)\n"
    << "damping = " << num(p.damping) << "  # 1/s, d\n"
    << "self_weight = " << num(p.self_weight) << "  # a (paper: alpha)\n"
    << "other_weight = " << num(p.other_weight) << "  # gamma\n"
    << "k1 = " << num(p.k1) << "  # rad/s^2\n"
    << "k2 = " << num(p.k2) << "  # rad/s\n"
    << "kz = " << num(p.kz) << "\n"
    << "estimate_tau = " << num(p.estimate_tau) << "  # s; 0: raw estimate\n";
  for (const AircraftDef& a : s.aircraft) {
    o << "\n[[aircraft]]\n"
      << "name = " << quoted(a.name) << "\n"
      << "start = [" << num(a.start[0]) << ", " << num(a.start[1]) << "]  # m\n"
      << "target = [" << num(a.target[0]) << ", " << num(a.target[1]) << "]  # m\n"
      << "bias = " << num(a.bias) << "\n";
    if (a.speed) o << "speed = " << num(*a.speed) << "  # m/s\n";
    if (a.heading) o << "heading = " << num(*a.heading) << "  # rad\n";
  }
  return o.str();
}

std::string write_file_atomically(const std::string& path, std::string_view text) {
  AtomicFile file(path);
  if (!file.ok()) return path + ": cannot write the output file";
  file.stream().write(text.data(), static_cast<std::streamsize>(text.size()));
  return file.commit();
}

}  // namespace sidestep
