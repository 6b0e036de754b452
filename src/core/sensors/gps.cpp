#include "quadrotor_sim/core/sensors/gps.hpp"

#include <cmath>

#include "quadrotor_sim/core/config/yaml_reader.hpp"

namespace quadrotor_sim {
namespace {

void read_gauss_markov(const SensorYaml& gps, const char* name, GaussMarkovConfig& g) {
  const std::optional<SensorYaml> s = gps.mapping(name, {"sigma", "time_constant"});
  if (!s) return;
  s->number("sigma", g.sigma);
  s->number("time_constant", g.time_constant);
}

void check_gauss_markov(const SensorCheck& s, const GaussMarkovConfig& g) {
  s.non_negative(g.sigma, "sigma");
  s.positive(g.time_constant, "time_constant");
}

}  // namespace

// A u-blox M8N-class receiver: 10 Hz; 2.5 m CEP horizontal (datasheet
// UBX-15031086), modelled as 1.5 m per horizontal axis and 3 m vertical with
// a 60 s correlation time; 0.05 m/s velocity. The reference is the PX4 SITL
// home (Zurich).
GpsConfig::GpsConfig() {
  rate = 10.0;
  latitude_deg = 47.397742;
  longitude_deg = 8.545594;
  altitude_m = 488.0;
  horizontal = {1.5, 60.0};
  vertical = {3.0, 60.0};
  velocity_sigma = 0.05;
}

void GpsSensor::read(const SensorYaml& s, GpsConfig& g) {
  s.read_sensor(g, {{"velocity_sigma", &g.velocity_sigma}, {"delay", &g.delay}},
                {"reference", "horizontal", "vertical"}, [&](const SensorYaml& t) {
                  Eigen::Vector3d reference(g.latitude_deg, g.longitude_deg, g.altitude_m);
                  t.vector3("reference", reference);
                  g.latitude_deg = reference(0);
                  g.longitude_deg = reference(1);
                  g.altitude_m = reference(2);
                  read_gauss_markov(t, "horizontal", g.horizontal);
                  read_gauss_markov(t, "vertical", g.vertical);
                });
}

void GpsSensor::check(const SensorCheck& s, const GpsConfig& g) {
  if (!(std::abs(g.latitude_deg) <= 90.0)) {
    s.fail("reference[0]", "the latitude must be in [-90, 90] deg, got " + format_number(g.latitude_deg));
  }
  if (!(std::abs(g.longitude_deg) <= 180.0)) {
    s.fail("reference[1]", "the longitude must be in [-180, 180] deg, got " + format_number(g.longitude_deg));
  }
  s.finite(g.altitude_m, "reference[2]");
  check_gauss_markov(s.inner("horizontal"), g.horizontal);
  check_gauss_markov(s.inner("vertical"), g.vertical);
  s.non_negative(g.velocity_sigma, "velocity_sigma");
  s.non_negative(g.delay, "delay");
}

GpsReading GpsSensor::sample(GpsModel& m, const GpsConfig& c, const BodyTruth& b) {
  // The antenna's velocity: v + R (omega x r).
  const Eigen::Vector3d r = c.mounting.position;
  return m.measure(b.at(c.mounting), b.R * (b.v + b.omega.cross(r)));
}

void GpsSensor::write(const GpsReading& g, double* row) {
  row[0] = g.latitude;
  row[1] = g.longitude;
  row[2] = g.altitude;
  write_vector3(g.velocity, row + 3);
}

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
