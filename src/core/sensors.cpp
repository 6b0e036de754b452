#include "quadrotor_sim/core/sensors.hpp"

#include <cmath>
#include <limits>

namespace quadrotor_sim {
namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
}  // namespace

Eigen::Vector3d magnetic_field_enu(double declination_deg, double inclination_deg, double F) {
  const double D = declination_deg * kDeg, I = inclination_deg * kDeg;
  const double cos_I = std::cos(I), sin_I = std::sin(I), cos_D = std::cos(D), sin_D = std::sin(D);
  // The field's elements (NOAA/BGS, "The US/UK World Magnetic Model for
  // 2020-2025", technical report 2020, eq. 19): horizontal H = F cos I,
  // north X = H cos D, east Y = H sin D, down Z = F sin I; in ENU
  // (east, north, up) = (Y, X, -Z).
  const double H = F * cos_I;
  return {H * sin_D, H * cos_D, -F * sin_I};
}

MagnetometerModel::MagnetometerModel(const MagnetometerConfig& c, NoiseStream stream)
    : stream_(stream),
      m_world_(magnetic_field_enu(c.declination_deg, c.inclination_deg, c.strength)),
      bias_(c.noise ? c.bias : Eigen::Vector3d::Zero()),
      R_sb_(c.mounting.rotation().transpose()),
      sigma_(c.noise ? c.sigma : 0.0) {}

Eigen::Vector3d MagnetometerModel::measure(const Eigen::Quaterniond& q) {
  // The world field seen in the sensor frame: m_s = R_sb R_bw m_w.
  Eigen::Vector3d m = R_sb_ * (q.conjugate() * m_world_) + bias_;
  if (sigma_ > 0.0) m += sigma_ * stream_.normal3();
  return m;
}

// The ICAO standard atmosphere's troposphere (ICAO Doc 7488/3, 1993; the
// same as the U.S. Standard Atmosphere 1976, NOAA-S/T 76-1562, eq. 33a):
//   T = T0 - L H,  p = p0 (T / T0)^(g0 M / (R* L))
// with H the geopotential altitude.
namespace isa {
constexpr double p0 = 101325.0;      // Pa
constexpr double T0 = 288.15;        // K
constexpr double L = 0.0065;         // K/m
constexpr double g0 = 9.80665;       // m/s^2
constexpr double M = 0.0289644;      // kg/mol
constexpr double R_star = 8.31432;   // J/(mol K)
}  // namespace isa

double isa_temperature(double H) { return isa::T0 - isa::L * H; }

double isa_pressure(double H) {
  return isa::p0 * std::pow(isa_temperature(H) / isa::T0, isa::g0 * isa::M / (isa::R_star * isa::L));
}

BarometerModel::BarometerModel(const BarometerConfig& c, double reference_altitude, NoiseStream stream)
    : stream_(stream),
      h0_(reference_altitude),
      sigma_(c.noise ? c.sigma : 0.0),
      // The bias's random walk per sample, sigma_b sqrt(dt) (as the IMU's).
      sigma_bd_(c.noise ? c.bias_random_walk * std::sqrt(1.0 / c.rate) : 0.0) {}

BarometerReading BarometerModel::measure(double z) {
  const double H = h0_ + z;
  BarometerReading r;
  if (sigma_bd_ > 0.0) bias_ += sigma_bd_ * stream_.normal();
  r.pressure = isa_pressure(H) + bias_;
  if (sigma_ > 0.0) r.pressure += sigma_ * stream_.normal();
  r.temperature = isa_temperature(H);
  r.variance = sigma_ * sigma_;
  return r;
}

RangefinderModel::RangefinderModel(const RangefinderConfig& c, double ground_height, bool ground,
                                   NoiseStream stream)
    : stream_(stream),
      min_(c.min_range),
      max_(c.max_range),
      sigma_(c.noise ? c.sigma : 0.0),
      ground_height_(ground_height),
      ground_(ground) {}

RangeReading RangefinderModel::measure(const Eigen::Vector3d& p, const Eigen::Vector3d& d) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  RangeReading r;
  // The ray p + s d meets the plane z = h at s = (p_z - h) / (-d_z): at
  // height h above the ground and tilt phi, s = h / cos(phi).
  if (!ground_ || d.z() >= 0.0) {
    r.range = kInf;  // no ground along the beam
    return r;
  }
  double s = (p.z() - ground_height_) / -d.z();
  if (sigma_ > 0.0) s += sigma_ * stream_.normal();
  // REP 117: +Inf beyond the maximum, -Inf below the minimum.
  r.range = s > max_ ? kInf : s < min_ ? -kInf : s;
  return r;
}

NoisyOdometryModel::NoisyOdometryModel(const NoisyOdometryConfig& c, NoiseStream stream) : stream_(stream) {
  if (c.noise) sigmas_ = {c.position_sigma, c.orientation_sigma, c.velocity_sigma, c.angular_velocity_sigma};
}

OdometryReading NoisyOdometryModel::measure(const OdometryReading& x) {
  if (sigmas_.isZero(0.0)) return x;
  OdometryReading r = x;
  r.position += sigmas_(0) * stream_.normal3();
  // The orientation error is a small rotation in the sensor frame:
  // q = q_true exp(delta), delta ~ N(0, sigma^2 I).
  const Eigen::Vector3d delta = sigmas_(1) * stream_.normal3();
  const double angle = delta.norm();
  if (angle > 0.0) r.orientation = (x.orientation * Eigen::AngleAxisd(angle, delta / angle)).normalized();
  r.velocity += sigmas_(2) * stream_.normal3();
  r.angular_velocity += sigmas_(3) * stream_.normal3();
  return r;
}

}  // namespace quadrotor_sim
