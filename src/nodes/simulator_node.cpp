#include "quadrotor_sim/nodes/simulator_node.hpp"

#include <ros/callback_queue.h>
#include <rosgraph_msgs/Clock.h>

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace quadrotor_sim {
namespace {

/// An int or a double of a parameter list (YAML writes 1 for 1.0), or throws.
double xmlrpc_number(XmlRpc::XmlRpcValue& v, const std::string& where) {
  if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) return static_cast<int>(v);
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) return static_cast<double>(v);
  throw std::runtime_error(where + " must be a number");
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

}  // namespace

ros::CallbackQueue* shared_callback_queue() {
  static ros::CallbackQueue queue;
  return &queue;
}

SimulatorNode::SimulatorNode(ros::NodeHandle nh, ros::NodeHandle pnh) {
  bool shared = false;
  pnh.param("shared_queue", shared, false);
  if (shared) queue_ = shared_callback_queue();
  nh.setCallbackQueue(queue_);
  pnh.setCallbackQueue(queue_);
  loop_.dt = positive_param(pnh, "dt", 0.001);
  loop_.odom_rate = positive_param(pnh, "odom_rate", 100.0);
  pnh.param("imu_rate", loop_.imu_rate, 200.0);
  if (!(std::isfinite(loop_.imu_rate) && loop_.imu_rate >= 0.0)) {
    throw std::runtime_error("parameter ~imu_rate must be >= 0 (0: no IMU)");
  }
  loop_.status_rate = positive_param(pnh, "status_rate", 10.0);
  pnh.param("lockstep", loop_.lockstep, false);
  pnh.param("lockstep_poll", loop_.lockstep_poll, 0.002);
  // In lockstep a controller acts on the odometry's stamps, not on /clock,
  // and every /clock message wakes every node: 50 Hz of sim time is enough.
  loop_.clock_rate = positive_param(pnh, "clock_rate", loop_.lockstep ? 50.0 : 1000.0);
  loop_.command_timeout = positive_param(pnh, "command_timeout", 0.5);
  pnh.param("real_time_factor", loop_.real_time_factor, 1.0);
  if (!(std::isfinite(loop_.real_time_factor) && loop_.real_time_factor >= 0.0)) {
    throw std::runtime_error("parameter ~real_time_factor must be >= 0 (0: as fast as possible)");
  }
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

  // What every vehicle shares unless its entry in ~vehicles says otherwise.
  std::string airframe_path;
  pnh.param("airframe", airframe_path, default_airframe_path());
  VehicleConfig common;
  pnh.param("world_frame", common.world_frame, std::string("world"));
  common.command_timeout = loop_.command_timeout;
  pnh.param("command_queue_size", common.command_queue_size, 10);
  if (common.command_queue_size < 1) throw std::runtime_error("parameter ~command_queue_size must be >= 1");
  pnh.param("start_at_hover", common.start_at_hover, false);
  pnh.param("imu/accel_noise", common.imu_noise.accel_noise, 0.0);
  pnh.param("imu/gyro_noise", common.imu_noise.gyro_noise, 0.0);
  common.imu_noise.accel_bias = vector3_param(pnh, "imu/accel_bias", Eigen::Vector3d::Zero());
  common.imu_noise.gyro_bias = vector3_param(pnh, "imu/gyro_bias", Eigen::Vector3d::Zero());
  int seed = 0;
  pnh.param("imu/seed", seed, 0);
  common.imu_noise.seed = static_cast<std::uint32_t>(seed);
  if (common.imu_noise.accel_noise < 0.0 || common.imu_noise.gyro_noise < 0.0) {
    throw std::runtime_error("parameters ~imu/accel_noise and ~imu/gyro_noise must be >= 0");
  }

  const std::string ns = relative_namespace(nh);
  XmlRpc::XmlRpcValue list;
  int swarm_count = 0;
  pnh.param("swarm_count", swarm_count, 0);
  if (swarm_count > 0 && !pnh.hasParam("vehicles")) {
    // ~swarm_count N: vehicles uav1 ... uavN on a square grid ~swarm_spacing apart.
    double spacing = 1.5;
    pnh.param("swarm_spacing", spacing, 1.5);
    const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(swarm_count))));
    list.setSize(swarm_count);
    for (int i = 0; i < swarm_count; ++i) {
      list[i]["ns"] = "uav" + std::to_string(i + 1);
      list[i]["initial_position"].setSize(3);
      list[i]["initial_position"][0] = spacing * (i % side);
      list[i]["initial_position"][1] = spacing * (i / side);
      list[i]["initial_position"][2] = 0.0;
    }
  }
  if (list.valid() || pnh.getParam("vehicles", list)) {
    // Several vehicles in this one process: ~vehicles is a list of
    // {ns, airframe, initial_position, initial_yaw}; each gets the topics,
    // services and frame (NS/base_link) a lone simulator would have in NS.
    if (list.getType() != XmlRpc::XmlRpcValue::TypeArray || list.size() == 0) {
      throw std::runtime_error("parameter ~vehicles must be a non-empty list of {ns: ..., ...}");
    }
    std::map<std::string, Airframe> airframes;
    for (int i = 0; i < list.size(); ++i) {
      const std::string where = "~vehicles[" + std::to_string(i) + "]";
      XmlRpc::XmlRpcValue& v = list[i];
      if (v.getType() != XmlRpc::XmlRpcValue::TypeStruct || !v.hasMember("ns") ||
          v["ns"].getType() != XmlRpc::XmlRpcValue::TypeString) {
        throw std::runtime_error(where + " must be a mapping with a string 'ns'");
      }
      VehicleConfig vc = common;
      vc.name = static_cast<std::string>(v["ns"]);
      if (v.hasMember("airframe") && v["airframe"].getType() != XmlRpc::XmlRpcValue::TypeString) {
        throw std::runtime_error(where + ".airframe must be a path");
      }
      const std::string path = v.hasMember("airframe") ? static_cast<std::string>(v["airframe"]) : airframe_path;
      if (!airframes.count(path)) airframes.emplace(path, load_airframe(path));
      const Airframe& airframe = airframes.at(path);
      vc.body_frame = body_frame_in(vc.name);
      vc.initial_position = Eigen::Vector3d(0.0, 0.0, airframe.ground_height);
      if (v.hasMember("initial_position")) {
        XmlRpc::XmlRpcValue& p = v["initial_position"];
        if (p.getType() != XmlRpc::XmlRpcValue::TypeArray || p.size() != 3) {
          throw std::runtime_error(where + ".initial_position must be [x, y, z]");
        }
        for (int k = 0; k < 3; ++k) {
          vc.initial_position(k) = xmlrpc_number(p[k], where + ".initial_position[" + std::to_string(k) + "]");
        }
      }
      if (v.hasMember("initial_yaw")) vc.initial_yaw = xmlrpc_number(v["initial_yaw"], where + ".initial_yaw");
      vc.imu_noise.seed = common.imu_noise.seed + static_cast<std::uint32_t>(i);
      ros::NodeHandle vehicle_nh(nh, vc.name);
      vehicles_.push_back(std::make_unique<SimulatedVehicle>(vehicle_nh, vc, airframe));
    }
  } else {
    const Airframe airframe = load_airframe(airframe_path);  // throws AirframeError
    VehicleConfig vc = common;
    vc.name = ns;
    pnh.param("body_frame", vc.body_frame, body_frame_in(ns));
    vc.initial_position =
        vector3_param(pnh, "initial_position", Eigen::Vector3d(0.0, 0.0, airframe.ground_height));
    pnh.param("initial_yaw", vc.initial_yaw, 0.0);
    vehicles_.push_back(std::make_unique<SimulatedVehicle>(nh, vc, airframe));
  }
  transforms_.reserve(vehicles_.size());
  pnh.param("collisions/enabled", collisions_, false);
  pnh.param("collisions/radius", spheres_.radius, 0.25);
  pnh.param("collisions/restitution", spheres_.restitution, 0.5);
  if (!(spheres_.radius > 0.0) || !(spheres_.restitution >= 0.0 && spheres_.restitution <= 1.0)) {
    throw std::runtime_error("~collisions/radius must be > 0 and ~collisions/restitution in [0, 1]");
  }
  for (auto& v : vehicles_) simulators_.push_back(&v->simulator());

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
  const std::string what = vehicles_.size() == 1 ? vehicles_[0]->config().body_frame
                                                 : std::to_string(vehicles_.size()) + " vehicles";
  ROS_INFO("simulating %s: dt %g s, odom %g Hz, imu %g Hz, %s", what.c_str(), loop_.dt, loop_.odom_rate,
           loop_.imu_rate, timing.c_str());
}

