#include "quadrotor_sim/nodes/simulator_node.hpp"

#include <ros/callback_queue.h>
#include <ros/package.h>
#include <rosgraph_msgs/Clock.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace quadrotor_sim {
namespace {

double positive_param(const ros::NodeHandle& pnh, const std::string& name, double fallback) {
  double value = fallback;
  pnh.param(name, value, fallback);
  if (!(std::isfinite(value) && value > 0.0)) {
    throw std::runtime_error("parameter ~" + name + " must be > 0, got " + std::to_string(value));
  }
  return value;
}

Eigen::Vector3d vector3_param(const ros::NodeHandle& pnh, const std::string& name,
                              const Eigen::Vector3d& fallback) {
  std::vector<double> v;
  if (!pnh.getParam(name, v)) return fallback;
  if (v.size() != 3 || !std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2])) {
    throw std::runtime_error("parameter ~" + name + " must be a list of 3 finite numbers");
  }
  return {v[0], v[1], v[2]};
}

std::string default_airframe() {
  const std::string share = ros::package::getPath("quadrotor_sim");
  return share + "/config/airframes/hummingbird_x.yaml";
}

}  // namespace

SimulatorNode::SimulatorNode(ros::NodeHandle nh, ros::NodeHandle pnh) {
  loop_.dt = positive_param(pnh, "dt", 0.001);
  loop_.odom_rate = positive_param(pnh, "odom_rate", 100.0);
  loop_.imu_rate = positive_param(pnh, "imu_rate", 200.0);
  loop_.status_rate = positive_param(pnh, "status_rate", 10.0);
  loop_.clock_rate = positive_param(pnh, "clock_rate", 1000.0);
  loop_.command_timeout = positive_param(pnh, "command_timeout", 0.5);
  pnh.param("real_time_factor", loop_.real_time_factor, 1.0);
  if (!(std::isfinite(loop_.real_time_factor) && loop_.real_time_factor >= 0.0)) {
    throw std::runtime_error("parameter ~real_time_factor must be >= 0 (0: as fast as possible)");
  }
  pnh.param("lockstep", loop_.lockstep, false);
  bool use_sim_time = false;
  ros::param::param("/use_sim_time", use_sim_time, false);
  bool publish_clock = use_sim_time;
  pnh.param("publish_clock", publish_clock, use_sim_time);
  loop_.time_source = publish_clock  ? TimeSource::kOwnClock
                      : use_sim_time ? TimeSource::kFollowClock
                                     : TimeSource::kWallClock;
  if (loop_.lockstep && loop_.time_source != TimeSource::kOwnClock) {
    ROS_WARN("~lockstep needs the simulator to own sim time (/use_sim_time true and "
             "~publish_clock true): running without lockstep");
    loop_.lockstep = false;
  }

  std::string airframe_path;
  pnh.param("airframe", airframe_path, default_airframe());
  const Airframe airframe = load_airframe(airframe_path);  // throws AirframeError

  VehicleConfig vc;
  pnh.param("world_frame", vc.world_frame, std::string("world"));
  std::string ns = nh.getNamespace();
  while (!ns.empty() && ns.front() == '/') ns.erase(0, 1);
  vc.name = ns;
  pnh.param("body_frame", vc.body_frame, ns.empty() ? std::string("base_link") : ns + "/base_link");
  vc.initial_position =
      vector3_param(pnh, "initial_position", Eigen::Vector3d(0.0, 0.0, airframe.ground_height));
  pnh.param("initial_yaw", vc.initial_yaw, 0.0);
  vc.command_timeout = loop_.command_timeout;
  pnh.param("start_at_hover", vc.start_at_hover, false);
  pnh.param("imu/accel_noise", vc.imu_noise.accel_noise, 0.0);
  pnh.param("imu/gyro_noise", vc.imu_noise.gyro_noise, 0.0);
  vc.imu_noise.accel_bias = vector3_param(pnh, "imu/accel_bias", Eigen::Vector3d::Zero());
  vc.imu_noise.gyro_bias = vector3_param(pnh, "imu/gyro_bias", Eigen::Vector3d::Zero());
  int seed = 0;
  pnh.param("imu/seed", seed, 0);
  vc.imu_noise.seed = static_cast<std::uint32_t>(seed);
  if (vc.imu_noise.accel_noise < 0.0 || vc.imu_noise.gyro_noise < 0.0) {
    throw std::runtime_error("parameters ~imu/accel_noise and ~imu/gyro_noise must be >= 0");
  }
  vehicles_.push_back(std::make_unique<SimulatedVehicle>(nh, vc, airframe));

  if (loop_.time_source == TimeSource::kOwnClock) {
    clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
  }
  pnh.param("start_paused", paused_, false);
  pause_srv_ = nh.advertiseService("pause", &SimulatorNode::on_pause, this);
  unpause_srv_ = nh.advertiseService("unpause", &SimulatorNode::on_unpause, this);
  if (paused_) ROS_INFO("paused: call %s to start", unpause_srv_.getService().c_str());
  std::string timing = "wall time, real time";
  if (loop_.time_source == TimeSource::kFollowClock) timing = "following /clock";
  if (loop_.time_source == TimeSource::kOwnClock) {
    timing = loop_.lockstep ? "own /clock, lockstep"
             : loop_.real_time_factor > 0.0
                 ? "own /clock at " + std::to_string(loop_.real_time_factor) + " x real time"
                 : "own /clock, as fast as possible";
  }
  ROS_INFO("simulating %s (%d rotors) from %s: dt %g s, odom %g Hz, imu %g Hz, %s",
           vc.body_frame.c_str(), airframe.rotor_count(), airframe_path.c_str(), loop_.dt,
           loop_.odom_rate, loop_.imu_rate, timing.c_str());
}

