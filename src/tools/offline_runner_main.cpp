// quadrotor_sim_offline: steps the vehicle runtime for a fixed duration with
// constant rotor commands, a schedule of them, or the flight controller
// flying a setpoint file, and writes the trajectory as CSV. No ROS master.
//
// Exit codes: 0 done, 1 the simulation failed (non-finite state, Euler
// singularity), 2 bad arguments or files.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "quadrotor_sim/control/closed_loop.hpp"
#include "quadrotor_sim/control/controller_params.hpp"
#include "quadrotor_sim/control/flight_manager.hpp"
#include "quadrotor_sim/core/dynamics/airframe.hpp"
#include "quadrotor_sim/core/dynamics/attitude.hpp"
#include "quadrotor_sim/core/runtime/vehicle_list.hpp"
#include "quadrotor_sim/core/runtime/world.hpp"
#include "command_line.hpp"
#include "sensor_csv.hpp"

namespace qs = quadrotor_sim;

namespace {

const char* const kUsage =
    "usage: quadrotor_sim_offline --airframe FILE --duration S [--dt S]\n"
    "         (--rotor-speeds W1,W2,... | --rotor-speeds-squared S1,S2,...\n"
    "          | --rotor-speeds-schedule FILE.csv\n"
    "          | --controller FILE.yaml --setpoints FILE.csv [--odom-rate HZ])\n"
    "         [--initial-position x,y,z] [--initial-rpy r,p,y] [--initial-velocity u,v,w]\n"
    "         [--initial-rates p,q,r] [--initial-rotor-speeds W1,...] [--attitude-only]\n"
    "         [--attitude-model quaternion|euler] [--no-ground] [--wind FILE.yaml] [--every N]\n"
    "         [--sensors PREFIX] [--seed N] [--output FILE]\n"
    "Writes CSV: t,x,y,z,qw,qx,qy,qz,roll,pitch,yaw,u,v,w,p,q,r,rotor1,...,rotorN,cmd1,...,cmdN\n"
    "(world ENU, body FLU, SI units, rotor speeds in rad/s, dt default 0.001 s; cmdI is the\n"
    "command rotor I flies from that row's time on, after the limits).\n"
    "--rotor-speeds-schedule: CSV t,rotor1,...,rotorN (rad/s); each row holds until the next.\n"
    "--controller with --setpoints: the flight controller (gains and flight section of the\n"
    "  file) flies the setpoints (CSV t,x,y,z,yaw; each row holds until the next), answering\n"
    "  every odometry (--odom-rate, default 100 Hz) as controller_node does in lockstep.\n"
    "--wind: {mean: [x, y, z], turbulence: {intensity, scale_length, seed}, gusts: [...]},\n"
    "  the form of the simulator's ~wind parameter (m/s, m, s).\n"
    "--world: a world file of obstacles (docs/worlds.md): the vehicle collides with its shapes, and\n"
    "  two columns follow the commands: contacts (so far) and crashed (0 or 1).\n"
    "--sensors PREFIX: the airframe's sensors sampled and written, one CSV per sensor that is on,\n"
    "  PREFIX.imu.csv, PREFIX.gps.csv, ... (without it the sensors are off and their rates unchecked).\n"
    "--seed N: the world's seed of a randomised airframe's draws (default 0); the values drawn go to\n"
    "  standard error, one line 'drawn KEY = VALUE' each (docs/airframe_keys.md).\n";

using qs::cli::bad;
using qs::cli::parse_number;
using qs::cli::parse_whole;
using qs::cli::UsageError;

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
  double dt = qs::WorldOptions().dt;  // the defaults are the World's and the vehicle's
  std::optional<std::vector<double>> rotor_speeds;
  std::optional<std::vector<double>> rotor_speeds_squared;
  std::string rotor_speeds_schedule;
  std::string controller;
  std::string wind;
  std::string world;
  std::string setpoints;
  double odom_rate = qs::WorldOptions().odom_rate;
  Eigen::Vector3d initial_position = Eigen::Vector3d::Zero();
  bool has_initial_position = false;
  Eigen::Vector3d initial_rpy = Eigen::Vector3d::Zero();
  Eigen::Vector3d initial_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d initial_rates = Eigen::Vector3d::Zero();
  std::optional<std::vector<double>> initial_rotor_speeds;
  bool attitude_only = false;
  qs::AttitudeModel attitude_model = qs::AttitudeModel::kQuaternion;
  bool ground = qs::VehicleOptions().simulator.ground;
  long every = 1;
  std::string sensors;
  std::string output;
  int seed = qs::WorldOptions().seed;
};

