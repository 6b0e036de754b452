// quadrotor_sim_offline: runs the physics core for a fixed duration with
// constant rotor commands and writes the trajectory as CSV. No ROS master.
//
// Exit codes: 0 done, 1 the simulation failed (non-finite state, Euler
// singularity), 2 bad arguments or files.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "quadrotor_sim/core/airframe.hpp"
#include "quadrotor_sim/core/attitude.hpp"
#include "quadrotor_sim/core/model.hpp"

namespace qs = quadrotor_sim;

namespace {

const char* const kUsage =
    "usage: quadrotor_sim_offline --airframe FILE --duration S [--dt S]\n"
    "         (--rotor-speeds W1,W2,... | --rotor-speeds-squared S1,S2,...)\n"
    "         [--initial-position x,y,z] [--initial-rpy r,p,y] [--initial-velocity u,v,w]\n"
    "         [--initial-rates p,q,r] [--initial-rotor-speeds W1,...] [--attitude-only]\n"
    "         [--attitude-model quaternion|euler] [--no-ground] [--every N] [--output FILE]\n"
    "Writes CSV: t,x,y,z,qw,qx,qy,qz,roll,pitch,yaw,u,v,w,p,q,r,rotor1,...,rotorN\n"
    "(world ENU, body FLU, SI units, rotor speeds in rad/s, dt default 0.001 s).\n";

struct UsageError {
  std::string message;
};

[[noreturn]] void bad(const std::string& message) { throw UsageError{message}; }

double parse_number(const std::string& text, const std::string& option) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    bad(option + ": '" + text + "' is not a number");
  }
  if (used != text.size()) bad(option + ": '" + text + "' is not a number");
  if (!std::isfinite(value)) bad(option + ": '" + text + "' is not finite");
  return value;
}

std::vector<double> parse_list(const std::string& text, const std::string& option) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(parse_number(item, option));
  if (out.empty()) bad(option + ": expected a comma-separated list of numbers");
  return out;
}

Eigen::Vector3d parse_vector3(const std::string& text, const std::string& option) {
  const std::vector<double> v = parse_list(text, option);
  if (v.size() != 3) bad(option + ": expected 3 comma-separated numbers, got " + std::to_string(v.size()));
  return {v[0], v[1], v[2]};
}

qs::RotorVector to_rotor_vector(const std::vector<double>& v, int n, const std::string& option) {
  if (static_cast<int>(v.size()) != n) {
    bad(option + ": the airframe has " + std::to_string(n) + " rotors, got " +
        std::to_string(v.size()) + " values");
  }
  qs::RotorVector out(n);
  for (int i = 0; i < n; ++i) out(i) = v[i];
  return out;
}

struct Options {
  std::string airframe;
  double duration = -1.0;
  double dt = 0.001;
  std::optional<std::vector<double>> rotor_speeds;
  std::optional<std::vector<double>> rotor_speeds_squared;
  Eigen::Vector3d initial_position = Eigen::Vector3d::Zero();
  bool has_initial_position = false;
  Eigen::Vector3d initial_rpy = Eigen::Vector3d::Zero();
  Eigen::Vector3d initial_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d initial_rates = Eigen::Vector3d::Zero();
  std::optional<std::vector<double>> initial_rotor_speeds;
  bool attitude_only = false;
  qs::AttitudeModel attitude_model = qs::AttitudeModel::kQuaternion;
  bool ground = true;
  long every = 1;
  std::string output;
};

Options parse_args(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string opt = argv[i];
    if (opt == "--help" || opt == "-h") {
      std::cout << kUsage;
      std::exit(0);
    }
    if (opt == "--attitude-only") {
      o.attitude_only = true;
      continue;
    }
    if (opt == "--no-ground") {
      o.ground = false;
      continue;
    }
    if (opt.rfind("--", 0) != 0) bad("unexpected argument '" + opt + "'");
    if (i + 1 >= argc) bad(opt + ": missing value");
    const std::string val = argv[++i];
    if (opt == "--airframe") {
      o.airframe = val;
    } else if (opt == "--duration") {
      o.duration = parse_number(val, opt);
    } else if (opt == "--dt") {
      o.dt = parse_number(val, opt);
    } else if (opt == "--rotor-speeds") {
      o.rotor_speeds = parse_list(val, opt);
    } else if (opt == "--rotor-speeds-squared") {
      o.rotor_speeds_squared = parse_list(val, opt);
    } else if (opt == "--initial-position") {
      o.initial_position = parse_vector3(val, opt);
      o.has_initial_position = true;
    } else if (opt == "--initial-rpy") {
      o.initial_rpy = parse_vector3(val, opt);
    } else if (opt == "--initial-velocity") {
      o.initial_velocity = parse_vector3(val, opt);
    } else if (opt == "--initial-rates") {
      o.initial_rates = parse_vector3(val, opt);
    } else if (opt == "--initial-rotor-speeds") {
      o.initial_rotor_speeds = parse_list(val, opt);
    } else if (opt == "--attitude-model") {
      if (val == "quaternion") {
        o.attitude_model = qs::AttitudeModel::kQuaternion;
      } else if (val == "euler") {
        o.attitude_model = qs::AttitudeModel::kEuler;
      } else {
        bad(opt + ": expected quaternion or euler, got '" + val + "'");
      }
    } else if (opt == "--every") {
      const double every = parse_number(val, opt);
      if (every < 1 || every != std::floor(every)) bad(opt + ": expected a whole number >= 1");
      o.every = static_cast<long>(every);
    } else if (opt == "--output") {
      o.output = val;
    } else {
      bad("unknown option '" + opt + "'");
    }
  }
  if (o.airframe.empty()) bad("--airframe FILE is required");
  if (o.duration < 0.0) bad("--duration S is required and must be >= 0");
  if (!(o.dt > 0.0)) bad("--dt: must be > 0");
  if (o.rotor_speeds && o.rotor_speeds_squared) {
    bad("give --rotor-speeds or --rotor-speeds-squared, not both");
  }
  if (!o.rotor_speeds && !o.rotor_speeds_squared) {
    bad("--rotor-speeds W1,W2,... (or --rotor-speeds-squared) is required");
  }
  return o;
}

