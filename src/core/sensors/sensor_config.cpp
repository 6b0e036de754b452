#include "quadrotor_sim/core/sensors/sensor_config.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <vector>

#include "quadrotor_sim/core/dynamics/airframe.hpp"
#include "quadrotor_sim/core/config/yaml_reader.hpp"

namespace quadrotor_sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

using Reader = YamlReader<AirframeError>;

// Optional keys of one mapping: each read only if given, into its field.
class Section {
 public:
  Section(const Reader& in, const YAML::Node& map, std::string path) : in_(in), map_(map), path_(std::move(path)) {}
  void number(const char* name, double& out) const {
    if (const YAML::Node n = map_[name]) out = in_.number(n, key(name));
  }
  void vector3(const char* name, Eigen::Vector3d& out) const {
    if (const YAML::Node n = map_[name]) out = in_.vector3(n, key(name));
  }
  void boolean(const char* name, bool& out) const {
    if (const YAML::Node n = map_[name]) out = in_.boolean(n, key(name));
  }
  YAML::Node mapping(const char* name, const std::vector<std::string>& known) const {
    const YAML::Node n = map_[name];
    if (n) in_.check_keys(n, key(name), known);
    return n;
  }
  std::string key(const std::string& name) const { return key_path(path_, name); }

 private:
  const Reader& in_;
  YAML::Node map_;
  std::string path_;
};

std::vector<std::string> with_common(std::vector<std::string> own) {
  own.insert(own.begin(), {"enabled", "rate", "noise", "mounting"});
  return own;
}

void read_common(const Reader& in, const Section& s, SensorCommon& c) {
  s.boolean("enabled", c.enabled);
  s.number("rate", c.rate);
  s.boolean("noise", c.noise);
  if (const YAML::Node m = s.mapping("mounting", {"position", "rpy"})) {
    const Section ms(in, m, s.key("mounting"));
    ms.vector3("position", c.mounting.position);
    ms.vector3("rpy", c.mounting.rpy);
  }
}

const std::vector<std::string> kImuAxisKeys = {"noise_density", "random_walk", "turn_on_bias_sigma",
                                               "range", "bias", "bias_correlation_time"};

void read_imu_axis(const Reader& in, const Section& parent, const char* name, ImuAxisConfig& a) {
  const YAML::Node n = parent.mapping(name, kImuAxisKeys);
  if (!n) return;
  const Section s(in, n, parent.key(name));
  s.number("noise_density", a.noise_density);
  s.number("random_walk", a.random_walk);
  s.number("turn_on_bias_sigma", a.turn_on_bias_sigma);
  s.number("range", a.range);
  s.vector3("bias", a.bias);
  s.number("bias_correlation_time", a.bias_correlation_time);
}

void read_gauss_markov(const Reader& in, const Section& parent, const char* name, GaussMarkovConfig& g) {
  const YAML::Node n = parent.mapping(name, {"sigma", "time_constant"});
  if (!n) return;
  const Section s(in, n, parent.key(name));
  s.number("sigma", g.sigma);
  s.number("time_constant", g.time_constant);
}

// A number key of a sensor and the field it fills.
struct NumberKey {
  const char* name;
  double* field;
};

// The sensor `name` of `sensors`, if given: checks its keys (the common
// ones, `numbers` and `others`), reads the common ones and the numbers, and
// hands its Section to `read_others` for the rest.
template <typename ReadOthers>
void read_sensor(const Reader& in, const Section& sensors, const char* name, SensorCommon& c,
                 const std::vector<NumberKey>& numbers, std::vector<std::string> others, ReadOthers read_others) {
  for (const NumberKey& k : numbers) others.push_back(k.name);
  const YAML::Node n = sensors.mapping(name, with_common(others));
  if (!n) return;
  const Section s(in, n, sensors.key(name));
  read_common(in, s, c);
  for (const NumberKey& k : numbers) s.number(k.name, *k.field);
  read_others(s);
}

void read_sensor(const Reader& in, const Section& sensors, const char* name, SensorCommon& c,
                 const std::vector<NumberKey>& numbers) {
  read_sensor(in, sensors, name, c, numbers, {}, [](const Section&) {});
}

void check_common(const Reader& in, const SensorCommon& c, const std::string& path) {
  in.positive(c.rate, path + ".rate");
  if (!c.mounting.position.allFinite()) in.fail(path + ".mounting.position", "must be finite");
  if (!c.mounting.rpy.allFinite()) in.fail(path + ".mounting.rpy", "must be finite");
}

void check_imu_axis(const Reader& in, const ImuAxisConfig& a, const std::string& path) {
  in.non_negative(a.noise_density, path + ".noise_density");
  in.non_negative(a.random_walk, path + ".random_walk");
  in.non_negative(a.turn_on_bias_sigma, path + ".turn_on_bias_sigma");
  in.non_negative(a.range, path + ".range");
  if (!a.bias.allFinite()) in.fail(path + ".bias", "must be finite");
  in.non_negative(a.bias_correlation_time, path + ".bias_correlation_time");
}

