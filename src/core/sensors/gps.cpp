#include "quadrotor_sim/core/sensors/gps.hpp"

namespace quadrotor_sim {

GpsModel::GpsModel(const GpsConfig& c, NoiseStream stream)
    : stream_(stream),
      enu_(c.latitude_deg, c.longitude_deg, c.altitude_m),
      noise_(c.noise),
      velocity_sigma_(c.noise ? c.velocity_sigma : 0.0) {
  if (!noise_) return;
  const double dt = 1.0 / c.rate;
  // Each error starts in its stationary distribution N(0, sigma^2).
  horizontal_ = GaussMarkov3(c.horizontal.sigma, c.horizontal.time_constant, dt,
                             c.horizontal.sigma * stream_.normal3());
  vertical_ = GaussMarkov3(c.vertical.sigma, c.vertical.time_constant, dt, c.vertical.sigma * stream_.normal3());
  variance_ = Eigen::Vector3d(c.horizontal.sigma * c.horizontal.sigma, c.horizontal.sigma * c.horizontal.sigma,
                              c.vertical.sigma * c.vertical.sigma);
}

Eigen::Vector3d GpsModel::geodetic(const Eigen::Vector3d& p) const {
  Eigen::Vector3d g;
  // ENU (x east, y north, z up: REP 103) to WGS84 (GeographicLib
  // LocalCartesian::Reverse; C. F. F. Karney, J. Geodesy 85, 2011).
  enu_.Reverse(p.x(), p.y(), p.z(), g(0), g(1), g(2));
  return g;
}

Eigen::Vector3d GpsModel::error() const {
  return {horizontal_.value().x(), horizontal_.value().y(), vertical_.value().z()};
}

GpsReading GpsModel::measure(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity) {
  GpsReading r;
  if (noise_) {
    horizontal_.step(stream_);
    vertical_.step(stream_);
  }
  const Eigen::Vector3d g = geodetic(position + error());
  r.latitude = g(0);
  r.longitude = g(1);
  r.altitude = g(2);
  r.velocity = velocity;
  if (noise_) r.velocity += velocity_sigma_ * stream_.normal3();
  r.position_variance = variance_;
  r.velocity_variance = velocity_sigma_ * velocity_sigma_;
  return r;
}

}  // namespace quadrotor_sim