void SimulatorNode::publish_odometry(const ros::Time& stamp) {
  // One TF message for every vehicle: hundreds of drones, one publication.
  transforms_.clear();
  for (auto& v : vehicles_) transforms_.push_back(v->publish_odometry(stamp));
  tf_.sendTransform(transforms_);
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
    queue_->callAvailable(ahead);
  } else if (ahead.toSec() < -1.0) {
    // Far behind (a busy machine, a debugger): do not try to catch up.
    wall_origin_ = ros::WallTime::now();
    paced_from_steps_ = steps;
  }
}

void SimulatorNode::wait_for_commands(const ros::Time& stamp) {
  ros::CallbackQueue* queue = queue_;
  const ros::WallTime polled_since = ros::WallTime::now();
  ros::WallTime deadline = polled_since + ros::WallDuration(loop_.command_timeout);
  while (running()) {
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
          tf_.sendTransform(v->publish_odometry(stamp));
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
    // Poll for a moment before sleeping on the queue: the answer usually
    // comes within tens of microseconds, and waking a thread costs as much.
    if ((ros::WallTime::now() - polled_since).toSec() < loop_.lockstep_poll) {
      queue->callAvailable();
    } else {
      queue->callAvailable(ros::WallDuration(0.0005));
    }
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
  const long imu_every = loop_.imu_rate > 0.0 ? steps_per(loop_.imu_rate, "imu_rate") : 0;
  const long status_every = steps_per(loop_.status_rate, "status_rate");
  const long clock_every = steps_per(std::min(loop_.clock_rate, 1.0 / loop_.dt), "clock_rate");
  ros::CallbackQueue* queue = queue_;

  if (loop_.time_source == TimeSource::kWallClock) {
    origin_ = ros::Time::now();
  } else if (loop_.time_source == TimeSource::kFollowClock) {
    ROS_INFO("waiting for /clock");
    while (running() && ros::Time::now().isZero()) queue->callAvailable(ros::WallDuration(0.01));
    origin_ = ros::Time::now();
  } else {
    origin_ = ros::Time(0, 0);
  }
  wall_origin_ = ros::WallTime::now();
  ros::WallTime rtf_wall = wall_origin_;
  long rtf_steps = 0;
  double measured_rtf = 0.0;

  long k = 0;
  while (running()) {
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
    if (collisions_ && vehicles_.size() > 1) {
      for (const auto& [a, b] : resolve_collisions(simulators_, spheres_)) {
        vehicles_[a]->count_collision();
        vehicles_[b]->count_collision();
        if (collision_log_.ready()) {
          ROS_WARN("collision: %s and %s at t = %.3f s", vehicles_[a]->config().name.c_str(),
                   vehicles_[b]->config().name.c_str(), t + loop_.dt);
        }
      }
    }
    ++k;
    const ros::Time stamp = stamp_at(k);

    if (loop_.time_source == TimeSource::kOwnClock && k % clock_every == 0) {
      rosgraph_msgs::Clock clock;
      clock.clock = stamp;
      clock_pub_.publish(clock);
    }
    if (imu_every > 0 && k % imu_every == 0) {
      for (auto& v : vehicles_) v->publish_imu(stamp);
    }
    if (k % odom_every == 0) {
      publish_odometry(stamp);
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