Options parse_args(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string opt = qs::cli::option_at(argv, i, kUsage);
    if (opt == "--attitude-only") {
      o.attitude_only = true;
      continue;
    }
    if (opt == "--no-ground") {
      o.ground = false;
      continue;
    }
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
    } else if (opt == "--rotor-speeds-schedule") {
      o.rotor_speeds_schedule = val;
    } else if (opt == "--controller") {
      o.controller = val;
    } else if (opt == "--setpoints") {
      o.setpoints = val;
    } else if (opt == "--wind") {
      o.wind = val;
    } else if (opt == "--world") {
      o.world = val;
    } else if (opt == "--odom-rate") {
      o.odom_rate = parse_number(val, opt);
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
      o.every = parse_whole(val, opt, 1);
    } else if (opt == "--sensors") {
      o.sensors = val;
    } else if (opt == "--output") {
      o.output = val;
    } else if (opt == "--seed") {
      o.seed = static_cast<int>(parse_whole(val, opt, 0, std::numeric_limits<int>::max()));
    } else {
      bad("unknown option '" + opt + "'");
    }
  }
  if (o.airframe.empty()) bad("--airframe FILE is required");
  if (o.duration < 0.0) bad("--duration S is required and must be >= 0");
  {
    // The step's range is the World's option table's, as for every front end.
    qs::WorldOptions world;
    world.dt = o.dt;
    try {
      qs::check_options(qs::world_option_table(), world, "--", true);
    } catch (const qs::ConfigError& e) {
      bad(e.what());
    }
  }
  const int sources = (o.rotor_speeds ? 1 : 0) + (o.rotor_speeds_squared ? 1 : 0) +
                      (o.rotor_speeds_schedule.empty() ? 0 : 1) + (o.controller.empty() ? 0 : 1);
  if (sources > 1) {
    bad("give one of --rotor-speeds, --rotor-speeds-squared, --rotor-speeds-schedule and --controller");
  }
  if (sources == 0) {
    bad("--rotor-speeds W1,W2,... (or --rotor-speeds-squared, --rotor-speeds-schedule, --controller) is required");
  }
  if (o.controller.empty() != o.setpoints.empty()) bad("--controller and --setpoints go together");
  if (!(o.odom_rate > 0.0)) bad("--odom-rate: must be > 0");
  return o;
}

