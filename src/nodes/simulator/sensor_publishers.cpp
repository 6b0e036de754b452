#include "quadrotor_sim/nodes/simulator/sensor_publishers.hpp"

#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/FluidPressure.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/MagneticField.h>
#include <sensor_msgs/NavSatFix.h>
#include <sensor_msgs/Range.h>
#include <sensor_msgs/Temperature.h>
#include <std_msgs/Header.h>

#include <cmath>

#include "quadrotor_sim/nodes/common/conversions.hpp"
#include "quadrotor_sim/nodes/common/param_reader.hpp"

namespace quadrotor_sim {
namespace {

// Diagonal covariance of a row-major 3x3 (9) or 6x6 (36) matrix.
template <typename Array>
void diagonal(Array& covariance, int first, int n, double variance) {
  const int side = covariance.size() == 36 ? 6 : 3;
  for (int i = first; i < first + n; ++i) covariance[i * side + i] = variance;
}

std_msgs::Header header(const ros::Time& stamp, const std::string& frame) {
  std_msgs::Header h;
  h.stamp = stamp;
  h.frame_id = frame;
  return h;
}

}  // namespace

std::string sensor_frame(const std::string& body, Sensor s) {
  static const char* const names[kSensorCount] = {"imu_link",  "gps_link",   "mag_link",
                                                  "baro_link", "range_link", "odom_sensor_link"};
  const std::string base = "base_link";
  if (body.size() >= base.size() && body.compare(body.size() - base.size(), base.size(), base) == 0) {
    return body.substr(0, body.size() - base.size()) + names[static_cast<int>(s)];
  }
  return body + "_" + names[static_cast<int>(s)];
}

void read_deprecated_imu(ParamReader& params, SensorOverrides& o) {
  const auto deprecated = [&](const char* name, const char* key) {
    const bool given = params.has(name);
    if (given) {
      ROS_WARN("%s is deprecated: use %s in the airframe file (sensors: section)", params.resolved(name).c_str(), key);
    }
    return given;
  };
  if (deprecated("imu/gyro_noise", "sensors.imu.gyroscope.noise_density (= ~imu/gyro_noise / sqrt(rate))")) {
    o.gyro_noise = params.non_negative("imu/gyro_noise", 0.0);
  }
  if (deprecated("imu/accel_noise", "sensors.imu.accelerometer.noise_density (= ~imu/accel_noise / sqrt(rate))")) {
    o.accel_noise = params.non_negative("imu/accel_noise", 0.0);
  }
  if (deprecated("imu/gyro_bias", "sensors.imu.gyroscope.bias")) {
    o.gyro_bias = params.vector3("imu/gyro_bias", Eigen::Vector3d::Zero());
  }
  if (deprecated("imu/accel_bias", "sensors.imu.accelerometer.bias")) {
    o.accel_bias = params.vector3("imu/accel_bias", Eigen::Vector3d::Zero());
  }
  if (deprecated("imu/seed", "sensors.seed (or ~sensors_seed)")) {
    o.seed = static_cast<std::uint32_t>(params.integer("imu/seed", 0, 0));
  }
}

SensorPublishers::SensorPublishers(ros::NodeHandle nh, const Vehicle& vehicle, std::string world_frame,
                                   std::string body_frame)
    : vehicle_(vehicle), world_frame_(std::move(world_frame)), body_frame_(std::move(body_frame)) {
  for (int i = 0; i < kSensorCount; ++i) frames_.push_back(sensor_frame(body_frame_, static_cast<Sensor>(i)));
  const SensorSchedule& on = suite().schedule();
  const auto enabled = [&](Sensor s) { return on.on(s); };
  // Relative names (RotorS's where it has one): a namespace gives a second vehicle.
  // `imu` always, as before the other sensors (a subscriber may wait for it).
  imu_pub_ = ListenedPublisher::advertise<sensor_msgs::Imu>(nh, "imu", 10);
  if (enabled(Sensor::kGps)) {
    gps_pub_ = ListenedPublisher::advertise<sensor_msgs::NavSatFix>(nh, "gps", 10);
    ground_speed_pub_ = ListenedPublisher::advertise<geometry_msgs::TwistStamped>(nh, "ground_speed", 10);
  }
  if (enabled(Sensor::kMagnetometer)) mag_pub_ = ListenedPublisher::advertise<sensor_msgs::MagneticField>(nh, "magnetic_field", 10);
  if (enabled(Sensor::kBarometer)) {
    pressure_pub_ = ListenedPublisher::advertise<sensor_msgs::FluidPressure>(nh, "air_pressure", 10);
    temperature_pub_ = ListenedPublisher::advertise<sensor_msgs::Temperature>(nh, "temperature", 10);
  }
  if (enabled(Sensor::kRangefinder)) range_pub_ = ListenedPublisher::advertise<sensor_msgs::Range>(nh, "range", 10);
  if (enabled(Sensor::kNoisyOdometry)) noisy_odom_pub_ = ListenedPublisher::advertise<nav_msgs::Odometry>(nh, "odom/noisy", 10);
}

std::vector<geometry_msgs::TransformStamped> SensorPublishers::static_transforms() const {
  std::vector<geometry_msgs::TransformStamped> out;
  const SensorsConfig& c = suite().config();
  const Mounting* mountings[kSensorCount] = {&c.imu.mounting,       &c.gps.mounting,         &c.magnetometer.mounting,
                                             &c.barometer.mounting, &c.rangefinder.mounting, &c.noisy_odometry.mounting};
  for (int i = 0; i < kSensorCount; ++i) {
    if (!suite().schedule().on(static_cast<Sensor>(i))) continue;
    geometry_msgs::TransformStamped tf;
    tf.header.frame_id = body_frame_;
    tf.child_frame_id = frames_[i];
    tf.transform.translation = to_vector3_msg(mountings[i]->position);
    tf.transform.rotation = to_quaternion_msg(Eigen::Quaterniond(mountings[i]->rotation()));
    out.push_back(tf);
  }
  return out;
}

void SensorPublishers::publish(const ros::Time& origin, double dt) {
  const SensorSuite& s = suite();
  // One function per sensor; each stamped at the step it was measured at.
  const auto stamp = [&](long step) { return origin + ros::Duration(static_cast<double>(step) * dt); };
  // A message nobody listens to is not built (swarms).
  if (s.fresh(Sensor::kImu) && imu_pub_.listened()) publish_imu(stamp(s.imu().step));
  if (s.fresh(Sensor::kGps) && (gps_pub_.listened() || ground_speed_pub_.listened())) {
    publish_gps(stamp(s.gps().step));
  }
  if (s.fresh(Sensor::kMagnetometer) && mag_pub_.listened()) publish_magnetic_field(stamp(s.magnetic_field().step));
  if (s.fresh(Sensor::kBarometer) && (pressure_pub_.listened() || temperature_pub_.listened())) {
    publish_air_pressure(stamp(s.barometer().step));
  }
  if (s.fresh(Sensor::kRangefinder) && range_pub_.listened()) publish_range(stamp(s.range().step));
  if (s.fresh(Sensor::kNoisyOdometry) && noisy_odom_pub_.listened()) {
    publish_noisy_odometry(stamp(s.odometry().step));
  }
}

void SensorPublishers::publish_imu(const ros::Time& stamp) {
  const ImuReading& r = suite().imu().reading;
  sensor_msgs::Imu imu;
  imu.header = header(stamp, frame(Sensor::kImu));
  // The sensor frame's true attitude in the world (an orientation estimate's stand-in).
  imu.orientation = to_quaternion_msg(vehicle_.state().attitude *
                                      Eigen::Quaterniond(suite().config().imu.mounting.rotation()));
  imu.angular_velocity = to_vector3_msg(r.angular_velocity);
  imu.linear_acceleration = to_vector3_msg(r.linear_acceleration);
  // The white noise per sample, sigma_d^2 (the bias is not in it).
  diagonal(imu.angular_velocity_covariance, 0, 3, std::pow(suite().imu_model().gyroscope().sigma_d(), 2));
  diagonal(imu.linear_acceleration_covariance, 0, 3, std::pow(suite().imu_model().accelerometer().sigma_d(), 2));
  imu_pub_.publish(imu);
}

void SensorPublishers::publish_gps(const ros::Time& stamp) {
  const GpsReading& r = suite().gps().reading;
  sensor_msgs::NavSatFix fix;
  fix.header = header(stamp, frame(Sensor::kGps));
  fix.status.status = sensor_msgs::NavSatStatus::STATUS_FIX;
  fix.status.service = sensor_msgs::NavSatStatus::SERVICE_GPS;
  fix.latitude = r.latitude;
  fix.longitude = r.longitude;
  fix.altitude = r.altitude;
  // NavSatFix: east, north, up.
  for (int i = 0; i < 3; ++i) fix.position_covariance[4 * i] = r.position_variance(i);
  fix.position_covariance_type = sensor_msgs::NavSatFix::COVARIANCE_TYPE_DIAGONAL_KNOWN;
  gps_pub_.publish(fix);
  geometry_msgs::TwistStamped speed;  // as RotorS: the velocity in the world (ENU)
  speed.header = header(stamp, world_frame_);
  speed.twist.linear = to_vector3_msg(r.velocity);
  ground_speed_pub_.publish(speed);
}

void SensorPublishers::publish_magnetic_field(const ros::Time& stamp) {
  sensor_msgs::MagneticField m;
  m.header = header(stamp, frame(Sensor::kMagnetometer));
  m.magnetic_field = to_vector3_msg(suite().magnetic_field().reading);  // T
  diagonal(m.magnetic_field_covariance, 0, 3, suite().magnetometer_model().variance());
  mag_pub_.publish(m);
}

void SensorPublishers::publish_air_pressure(const ros::Time& stamp) {
  const BarometerReading& r = suite().barometer().reading;
  sensor_msgs::FluidPressure p;
  p.header = header(stamp, frame(Sensor::kBarometer));
  p.fluid_pressure = r.pressure;  // Pa
  p.variance = r.variance;
  pressure_pub_.publish(p);
  sensor_msgs::Temperature t;
  t.header = p.header;
  t.temperature = r.temperature - 273.15;  // sensor_msgs/Temperature: degrees Celsius
  temperature_pub_.publish(t);
}

void SensorPublishers::publish_range(const ros::Time& stamp) {
  const RangefinderConfig& c = suite().config().rangefinder;
  sensor_msgs::Range r;
  r.header = header(stamp, frame(Sensor::kRangefinder));  // the beam along its +x
  r.radiation_type = sensor_msgs::Range::INFRARED;
  r.field_of_view = static_cast<float>(c.field_of_view);
  r.min_range = static_cast<float>(c.min_range);
  r.max_range = static_cast<float>(c.max_range);
  r.range = static_cast<float>(suite().range().reading.range);  // +-Inf per REP 117
  range_pub_.publish(r);
}

void SensorPublishers::publish_noisy_odometry(const ros::Time& stamp) {
  const OdometryReading& r = suite().odometry().reading;
  const Eigen::Vector4d sigma = suite().odometry_model().sigmas();
  nav_msgs::Odometry odom;
  odom.header = header(stamp, world_frame_);
  odom.child_frame_id = frame(Sensor::kNoisyOdometry);
  odom.pose.pose.position = to_point_msg(r.position);
  odom.pose.pose.orientation = to_quaternion_msg(r.orientation);
  odom.twist.twist.linear = to_vector3_msg(r.velocity);  // the child frame, as nav_msgs/Odometry says
  odom.twist.twist.angular = to_vector3_msg(r.angular_velocity);
  diagonal(odom.pose.covariance, 0, 3, sigma(0) * sigma(0));
  diagonal(odom.pose.covariance, 3, 3, sigma(1) * sigma(1));
  diagonal(odom.twist.covariance, 0, 3, sigma(2) * sigma(2));
  diagonal(odom.twist.covariance, 3, 3, sigma(3) * sigma(3));
  noisy_odom_pub_.publish(odom);
}

}  // namespace quadrotor_sim
