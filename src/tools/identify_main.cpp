// quadrotor_sim_identify: fits an airframe's rotor, motor and aerodynamic
// coefficients to a flight log (the offline runner's CSV, or a rosbag of the
// simulator's and controller's topics), prints each with its standard error,
// the open-loop replay error, and writes the fitted airframe as YAML
// (README "Identification from a flight log").
//
// Exit codes: 0 done, 1 the output could not be written, 2 bad arguments,
// files or logs.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

#include "quadrotor_sim/core/dynamics/airframe.hpp"
#include "quadrotor_sim/identification/identification.hpp"
#include "command_line.hpp"
#ifdef QS_IDENTIFY_BAG
#include "bag_flight_log.hpp"
#endif

namespace qs = quadrotor_sim;

namespace {

const char* const kUsage =
    "usage: quadrotor_sim_identify --airframe PRIOR.yaml (--csv FILE | --bag FILE.bag [--namespace NS])\n"
    "         [--window S] [--max-relative-error F] [--output FITTED.yaml]\n"
    "Fits k_f, k_m, the spin-up and spin-down time constants, rotor drag (k_dx, k_dy, k_z),\n"
    "translational lift k_h, parasitic drag (c_Dx, c_Dy, c_Dz) and flapping k_flap by linear\n"
    "least squares; mass, inertia, geometry and J_r are the prior's. Assumes no wind.\n"
    "--csv: the offline runner's CSV (with its cmd1..N columns).\n"
    "--bag: NS/command/rotor_speeds, NS/rotor_speeds, NS/odom and (optional) NS/imu, paired\n"
    "  by stamp (catkin build only).\n"
    "--window: replay window, s (default 0.5). --max-relative-error: a coefficient whose\n"
    "  standard error exceeds this fraction of it is not excited and keeps the prior's value\n"
    "  (default 0.01). --output: the fitted airframe (default: not written).\n";

using qs::cli::bad;
using qs::cli::UsageError;

double parse_positive(const std::string& text, const std::string& option) {
  const double v = qs::cli::parse_number(text, option);
  if (!(v > 0.0)) bad(option + ": '" + text + "' is not a number > 0");
  return v;
}

struct Options {
  std::string airframe, csv, bag, ns, output;
  double window = 0.5;
  qs::IdentifyOptions identify;
};

Options parse_args(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string opt = qs::cli::option_at(argv, i, kUsage);
    if (opt != "--airframe" && opt != "--csv" && opt != "--bag" && opt != "--namespace" && opt != "--window" &&
        opt != "--max-relative-error" && opt != "--output") {
      bad("unknown option '" + opt + "'");
    }
    if (i + 1 >= argc) bad(opt + ": missing value");
    const std::string val = argv[++i];
    if (opt == "--airframe") o.airframe = val;
    if (opt == "--csv") o.csv = val;
    if (opt == "--bag") o.bag = val;
    if (opt == "--namespace") o.ns = val;
    if (opt == "--output") o.output = val;
    if (opt == "--window") o.window = parse_positive(val, opt);
    if (opt == "--max-relative-error") o.identify.max_relative_error = parse_positive(val, opt);
  }
  if (o.airframe.empty()) bad("--airframe PRIOR.yaml is required");
  if (o.csv.empty() == o.bag.empty()) bad("give one of --csv FILE and --bag FILE.bag");
  if (!o.ns.empty() && o.bag.empty()) bad("--namespace goes with --bag");
#ifndef QS_IDENTIFY_BAG
  if (!o.bag.empty()) bad("--bag " + o.bag + ": this build has no rosbag support (build it with catkin)");
#endif
  return o;
}

int run(const Options& o) {
  const qs::Airframe prior = qs::load_airframe(o.airframe);
  qs::FlightLog log;
  if (!o.csv.empty()) {
    log = qs::load_flight_log_csv(o.csv, prior.rotor_count());
  } else {
#ifdef QS_IDENTIFY_BAG
    log = qs::load_flight_log_bag(o.bag, o.ns, prior.rotor_count());
#endif
  }
  const qs::Identification fit = qs::identify(log, prior, o.identify);
  std::printf("log: %zu samples; %d motor rows, %d force rows (specific force from %s), %d torque rows\n",
              log.samples.size(), fit.motor_rows, fit.force_rows,
              fit.force_from_imu ? "the IMU" : "d/dt of the velocity", fit.torque_rows);
  std::printf("%-9s %-14s %-14s %-11s %-9s %s\n", "name", "prior", "estimate", "std error", "relative", "used");
  for (const qs::Estimate& e : fit.estimates) {
    std::printf("%-9s %-14.6g %-14.6g %-11.3g %7.3f%%  %s\n", e.name.c_str(), e.prior, e.value, e.standard_error,
                100.0 * e.relative_error(), e.excited ? "excited: fitted" : "not excited: prior kept");
  }
  const qs::ReplayError prior_replay = qs::replay(log, prior, o.window);
  const qs::ReplayError fitted_replay = qs::replay(log, fit.airframe, o.window);
  std::printf("replay over %d windows of %.3g s: fitted rms position %.3g m, attitude %.3g rad (prior %.3g m, %.3g rad)\n",
              fitted_replay.windows, o.window, fitted_replay.rms_position, fitted_replay.rms_attitude,
              prior_replay.rms_position, prior_replay.rms_attitude);
  if (!o.output.empty()) {
    std::ofstream out(o.output);
    out << qs::airframe_yaml(fit);
    out.flush();
    if (!out) {
      std::cerr << "quadrotor_sim_identify: cannot write '" << o.output << "'\n";
      return 1;
    }
    std::printf("wrote %s\n", o.output.c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return quadrotor_sim::cli::guarded_main("quadrotor_sim_identify", [&] { return run(parse_args(argc, argv)); });
}