/// A row of the CSV: the state, the held command and, with a world, the
/// contacts so far and the crash flag.
void write_row(std::ostream& out, double t, const qs::Vehicle& vehicle, qs::AttitudeModel model, bool world) {
  const qs::State& x = vehicle.state();
  const qs::RotorVector& command = vehicle.held_command();
  qs::Euler e;
  if (model == qs::AttitudeModel::kEuler) {
    e = {qs::wrap_angle(x.euler.x()), qs::wrap_angle(x.euler.y()), qs::wrap_angle(x.euler.z())};
  } else {
    e = qs::euler_from_quaternion(x.attitude);
  }
  char buf[64];
  // 17 significant digits: every double reads back as the same bits, so a
  // run can be compared with another front end's (Python's) to the last bit.
  auto put = [&](double v) {
    std::snprintf(buf, sizeof buf, ",%.17g", v);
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
  for (int k = 0; k < command.size(); ++k) put(command(k));
  if (world) out << ',' << vehicle.counters().collisions << ',' << (vehicle.crashed() ? 1 : 0);
  out << '\n';
}

/// Rows t,rotor1..rotorN of rotor speeds, each holding until the next.
struct RotorSchedule {
  std::vector<double> t;
  std::vector<qs::RotorVector> speeds;
  /// The row in force at time `now` (-1 before the first), rows within 1e-6 s counting as reached.
  int index_at(double now) const {
    int i = -1;
    while (i + 1 < static_cast<int>(t.size()) && t[i + 1] <= now + 1e-6) ++i;
    return i;
  }
};

RotorSchedule load_rotor_schedule(const std::string& path, int n) {
  std::ifstream file(path);
  if (!file) bad("--rotor-speeds-schedule: cannot open '" + path + "'");
  std::string line;
  std::string header = "t";
  for (int i = 1; i <= n; ++i) header += ",rotor" + std::to_string(i);
  if (!std::getline(file, line) || (line.empty() ? line : line.substr(0, line.find_last_not_of('\r') + 1)) != header) {
    bad(path + ": line 1: expected the header " + header);
  }
  RotorSchedule s;
  for (int number = 2; std::getline(file, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::string where = path + ": line " + std::to_string(number);
    const std::vector<double> v = parse_list(line, where);
    if (static_cast<int>(v.size()) != n + 1) {
      bad(where + ": expected " + std::to_string(n + 1) + " values, got " + std::to_string(v.size()));
    }
    if (!s.t.empty() && !(v[0] > s.t.back())) bad(where + ": t must increase from row to row");
    s.t.push_back(v[0]);
    s.speeds.push_back(to_rotor_vector(std::vector<double>(v.begin() + 1, v.end()), n, where));
  }
  if (s.t.empty()) bad(path + ": no rows after the header");
  return s;
}

int run(const Options& o) {
  qs::Airframe airframe = qs::load_airframe(o.airframe);
  const int n = airframe.rotor_count();
  const bool closed_loop = !o.controller.empty();

  qs::RotorVector constant;
  RotorSchedule schedule;
  if (o.rotor_speeds) {
    constant = to_rotor_vector(*o.rotor_speeds, n, "--rotor-speeds");
  } else if (o.rotor_speeds_squared) {
    const qs::RotorVector squared =
        to_rotor_vector(*o.rotor_speeds_squared, n, "--rotor-speeds-squared");
    if (squared.minCoeff() < 0.0) bad("--rotor-speeds-squared: values must be >= 0");
    constant = squared.cwiseSqrt();
  } else if (!o.rotor_speeds_schedule.empty()) {
    schedule = load_rotor_schedule(o.rotor_speeds_schedule, n);
  }

  qs::WorldOptions world_options;
  world_options.dt = o.dt;
  world_options.odom_rate = closed_loop ? o.odom_rate : 0.0;
  world_options.imu_rate = o.sensors.empty() ? 0.0 : -1.0;  // the airframe's own when written
  world_options.status_rate = 0.0;
  world_options.world = o.world;  // throws ConfigError naming the file and the key
  world_options.seed = o.seed;
  qs::World world(world_options);  // throws ConfigError for a rate above the physics rate

  qs::VehicleOptions vehicle_options;
  vehicle_options.simulator.model.attitude_model = o.attitude_model;
  vehicle_options.simulator.model.attitude_only = o.attitude_only;
  vehicle_options.simulator.ground = o.ground;
  vehicle_options.restart_on_failure = false;  // a failed step ends the run (exit 1)
  // Sensors are sampled only when they are written.
  if (o.sensors.empty()) vehicle_options.sensors.enabled = false;
  if (!o.wind.empty()) vehicle_options.wind = qs::load_wind(o.wind);  // throws ConfigError
  vehicle_options.initial_position =
      o.has_initial_position ? o.initial_position : Eigen::Vector3d(0.0, 0.0, airframe.ground_height);
  vehicle_options.initial_yaw = o.initial_rpy.z();
  // Open loop, the commands are held for the whole run; closed loop, the
  // controller answers every odometry, and the timeout is the simulator node's.
  if (!closed_loop) vehicle_options.command_timeout = 1e300;
  qs::Vehicle& vehicle = world.add_vehicle(airframe, vehicle_options);  // a randomised airframe drawn
  for (const auto& [key, value] : vehicle.airframe().drawn) {
    std::ostringstream line;  // 17 digits: the double itself
    line << "quadrotor_sim_offline: drawn " << key << " = " << std::setprecision(17) << value << '\n';
    std::cerr << line.str();
  }
  for (const std::string& why : qs::unfelt_wind({&vehicle}, vehicle_options.wind)) {
    std::cerr << "quadrotor_sim_offline: warning: --wind: " << why << '\n';
  }

  std::unique_ptr<qs::FlightManager> manager;
  if (closed_loop) {
    manager = std::make_unique<qs::FlightManager>(airframe, qs::load_controller_params(o.controller),
                                                  qs::load_flight_params(o.controller),
                                                  [](qs::FlightManager::Severity s, const std::string& what) {
                                                    if (s == qs::FlightManager::Severity::kWarn) {
                                                      std::cerr << "quadrotor_sim_offline: warning: " << what << '\n';
                                                    }
                                                  });
    manager->set_schedule(qs::load_setpoint_schedule(o.setpoints));
  }

  qs::State x0 = vehicle.state();
  const qs::Euler rpy{o.initial_rpy.x(), o.initial_rpy.y(), o.initial_rpy.z()};
  x0.attitude = qs::quaternion_from_euler(rpy);
  x0.euler = o.initial_rpy;
  x0.velocity = o.initial_velocity;
  x0.body_rates = o.initial_rates;
  if (o.initial_rotor_speeds) {
    x0.rotor_speeds = to_rotor_vector(*o.initial_rotor_speeds, n, "--initial-rotor-speeds");
  } else if (constant.size() == n) {
    x0.rotor_speeds = constant;
  }
  vehicle.place(x0);

  auto command = [&](const qs::RotorVector& speeds) {
    if (vehicle.command(speeds).clamped) {
      std::cerr << "quadrotor_sim_offline: warning: rotor commands limited to [" << vehicle.airframe().min_speed
                << ", " << vehicle.airframe().max_speed << "] rad/s\n";
    }
  };
  if (constant.size() == n) command(constant);
  std::optional<qs::cli::SensorCsv> sensor_csv;
  if (!o.sensors.empty()) sensor_csv.emplace(o.sensors, vehicle.sensors());

  std::ofstream file;
  if (!o.output.empty()) {
    file.open(o.output);
    if (!file) bad("--output: cannot write '" + o.output + "'");
  }
  std::ostream& out = o.output.empty() ? std::cout : file;

  out << "t,x,y,z,qw,qx,qy,qz,roll,pitch,yaw,u,v,w,p,q,r";
  for (int i = 1; i <= n; ++i) out << ",rotor" << i;
  for (int i = 1; i <= n; ++i) out << ",cmd" << i;
  if (!o.world.empty()) out << ",contacts,crashed";
  out << '\n';

  const long steps = std::lround(o.duration / o.dt);
  const std::vector<qs::FlightManager*> managers = {manager.get()};
  int row = -1;
  // The schedule's row in force at the current time, commanded before the
  // CSV row is written, so that the row's cmd columns are what the next
  // step flies.
  auto follow_schedule = [&] {
    if (schedule.t.empty()) return;
    const int i = schedule.index_at(world.time());
    if (i != row && i >= 0) command(schedule.speeds[i]);
    row = i;
  };
  follow_schedule();
  write_row(out, 0.0, vehicle, o.attitude_model, !o.world.empty());
  while (world.step_count() < steps) {
    qs::step_closed_loop(world, managers);
    if (vehicle.last_step().failed) {
      out.flush();
      std::cerr << "quadrotor_sim_offline: simulation stopped: " << vehicle.last_step().error << '\n';
      return 1;
    }
    if (sensor_csv) sensor_csv->write_fresh(vehicle.sensors(), o.dt);
    follow_schedule();
    // Time as k dt, not a running sum, so rows stay on the step grid.
    if (world.step_count() % o.every == 0) {
      write_row(out, world.time(), vehicle, o.attitude_model, !o.world.empty());
    }
  }
  out.flush();
  if (!out || (sensor_csv && !sensor_csv->good())) {
    std::cerr << "quadrotor_sim_offline: writing the output failed\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return quadrotor_sim::cli::guarded_main("quadrotor_sim_offline", [&] { return run(parse_args(argc, argv)); });
}
