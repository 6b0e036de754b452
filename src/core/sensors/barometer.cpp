#include "quadrotor_sim/core/sensors/barometer.hpp"

#include <cmath>

namespace quadrotor_sim {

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

// MS5611 (datasheet DA5611-01BA03, 2017): RMS resolution 0.012 mbar = 1.2 Pa
// at OSR 4096; bias drift 0.1 Pa/sqrt(s), not a datasheet figure.
BarometerConfig::BarometerConfig() {
  rate = 50.0;
  sigma = 1.2;
  bias_random_walk = 0.1;
}

void BarometerSensor::read(const SensorYaml& s, BarometerConfig& b) {
  s.read_sensor(b, {{"sigma", &b.sigma}, {"bias_random_walk", &b.bias_random_walk}});
}

void BarometerSensor::check(const SensorCheck& s, const BarometerConfig& b) {
  s.non_negative(b.sigma, "sigma");
  s.non_negative(b.bias_random_walk, "bias_random_walk");
}

BarometerReading BarometerSensor::sample(BarometerModel& m, const BarometerConfig& c, const BodyTruth& b) {
  return m.measure(b.at(c.mounting).z());
}

void BarometerSensor::write(const BarometerReading& r, double* row) {
  row[0] = r.pressure;
  row[1] = r.temperature;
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

}  // namespace quadrotor_sim
