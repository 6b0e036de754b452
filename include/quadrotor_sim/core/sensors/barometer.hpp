// The barometer: the ISA troposphere's pressure at the sensor's height,
// plus a seeded bias and noise. No ROS.
#pragma once

#include "quadrotor_sim/core/sensors/noise.hpp"
#include "quadrotor_sim/core/sensors/sensor_config.hpp"

namespace quadrotor_sim {

/// The ISA troposphere at geopotential altitude H, m: pressure, Pa, and
/// temperature, K.
double isa_pressure(double H);
double isa_temperature(double H);

struct BarometerReading {
  double pressure = 0.0;     ///< Pa
  double temperature = 0.0;  ///< K (exact: the ISA's)
  double variance = 0.0;     ///< Pa^2 of the white noise
};

class BarometerModel {
 public:
  BarometerModel() = default;
  /// `reference_altitude`: m of the world origin (sensors.gps.reference).
  BarometerModel(const BarometerConfig& config, double reference_altitude, NoiseStream stream);
  /// At world height z, m, of the sensor; advances the bias.
  BarometerReading measure(double z);
  double bias() const { return bias_; }

 private:
  NoiseStream stream_{0, 0};
  double h0_ = 0.0, sigma_ = 0.0, sigma_bd_ = 0.0, bias_ = 0.0;
};

}  // namespace quadrotor_sim
