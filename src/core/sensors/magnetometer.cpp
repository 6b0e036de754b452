#include "quadrotor_sim/core/sensors/magnetometer.hpp"

#include <cmath>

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

}  // namespace quadrotor_sim
