// Flight logs: the offline runner's CSV read as a FlightLog, and a log
// replayed on an airframe to judge a fit.
#include "quadrotor_sim/identification/identification.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "quadrotor_sim/core/aero/aerodynamics.hpp"
#include "quadrotor_sim/core/dynamics/model.hpp"

namespace quadrotor_sim {

using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;


// ---------------------------------------------------------------------------
// The offline runner's CSV.

FlightLog load_flight_log_csv(const std::string& path, int rotor_count) {
  std::ifstream file(path);
  if (!file) throw IdentificationError(path + ": cannot open");
  std::string line;
  if (!std::getline(file, line)) throw IdentificationError(path + ": empty, expected a header line");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  std::map<std::string, int> column;
  {
    std::stringstream in(line);
    std::string name;
    for (int i = 0; std::getline(in, name, ','); ++i) column[name] = i;
  }
  std::vector<std::string> needed{"t", "x", "y", "z", "qw", "qx", "qy", "qz", "u", "v", "w", "p", "q", "r"};
  for (int i = 1; i <= rotor_count; ++i) needed.push_back("rotor" + std::to_string(i));
  for (int i = 1; i <= rotor_count; ++i) needed.push_back("cmd" + std::to_string(i));
  std::vector<int> at;
  for (const std::string& name : needed) {
    const auto it = column.find(name);
    if (it == column.end()) {
      throw IdentificationError(path + ": line 1: no column '" + name + "' (the airframe has " +
                                std::to_string(rotor_count) + " rotors; rotor1..N and cmd1..N are needed)");
    }
    at.push_back(it->second);
  }
  FlightLog log;
  std::vector<double> v;
  for (int number = 2; std::getline(file, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    v.clear();
    std::stringstream in(line);
    std::string item;
    while (std::getline(in, item, ',')) {
      char* end = nullptr;
      const double x = std::strtod(item.c_str(), &end);
      if (item.empty() || *end != '\0' || !std::isfinite(x)) {
        throw IdentificationError(path + ": line " + std::to_string(number) + ": '" + item +
                                  "' is not a finite number");
      }
      v.push_back(x);
    }
    if (v.size() != column.size()) {
      throw IdentificationError(path + ": line " + std::to_string(number) + ": expected " +
                                std::to_string(column.size()) + " values, got " + std::to_string(v.size()));
    }
    auto get = [&](int k) { return v[at[k]]; };
    FlightSample s;
    s.t = get(0);
    s.position = Vector3d(get(1), get(2), get(3));
    s.attitude = Eigen::Quaterniond(get(4), get(5), get(6), get(7)).normalized();
    s.velocity = Vector3d(get(8), get(9), get(10));
    s.body_rates = Vector3d(get(11), get(12), get(13));
    s.rotor_speeds.resize(rotor_count);
    s.command.resize(rotor_count);
    for (int i = 0; i < rotor_count; ++i) {
      s.rotor_speeds(i) = get(14 + i);
      s.command(i) = get(14 + rotor_count + i);
    }
    if (!log.samples.empty() && !(s.t > log.samples.back().t)) {
      throw IdentificationError(path + ": line " + std::to_string(number) + ": t must increase from row to row");
    }
    log.samples.push_back(s);
  }
  return log;
}


// ---------------------------------------------------------------------------

ReplayError replay(const FlightLog& log, const Airframe& airframe, double window) {
  if (!(window > 0.0)) throw IdentificationError("the replay window must be > 0 s");
  const std::vector<FlightSample>& s = log.samples;
  const int n = static_cast<int>(s.size());
  constexpr double kMaxStep = 0.001;  // s, the simulator's default physics step
  ReplayError out;
  double sum_p = 0.0, sum_a = 0.0;
  int start = 0;
  while (start + 1 < n) {
    Simulator sim(airframe);
    State x;
    x.position = s[start].position;
    x.attitude = s[start].attitude;
    x.velocity = s[start].velocity;
    x.body_rates = s[start].body_rates;
    x.rotor_speeds = s[start].rotor_speeds;
    sim.reset(x, s[start].t);
    int k = start;
    bool failed = false;
    while (k + 1 < n && s[k + 1].t <= s[start].t + window + 1e-9) {
      Input u;
      u.rotor_speed_commands = s[k].command;
      const double h = s[k + 1].t - s[k].t;
      const int steps = std::max(1, static_cast<int>(std::ceil(h / kMaxStep - 1e-9)));
      for (int j = 0; j < steps && !failed; ++j) failed = sim.step(u, h / steps) != StepStatus::kOk;
      if (failed) break;
      ++k;
      const State& y = sim.state();
      const double dp = (y.position - s[k].position).norm();
      const double da = y.attitude.angularDistance(s[k].attitude);
      sum_p += dp * dp;
      sum_a += da * da;
      out.max_position = std::max(out.max_position, dp);
      ++out.samples;
    }
    if (k == start) break;  // a window shorter than one interval
    ++out.windows;
    start = k;
  }
  if (out.samples == 0) throw IdentificationError("the log is too short to replay");
  out.rms_position = std::sqrt(sum_p / out.samples);
  out.rms_attitude = std::sqrt(sum_a / out.samples);
  return out;
}


}  // namespace quadrotor_sim