void check_gauss_markov(const Reader& in, const GaussMarkovConfig& g, const std::string& path) {
  in.non_negative(g.sigma, path + ".sigma");
  in.positive(g.time_constant, path + ".time_constant");
}

}  // namespace

Eigen::Matrix3d Mounting::rotation() const {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// Defaults. IMU: the InvenSense MPU-6000 of the Pixhawk 1 (datasheet
// PS-MPU-6000A-00 rev 3.4, 2013): gyro rate noise 0.005 deg/s/sqrt(Hz), accel
// noise 400 ug/sqrt(Hz), full scales +-2000 deg/s and +-16 g. The datasheet
// gives no bias instability: the random walks, the turn-on bias sigmas and
// the correlation times are the defaults of RotorS's IMU plugin
// (rotors_gazebo_plugins/gazebo_imu_plugin.h, after an ADIS16448), here with
// Kalibr's pure random walk (no correlation time) by default.
ImuConfig::ImuConfig() {
  rate = 200.0;
  gyroscope.noise_density = 0.005 * kDeg;  // 8.73e-5 rad/s/sqrt(Hz)
  gyroscope.random_walk = 3.8785e-5;
  gyroscope.turn_on_bias_sigma = 0.0087;
  gyroscope.range = 2000.0 * kDeg;
  accelerometer.noise_density = 400e-6 * 9.80665;  // 3.92e-3 m/s^2/sqrt(Hz)
  accelerometer.random_walk = 6.0e-3;
  accelerometer.turn_on_bias_sigma = 0.1960;
  accelerometer.range = 16.0 * 9.80665;
}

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

// MS5611 (datasheet DA5611-01BA03, 2017): RMS resolution 0.012 mbar = 1.2 Pa
// at OSR 4096; bias drift 0.1 Pa/sqrt(s), not a datasheet figure.
BarometerConfig::BarometerConfig() {
  rate = 50.0;
  sigma = 1.2;
  bias_random_walk = 0.1;
}

// A Benewake TFmini-class lidar (datasheet SJ-PM-TFmini-01, 2017): 0.3 m to
// 12 m, 2.3 deg beam, 1 % noise taken as 0.02 m; off by default.
RangefinderConfig::RangefinderConfig() {
  enabled = false;
  rate = 100.0;
  min_range = 0.3;
  max_range = 12.0;
  field_of_view = 2.3 * kDeg;
  sigma = 0.02;
  mounting.rpy = Eigen::Vector3d(0.0, kPi / 2.0, 0.0);  // the beam (sensor +x) along body -z
}

// A motion-capture-like source: mm and mrad; off by default.
NoisyOdometryConfig::NoisyOdometryConfig() {
  enabled = false;
  rate = 100.0;
  position_sigma = 0.002;
  orientation_sigma = 0.002;
  velocity_sigma = 0.01;
  angular_velocity_sigma = 0.005;
}

SensorsConfig parse_sensors(const YAML::Node& node, const std::string& source) {
  const Reader in(source);
  in.check_keys(node, "sensors",
                {"seed", "imu", "gps", "magnetometer", "barometer", "rangefinder", "noisy_odometry"});
  const Section s(in, node, "sensors");
  SensorsConfig c;
  if (const YAML::Node seed = node["seed"]) {
    const double x = in.number(seed, "sensors.seed");
    if (x < 0.0 || x > 4294967295.0 || x != std::floor(x)) {
      in.fail("sensors.seed", "expected a whole number from 0 to 4294967295, got " + seed.Scalar());
    }
    c.seed = static_cast<std::uint32_t>(x);
  }
  read_sensor(in, s, "imu", c.imu, {}, {"gyroscope", "accelerometer"}, [&](const Section& t) {
    read_imu_axis(in, t, "gyroscope", c.imu.gyroscope);
    read_imu_axis(in, t, "accelerometer", c.imu.accelerometer);
  });
  GpsConfig& g = c.gps;
  read_sensor(in, s, "gps", g, {{"velocity_sigma", &g.velocity_sigma}, {"delay", &g.delay}},
              {"reference", "horizontal", "vertical"}, [&](const Section& t) {
                Eigen::Vector3d reference(g.latitude_deg, g.longitude_deg, g.altitude_m);
                t.vector3("reference", reference);
                g.latitude_deg = reference(0);
                g.longitude_deg = reference(1);
                g.altitude_m = reference(2);
                read_gauss_markov(in, t, "horizontal", g.horizontal);
                read_gauss_markov(in, t, "vertical", g.vertical);
              });
  MagnetometerConfig& m = c.magnetometer;
  read_sensor(in, s, "magnetometer", m,
              {{"declination_deg", &m.declination_deg},
               {"inclination_deg", &m.inclination_deg},
               {"strength", &m.strength},
               {"sigma", &m.sigma}},
              {"bias"}, [&](const Section& t) { t.vector3("bias", m.bias); });
  BarometerConfig& b = c.barometer;
  read_sensor(in, s, "barometer", b, {{"sigma", &b.sigma}, {"bias_random_walk", &b.bias_random_walk}});
  RangefinderConfig& r = c.rangefinder;
  read_sensor(in, s, "rangefinder", r,
              {{"min_range", &r.min_range},
               {"max_range", &r.max_range},
               {"field_of_view", &r.field_of_view},
               {"sigma", &r.sigma}});
  NoisyOdometryConfig& o = c.noisy_odometry;
  read_sensor(in, s, "noisy_odometry", o,
              {{"position_sigma", &o.position_sigma},
               {"orientation_sigma", &o.orientation_sigma},
               {"velocity_sigma", &o.velocity_sigma},
               {"angular_velocity_sigma", &o.angular_velocity_sigma},
               {"delay", &o.delay}});
  validate_sensors(c, source);
  return c;
}

void validate_sensors(const SensorsConfig& c, const std::string& source) {
  const Reader in(source);
  check_common(in, c.imu, "sensors.imu");
  check_imu_axis(in, c.imu.gyroscope, "sensors.imu.gyroscope");
  check_imu_axis(in, c.imu.accelerometer, "sensors.imu.accelerometer");

  check_common(in, c.gps, "sensors.gps");
  if (!(std::abs(c.gps.latitude_deg) <= 90.0)) {
    in.fail("sensors.gps.reference[0]", "the latitude must be in [-90, 90] deg, got " +
                                            format_number(c.gps.latitude_deg));
  }
  if (!(std::abs(c.gps.longitude_deg) <= 180.0)) {
    in.fail("sensors.gps.reference[1]", "the longitude must be in [-180, 180] deg, got " +
                                            format_number(c.gps.longitude_deg));
  }
  if (!std::isfinite(c.gps.altitude_m)) in.fail("sensors.gps.reference[2]", "must be finite");
  check_gauss_markov(in, c.gps.horizontal, "sensors.gps.horizontal");
  check_gauss_markov(in, c.gps.vertical, "sensors.gps.vertical");
  in.non_negative(c.gps.velocity_sigma, "sensors.gps.velocity_sigma");
  in.non_negative(c.gps.delay, "sensors.gps.delay");

  check_common(in, c.magnetometer, "sensors.magnetometer");
  if (!(std::abs(c.magnetometer.inclination_deg) <= 90.0)) {
    in.fail("sensors.magnetometer.inclination_deg", "must be in [-90, 90], got " +
                                                        format_number(c.magnetometer.inclination_deg));
  }
  if (!std::isfinite(c.magnetometer.declination_deg)) in.fail("sensors.magnetometer.declination_deg", "must be finite");
  in.non_negative(c.magnetometer.strength, "sensors.magnetometer.strength");
  in.non_negative(c.magnetometer.sigma, "sensors.magnetometer.sigma");
  if (!c.magnetometer.bias.allFinite()) in.fail("sensors.magnetometer.bias", "must be finite");

  check_common(in, c.barometer, "sensors.barometer");
  in.non_negative(c.barometer.sigma, "sensors.barometer.sigma");
  in.non_negative(c.barometer.bias_random_walk, "sensors.barometer.bias_random_walk");

  check_common(in, c.rangefinder, "sensors.rangefinder");
  in.non_negative(c.rangefinder.min_range, "sensors.rangefinder.min_range");
  in.positive(c.rangefinder.max_range, "sensors.rangefinder.max_range");
  if (c.rangefinder.min_range >= c.rangefinder.max_range) {
    in.fail("sensors.rangefinder.max_range",
            "must be greater than sensors.rangefinder.min_range (" + format_number(c.rangefinder.min_range) + ")");
  }
  in.non_negative(c.rangefinder.field_of_view, "sensors.rangefinder.field_of_view");
  in.non_negative(c.rangefinder.sigma, "sensors.rangefinder.sigma");

  const NoisyOdometryConfig& o = c.noisy_odometry;
  check_common(in, o, "sensors.noisy_odometry");
  in.non_negative(o.position_sigma, "sensors.noisy_odometry.position_sigma");
  in.non_negative(o.orientation_sigma, "sensors.noisy_odometry.orientation_sigma");
  in.non_negative(o.velocity_sigma, "sensors.noisy_odometry.velocity_sigma");
  in.non_negative(o.angular_velocity_sigma, "sensors.noisy_odometry.angular_velocity_sigma");
  in.non_negative(o.delay, "sensors.noisy_odometry.delay");
}

}  // namespace quadrotor_sim