long SimulatorNode::steps_per(double rate, const char* name) const {
  const double exact = 1.0 / (rate * loop_.dt);
  const long steps = std::max(1L, std::lround(exact));
  if (std::abs(exact - static_cast<double>(steps)) > 1e-6 * exact) {
    ROS_WARN("~%s %g Hz is not a whole number of %g s steps: using %g Hz", name, rate, loop_.dt,
             1.0 / (static_cast<double>(steps) * loop_.dt));
  }
  return steps;
}

ros::Time SimulatorNode::stamp_at(long steps) const {
  // k dt, not a running sum: stamps stay exactly on the step grid.
  return origin_ + ros::Duration(static_cast<double>(steps) * loop_.dt);
}

void SimulatorNode::pace(long steps) {
  double factor = loop_.real_time_factor;
  if (loop_.time_source == TimeSource::kWallClock) factor = 1.0;
  if (factor <= 0.0) return;
  const double sim_elapsed = static_cast<double>(steps - paced_from_steps_) * loop_.dt;
  const ros::WallTime due = wall_origin_ + ros::WallDuration(sim_elapsed / factor);
  const ros::WallDuration ahead = due - ros::WallTime::now();
  if (ahead.toSec() > 0.0005) {
    ros::getGlobalCallbackQueue()->callAvailable(ahead);
  } else if (ahead.toSec() < -1.0) {
    // Far behind (a busy machine, a debugger): do not try to catch up.
    wall_origin_ = ros::WallTime::now();
    paced_from_steps_ = steps;
  }
}

