#include "quadrotor_sim/core/sensors/magnetometer.hpp"

#include <cmath>

#include "quadrotor_sim/core/config/yaml_reader.hpp"
#include "quadrotor_sim/core/dynamics/attitude.hpp"

namespace quadrotor_sim {
namespace {
constexpr double kDeg = kRadPerDeg;
}  // namespace

// The field at the PX4 SITL home from WMM2020 (rounded; no magnetic model
// data ships in Debian): declination 3 deg E, inclination 63.5 deg, 48 uT.
// Noise of an HMC5883L-class part: 2 mGauss = 0.2 uT (datasheet, 2013).
MagnetometerConfig::MagnetometerConfig() {
  rate = 100.0;
  declination_deg = 3.0;
  inclination_deg = 63.5;
  strength = 48e-6;
  sigma = 0.2e-6;
}

void MagnetometerSensor::read(const SensorYaml& s, MagnetometerConfig& m) {
  s.read_sensor(m,
                {{"declination_deg", &m.declination_deg},
                 {"inclination_deg", &m.inclination_deg},
                 {"strength", &m.strength},
                 {"sigma", &m.sigma}},
                {"bias"}, [&](const SensorYaml& t) { t.vector3("bias", m.bias); });
}

void MagnetometerSensor::check(const SensorCheck& s, const MagnetometerConfig& m) {
  if (!(std::abs(m.inclination_deg) <= 90.0)) {
    s.fail("inclination_deg", "must be in [-90, 90], got " + format_number(m.inclination_deg));
  }
  s.finite(m.declination_deg, "declination_deg");
  s.non_negative(m.strength, "strength");
  s.non_negative(m.sigma, "sigma");
  s.finite(m.bias, "bias");
}

MagnetometerReading MagnetometerSensor::sample(MagnetometerModel& m, const MagnetometerConfig&, const BodyTruth& b) {
  return {m.measure(b.q.normalized())};
}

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