void write_row(std::ostream& out, double t, const qs::State& x, qs::AttitudeModel model) {
  qs::Euler e;
  if (model == qs::AttitudeModel::kEuler) {
    e = {qs::wrap_angle(x.euler.x()), qs::wrap_angle(x.euler.y()), qs::wrap_angle(x.euler.z())};
  } else {
    e = qs::euler_from_quaternion(x.attitude);
  }
  char buf[64];
  auto put = [&](double v) {
    std::snprintf(buf, sizeof buf, ",%.12g", v);
    out << buf;
  };
  std::snprintf(buf, sizeof buf, "%.9g", t);
  out << buf;
  for (int k = 0; k < 3; ++k) put(x.position(k));
  put(x.attitude.w());
  put(x.attitude.x());
  put(x.attitude.y());
  put(x.attitude.z());
  put(e.phi);
  put(e.theta);
  put(e.psi);
  for (int k = 0; k < 3; ++k) put(x.velocity(k));
  for (int k = 0; k < 3; ++k) put(x.body_rates(k));
  for (int k = 0; k < x.rotor_speeds.size(); ++k) put(x.rotor_speeds(k));
  out << '\n';
}

int run(const Options& o) {
  qs::Airframe airframe = qs::load_airframe(o.airframe);
  const int n = airframe.rotor_count();

  qs::Input input;
  if (o.rotor_speeds) {
    input.rotor_speed_commands = to_rotor_vector(*o.rotor_speeds, n, "--rotor-speeds");
  } else {
    const qs::RotorVector squared =
        to_rotor_vector(*o.rotor_speeds_squared, n, "--rotor-speeds-squared");
    if (squared.minCoeff() < 0.0) bad("--rotor-speeds-squared: values must be >= 0");
    input.rotor_speed_commands = squared.cwiseSqrt();
  }

  qs::SimulatorOptions sim_options;
  sim_options.model.attitude_model = o.attitude_model;
  sim_options.model.attitude_only = o.attitude_only;
  sim_options.ground = o.ground;
  qs::Simulator sim(airframe, sim_options);

  const qs::RotorVector clamped = sim.model().clamp_speeds(input.rotor_speed_commands);
  if (!clamped.isApprox(input.rotor_speed_commands)) {
    std::cerr << "quadrotor_sim_offline: warning: rotor commands limited to ["
              << airframe.min_speed << ", " << airframe.max_speed << "] rad/s\n";
  }

  qs::State x0;
  x0.position = o.has_initial_position ? o.initial_position
                                       : Eigen::Vector3d(0.0, 0.0, airframe.ground_height);
  const qs::Euler rpy{o.initial_rpy.x(), o.initial_rpy.y(), o.initial_rpy.z()};
  x0.attitude = qs::quaternion_from_euler(rpy);
  x0.euler = o.initial_rpy;
  x0.velocity = o.initial_velocity;
  x0.body_rates = o.initial_rates;
  x0.rotor_speeds = o.initial_rotor_speeds
                        ? to_rotor_vector(*o.initial_rotor_speeds, n, "--initial-rotor-speeds")
                        : clamped;
  sim.reset(x0);

  std::ofstream file;
  if (!o.output.empty()) {
    file.open(o.output);
    if (!file) bad("--output: cannot write '" + o.output + "'");
  }
  std::ostream& out = o.output.empty() ? std::cout : file;

  out << "t,x,y,z,qw,qx,qy,qz,roll,pitch,yaw,u,v,w,p,q,r";
  for (int i = 1; i <= n; ++i) out << ",rotor" << i;
  out << '\n';

  const long steps = std::lround(o.duration / o.dt);
  write_row(out, 0.0, sim.state(), o.attitude_model);
  for (long k = 1; k <= steps; ++k) {
    const qs::StepStatus status = sim.step(input, o.dt);
    if (status != qs::StepStatus::kOk) {
      out.flush();
      std::cerr << "quadrotor_sim_offline: simulation stopped: " << sim.last_error() << '\n';
      return 1;
    }
    // Time as k dt, not a running sum, so rows stay on the step grid.
    if (k % o.every == 0) write_row(out, static_cast<double>(k) * o.dt, sim.state(), o.attitude_model);
  }
  out.flush();
  if (!out) {
    std::cerr << "quadrotor_sim_offline: writing the output failed\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(parse_args(argc, argv));
  } catch (const UsageError& e) {
    std::cerr << "quadrotor_sim_offline: " << e.message << " (see --help)\n";
    return 2;
  } catch (const qs::AirframeError& e) {
    std::cerr << "quadrotor_sim_offline: " << e.what() << '\n';
    return 2;
  }
}