void SimulatorNode::wait_for_commands(const ros::Time& stamp) {
  ros::CallbackQueue* queue = ros::getGlobalCallbackQueue();
  ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(loop_.command_timeout);
  while (ros::ok()) {
    bool all = true;
    for (const auto& v : vehicles_) all = all && v->has_command_for(stamp);
    if (all) return;
    const ros::WallTime now = ros::WallTime::now();
    if (now >= deadline) {
      bool any_never = false;
      for (const auto& v : vehicles_) {
        if (!v->ever_commanded()) {
          // Before the first command, send the odometry again until a
          // controller answers: the first one may have been missed while it
          // was connecting.
          any_never = true;
          v->publish_odometry(stamp);
        }
      }
      if (!any_never) {
        if (lockstep_log_.ready()) {
          ROS_WARN("lockstep: no command stamped %.3f within %.2f s (wall): going on with the last one",
                   stamp.toSec(), loop_.command_timeout);
        }
        return;
      }
      if (lockstep_log_.ready()) {
        ROS_INFO("lockstep: waiting for a first rotor command (sim time held at %.3f s)", stamp.toSec());
      }
      deadline = now + ros::WallDuration(0.1);
    }
    queue->callAvailable(ros::WallDuration(0.0005));
  }
}

bool SimulatorNode::on_pause(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  paused_ = true;
  ROS_INFO("paused");
  return true;
}

bool SimulatorNode::on_unpause(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  paused_ = false;
  ROS_INFO("running");
  return true;
}

void SimulatorNode::run() {
  const long odom_every = steps_per(loop_.odom_rate, "odom_rate");
  const long imu_every = steps_per(loop_.imu_rate, "imu_rate");
  const long status_every = steps_per(loop_.status_rate, "status_rate");
  const long clock_every = steps_per(std::min(loop_.clock_rate, 1.0 / loop_.dt), "clock_rate");
  ros::CallbackQueue* queue = ros::getGlobalCallbackQueue();

  if (loop_.time_source == TimeSource::kWallClock) {
    origin_ = ros::Time::now();
  } else if (loop_.time_source == TimeSource::kFollowClock) {
    ROS_INFO("waiting for /clock");
    while (ros::ok() && ros::Time::now().isZero()) queue->callAvailable(ros::WallDuration(0.01));
    origin_ = ros::Time::now();
  } else {
    origin_ = ros::Time(0, 0);
  }
  wall_origin_ = ros::WallTime::now();
  ros::WallTime rtf_wall = wall_origin_;
  long rtf_steps = 0;
  double measured_rtf = 0.0;

  long k = 0;
  while (ros::ok()) {
    queue->callAvailable();
    if (paused_) {
      // Hold sim time; pacing starts again from here.
      queue->callAvailable(ros::WallDuration(0.01));
      wall_origin_ = ros::WallTime::now();
      paced_from_steps_ = k;
      continue;
    }
    if (loop_.time_source == TimeSource::kFollowClock && stamp_at(k + 1) > ros::Time::now()) {
      queue->callAvailable(ros::WallDuration(0.0005));
      continue;
    }
    const double t = static_cast<double>(k) * loop_.dt;
    for (auto& v : vehicles_) v->step(t, loop_.dt);
    ++k;
    const ros::Time stamp = stamp_at(k);

    if (loop_.time_source == TimeSource::kOwnClock && k % clock_every == 0) {
      rosgraph_msgs::Clock clock;
      clock.clock = stamp;
      clock_pub_.publish(clock);
    }
    if (k % imu_every == 0) {
      for (auto& v : vehicles_) v->publish_imu(stamp);
    }
    if (k % odom_every == 0) {
      for (auto& v : vehicles_) v->publish_odometry(stamp);
      if (loop_.lockstep) wait_for_commands(stamp);
    }
    if (k % status_every == 0) {
      const ros::WallTime now = ros::WallTime::now();
      const double wall = (now - rtf_wall).toSec();
      if (wall >= 1.0) {
        measured_rtf = static_cast<double>(k - rtf_steps) * loop_.dt / wall;
        rtf_wall = now;
        rtf_steps = k;
      }
      for (auto& v : vehicles_) v->publish_status(stamp, static_cast<double>(k) * loop_.dt, measured_rtf);
    }
    pace(k);
  }
  ROS_INFO("simulator stopped at t = %.3f s of sim time after %ld steps",
           static_cast<double>(k) * loop_.dt, k);
}

}  // namespace quadrotor_sim
