#include "quadrotor_sim/core/runtime/world.hpp"

#include <algorithm>
#include <cmath>

namespace quadrotor_sim {

World::World(WorldOptions options) : options_(options) {
  if (!(std::isfinite(options_.dt) && options_.dt > 0.0)) {
    throw ConfigError("dt: the physics step must be > 0 s, got " + std::to_string(options_.dt));
  }
  odometry_ = Cadence(options_.odom_rate, options_.dt, "odom_rate");
  if (options_.imu_rate >= 0.0) Cadence(options_.imu_rate, options_.dt, "imu_rate");
  status_ = Cadence(options_.status_rate, options_.dt, "status_rate");
  if (options_.first_index < 0) {
    throw ConfigError("first_index: must be >= 0, got " + std::to_string(options_.first_index));
  }
  if (options_.threads < 1) {
    throw ConfigError("threads: must be >= 1, got " + std::to_string(options_.threads));
  }
  pool_ = std::make_unique<WorkerPool>(options_.threads);
  if (!(options_.spheres.radius > 0.0) ||
      !(options_.spheres.restitution >= 0.0 && options_.spheres.restitution <= 1.0)) {
    throw ConfigError("collisions: the radius must be > 0 and the restitution in [0, 1]");
  }
}

Vehicle& World::add_vehicle(const Airframe& airframe, VehicleOptions options) {
  options.wind_stream = static_cast<std::uint32_t>(options_.first_index + size());
  // The schedule first: a bad rate adds no vehicle.
  const SensorsConfig sensors = apply_overrides(airframe.sensors, options.sensors, options_.imu_rate);
  const SensorSchedule schedule = schedule_sensors(sensors, options_.dt, airframe.source);
  vehicles_.emplace_back(airframe, std::move(options));
  Vehicle& vehicle = vehicles_.back();
  vehicle.configure_sensors(sensors, schedule);
  stepped_.push_back(&vehicle);
  if (schedule.on(Sensor::kImu)) ++imu_vehicles_;
  return vehicle;
}

void World::start_at(long k) {
  k_ = k;
  for (Vehicle& v : vehicles_) v.start_at(time());
}

void World::for_each_vehicle(const std::function<void(int, int)>& fn) { pool_->run(size(), fn); }

void World::step() {
  step_with([](int) {});
}

void World::step(const std::function<void(int)>& after) {
  if (after) {
    step_with(after);
  } else {
    step();
  }
}

template <typename After>
void World::step_with(const After& after) {
  const long k = k_;
  const double dt = options_.dt;
  const bool collide = options_.collisions && stepped_.size() > 1;
  // Which vehicles sampled their IMU: only kept when one of them has one.
  const bool imu = imu_vehicles_ > 0;
  if (imu) imu_fresh_.resize(stepped_.size());  // each entry is written below
  Vehicle* const* const vehicles = stepped_.data();
  const auto sample = [this, k, imu, vehicles](int i) {
    vehicles[i]->sample_sensors(k + 1);
    if (imu) imu_fresh_[i] = vehicles[i]->sensors().fresh(Sensor::kImu);
  };
  // Each vehicle alone: its step and, without collisions, its sensors.
  pool_->run(size(), [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      vehicles[i]->step(k, dt);
      if (collide) continue;
      sample(i);
      after(i);
    }
  });
  if (!touched_.empty()) touched_.clear();
  if (collide) {
    // Between vehicles, after all of them: one thread, a fixed order.
    bodies_.clear();
    for (const Vehicle* v : stepped_) bodies_.push_back(v->collision_body());
    touched_ = resolve_collisions(bodies_, options_.spheres);
    for (std::size_t i = 0; i < bodies_.size(); ++i) stepped_[i]->apply_collision(bodies_[i]);
    for (const auto& [a, b] : touched_) {
      vehicles[a]->count_collision();
      vehicles[b]->count_collision();
    }
    pool_->run(size(), [&](int begin, int end) {
      for (int i = begin; i < end; ++i) {
        sample(i);
        after(i);
      }
    });
  }
  ++k_;
  imu_sampled_ = imu && std::find(imu_fresh_.begin(), imu_fresh_.end(), 1) != imu_fresh_.end();
}

}  // namespace quadrotor_sim
