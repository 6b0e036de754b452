// The barometer: the ISA troposphere's pressure at the sensor's height,
// plus a seeded bias and noise; its keys under sensors.barometer and its
// row. No ROS.
#pragma once

#include <array>

#include "quadrotor_sim/core/sensors/noise.hpp"
#include "quadrotor_sim/core/sensors/sensor.hpp"

namespace quadrotor_sim {

struct BarometerConfig : SensorCommon {
  double sigma = 0.0;             ///< Pa, white
  double bias_random_walk = 0.0;  ///< Pa/sqrt(s)
  BarometerConfig();
};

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

/// The barometer in the sensor list (sensor_list.hpp).
struct BarometerSensor {
  using Config = BarometerConfig;
  using Model = BarometerModel;
  using Reading = BarometerReading;
  /// Its row (world.sensor("barometer"), PREFIX.barometer.csv): t, Pa, K.
  static constexpr const char* kRow = "barometer";
  static constexpr std::array kColumns{"t", "pressure", "temperature"};
  static constexpr std::array kCsvColumns = kColumns;

  static void read(const SensorYaml& s, Config& c);
  static void check(const SensorCheck& s, const Config& c);
  static double delay(const Config&) { return 0.0; }
  static Model make(const Config& c, const SensorWorld& w, NoiseStream stream) {
    return Model(c, w.origin_altitude, stream);
  }
  static Reading sample(Model& m, const Config& c, const BodyTruth& b);
  static void write(const Reading& r, double* row);
};

}  // namespace quadrotor_sim
