// The vehicle runtime: N vehicles stepped on one integer step clock
// (t = k dt, never a running sum), collisions between them, and the steps on
// which odometry, IMU and status fall due. Every front end (the simulator
// node and nodelet, the offline runner, the tests, the benchmarks) steps this
// one code, so one input gives one answer everywhere. No ROS.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "quadrotor_sim/core/runtime/cadence.hpp"
#include "quadrotor_sim/core/dynamics/collisions.hpp"
#include "quadrotor_sim/core/config/config_error.hpp"
#include "quadrotor_sim/core/config/options.hpp"
#include "quadrotor_sim/core/geometry/scene.hpp"
#include "quadrotor_sim/core/runtime/vehicle.hpp"
#include "quadrotor_sim/core/runtime/worker_pool.hpp"

namespace quadrotor_sim {

struct WorldOptions {
  double dt = 0.001;          ///< physics step, s
  double odom_rate = 100.0;   ///< Hz (0: never)
  /// Hz for every vehicle's IMU, overriding its airframe's sensors.imu.rate
  /// (0: no IMU); < 0: each airframe's own.
  double imu_rate = -1.0;
  double status_rate = 10.0;  ///< Hz (0: never)
  bool collisions = false;    ///< sphere collisions between vehicles
  SphereCollisions spheres;
  /// Threads that step the vehicles, the caller's included (>= 1;
  /// WorkerPool::hardware_threads() for every core). The result is the
  /// same bits whatever the count: each vehicle is stepped by one thread,
  /// and what acts between vehicles (collisions) runs after all of them.
  int threads = 1;
  /// The swarm-wide index of this World's first vehicle (a shard of a
  /// swarm: its block's first): vehicle i draws wind stream and sensor seed
  /// first_index + i, so a vehicle's noise does not depend on the sharding.
  int first_index = 0;
  /// The seed of the randomised airframes' draws: vehicle i (swarm-wide,
  /// first_index + i) flies draw_airframe(airframe, seed, i). The sensors'
  /// and the turbulence's seeds are their own.
  int seed = 0;
  /// A world file of obstacles (docs/worlds.md; "" for none): the vehicles
  /// collide with its shapes, and the sensors that cast rays see them.
  std::string world;
};

/// The World's options, one row each (core/config/options.hpp): the
/// simulator node's parameters, Python's World(...) keywords and the launch
/// arguments of the same names, with their defaults from WorldOptions.
/// first_index is the shard link's, not a user's option.
const std::vector<Option<WorldOptions>>& world_option_table();

class World {
 public:
  /// Throws ConfigError for an option outside its row's range
  /// (world_option_table) or a rate above the physics rate. Rates that do not divide it fall due on the step grid
  /// (Cadence).
  explicit World(WorldOptions options);

  /// Adds a vehicle; the reference stays valid for the World's lifetime.
  /// Throws ConfigError naming the airframe file and the key when a sensor
  /// rate is above the physics rate.
  /// A randomised airframe (Airframe::randomised) is drawn for it first:
  /// draw_airframe(airframe, options().seed, first_index + size()), which
  /// throws AirframeError for a draw refused.
  Vehicle& add_vehicle(const Airframe& airframe, VehicleOptions options);

  /// Vehicle i flies draw `episode` of the airframe it was added with
  /// (episode 0: the draw it was added with; a vector environment's
  /// per-episode randomisation), rebuilt with its options and back at its
  /// initial state at time(), its counters starting again. A vehicle of a
  /// plain airframe is only reset (start_at): its counters go on. Throws AirframeError for a draw refused
  /// (the vehicle is then unchanged), std::out_of_range for a bad index.
  void redraw(int i, std::uint64_t episode);

  /// One physics step of every vehicle from t_k = k dt to t_{k+1}, the
  /// collisions between them, then the sensors that fall due at t_{k+1}
  /// (each vehicle's sensors(): fresh() and the readings). The vehicles are
  /// stepped on the World's threads, in two phases when collisions are on
  /// (step all; collide; sample all), in one otherwise.
  void step();
  /// The same, and then after(i) for each vehicle i once its step and its
  /// sensors are done, on the thread that stepped it (a front end's
  /// per-vehicle work: its reports, its sensor messages).
  void step(const std::function<void(int)>& after);

  /// `steps` steps, the same bits as that many step() calls: with nothing
  /// acting between vehicles (collisions off, or one vehicle) each
  /// vehicle's run goes whole on one thread (batch flights: its data stays
  /// in the cache); otherwise step by step. What the steps report (each
  /// vehicle's last_step(), sensors(), collisions()) is the last step's.
  void advance(long steps);
  /// Every vehicle back to its initial state at step k, t = k dt (a shard
  /// that rejoins a running swarm starts at the swarm's time).
  void start_at(long k);

  /// fn(begin, end) over blocks of the vehicle indices [0, size()), on the
  /// World's threads (for a front end's per-vehicle work, such as building
  /// each vehicle's messages). Returns when all blocks are done.
  void for_each_vehicle(const std::function<void(int, int)>& fn);
  int threads() const { return pool_->size(); }

  long step_count() const { return k_; }
  /// k dt, s.
  double time() const { return static_cast<double>(k_) * options_.dt; }
  double dt() const { return options_.dt; }

  /// Whether the step just taken ends on an event of that kind.
  bool odometry_due() const { return odometry_.due(k_); }
  /// Whether any vehicle's IMU gave a sample in the step just taken.
  bool imu_due() const { return imu_sampled_; }
  bool status_due() const { return status_.due(k_); }
  const Cadence& odometry_cadence() const { return odometry_; }

  int size() const { return static_cast<int>(stepped_.size()); }
  Vehicle& vehicle(int i) { return *stepped_[i]; }
  const Vehicle& vehicle(int i) const { return *stepped_[i]; }
  /// The pairs of vehicles (a < b, World indices) that touched in the last
  /// step, with where, the impact speed and whether the contact began; each
  /// vehicle's own view of them: Vehicle::vehicle_contacts.
  const std::vector<BodyContact>& collisions() const { return touched_; }
  const WorldOptions& options() const { return options_; }
  /// The obstacles of options().world, or nullptr without a world file.
  const Scene* scene() const { return scene_.get(); }
  const WorldGeometry& geometry() const { return geometry_; }

 private:
  WorldOptions options_;
  Cadence odometry_, status_;
  bool imu_sampled_ = false;
  template <typename After>
  void step_with(const After& after);

  std::deque<Vehicle> vehicles_;  // a deque: references stay valid as vehicles are added
  std::vector<Vehicle*> stepped_;  ///< vehicles_ in order, indexed without the deque's arithmetic
  /// Per vehicle: the randomised airframe it was drawn from (null: a plain one).
  std::vector<std::shared_ptr<const Airframe>> randomised_;
  int imu_vehicles_ = 0;          ///< vehicles with an IMU on
  std::vector<CollisionBody> bodies_;  ///< the vehicles as bodies, for the collisions
  std::vector<BodyContact> touched_;
  ContactRuns runs_;  ///< which pairs touched the step before
  std::vector<char> imu_fresh_;  ///< per vehicle, written by its own thread
  std::unique_ptr<WorkerPool> pool_;
  WorldGeometry geometry_;
  std::shared_ptr<const Scene> scene_;
  /// Vehicle i against the scene after its step.
  void touch_world(Vehicle& v) const;
  /// Adds a vehicle of a plain (or drawn) airframe.
  Vehicle& add_drawn(const Airframe& airframe, VehicleOptions options);
  long k_ = 0;
};

}  // namespace quadrotor_sim
