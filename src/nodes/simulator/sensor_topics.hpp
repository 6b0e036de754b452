// Each sensor's publisher, one for each sensor of the core's list
// (sensor_list.hpp): the name of its frame beside the body's, its topics,
// and its latest reading as sensor_msgs (SI units, covariances from the
// model). SensorPublishers (sensor_publishers.cpp) advertises and calls
// them. A new sensor's publisher goes here. ROS glue only.
#pragma once

#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/FluidPressure.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/MagneticField.h>
#include <sensor_msgs/NavSatFix.h>
#include <sensor_msgs/Range.h>
#include <sensor_msgs/Temperature.h>
#include <std_msgs/Header.h>

#include <cmath>
#include <string>

#include "quadrotor_sim/core/runtime/vehicle.hpp"
#include "quadrotor_sim/nodes/common/conversions.hpp"
#include "quadrotor_sim/nodes/common/listened_publisher.hpp"

namespace quadrotor_sim::sensor_topics {

// Diagonal covariance of a row-major 3x3 (9) or 6x6 (36) matrix.
template <typename Array>
void diagonal(Array& covariance, int first, int n, double variance) {
  const int side = covariance.size() == 36 ? 6 : 3;
  for (int i = first; i < first + n; ++i) covariance[i * side + i] = variance;
}

inline std_msgs::Header header(const ros::Time& stamp, const std::string& frame) {
  std_msgs::Header h;
  h.stamp = stamp;
  h.frame_id = frame;
  return h;
}

// What a sensor's publisher builds its messages from: the suite, the
// vehicle, the step's stamp and the frames.
struct Context {
  const SensorSuite& suite;
  const Vehicle& vehicle;
  ros::Time stamp;           ///< when the reading was measured
  const std::string& frame;  ///< the sensor's
  const std::string& world;  ///< the world frame
};

// Each sensor's publisher: the name of its frame beside the body's, its
// topics (relative names, RotorS's where it has one; advertised when the
// sensor is on), whether anyone listens, and its latest reading as messages.
template <typename S>
struct Publisher;

template <>
struct Publisher<ImuSensor> {
  static constexpr const char* kFrame = "imu_link";
  // `imu` always, as before the other sensors (a subscriber may wait for it).
  Publisher(ros::NodeHandle& nh, bool) : imu(ListenedPublisher::advertise<sensor_msgs::Imu>(nh, "imu", 10)) {}
  bool listened() const { return imu.listened(); }
  void publish(const Context& c) const {
    const ImuReading& r = c.suite.imu().reading;
    sensor_msgs::Imu m;
    m.header = header(c.stamp, c.frame);
    // The sensor frame's true attitude in the world (an orientation estimate's stand-in).
    m.orientation =
        to_quaternion_msg(c.vehicle.state().attitude * Eigen::Quaterniond(c.suite.config().imu.mounting.rotation()));
    m.angular_velocity = to_vector3_msg(r.angular_velocity);
    m.linear_acceleration = to_vector3_msg(r.linear_acceleration);
    // The white noise per sample, sigma_d^2 (the bias is not in it).
    diagonal(m.angular_velocity_covariance, 0, 3, std::pow(c.suite.imu_model().gyroscope().sigma_d(), 2));
    diagonal(m.linear_acceleration_covariance, 0, 3, std::pow(c.suite.imu_model().accelerometer().sigma_d(), 2));
    imu.publish(m);
  }
  ListenedPublisher imu;
};

template <>
struct Publisher<GpsSensor> {
  static constexpr const char* kFrame = "gps_link";
  Publisher(ros::NodeHandle& nh, bool on) {
    if (!on) return;
    fix = ListenedPublisher::advertise<sensor_msgs::NavSatFix>(nh, "gps", 10);
    ground_speed = ListenedPublisher::advertise<geometry_msgs::TwistStamped>(nh, "ground_speed", 10);
  }
  bool listened() const { return fix.listened() || ground_speed.listened(); }
  void publish(const Context& c) const {
    const GpsReading& r = c.suite.gps().reading;
    sensor_msgs::NavSatFix m;
    m.header = header(c.stamp, c.frame);
    m.status.status = sensor_msgs::NavSatStatus::STATUS_FIX;
    m.status.service = sensor_msgs::NavSatStatus::SERVICE_GPS;
    m.latitude = r.latitude;
    m.longitude = r.longitude;
    m.altitude = r.altitude;
    // NavSatFix: east, north, up.
    for (int i = 0; i < 3; ++i) m.position_covariance[4 * i] = r.position_variance(i);
    m.position_covariance_type = sensor_msgs::NavSatFix::COVARIANCE_TYPE_DIAGONAL_KNOWN;
    fix.publish(m);
    geometry_msgs::TwistStamped speed;  // as RotorS: the velocity in the world (ENU)
    speed.header = header(c.stamp, c.world);
    speed.twist.linear = to_vector3_msg(r.velocity);
    ground_speed.publish(speed);
  }
  ListenedPublisher fix, ground_speed;
};

template <>
struct Publisher<MagnetometerSensor> {
  static constexpr const char* kFrame = "mag_link";
  Publisher(ros::NodeHandle& nh, bool on) {
    if (on) field = ListenedPublisher::advertise<sensor_msgs::MagneticField>(nh, "magnetic_field", 10);
  }
  bool listened() const { return field.listened(); }
  void publish(const Context& c) const {
    sensor_msgs::MagneticField m;
    m.header = header(c.stamp, c.frame);
    m.magnetic_field = to_vector3_msg(c.suite.magnetometer().reading.magnetic_field);  // T
    diagonal(m.magnetic_field_covariance, 0, 3, c.suite.magnetometer_model().variance());
    field.publish(m);
  }
  ListenedPublisher field;
};

template <>
struct Publisher<BarometerSensor> {
  static constexpr const char* kFrame = "baro_link";
  Publisher(ros::NodeHandle& nh, bool on) {
    if (!on) return;
    pressure = ListenedPublisher::advertise<sensor_msgs::FluidPressure>(nh, "air_pressure", 10);
    temperature = ListenedPublisher::advertise<sensor_msgs::Temperature>(nh, "temperature", 10);
  }
  bool listened() const { return pressure.listened() || temperature.listened(); }
  void publish(const Context& c) const {
    const BarometerReading& r = c.suite.barometer().reading;
    sensor_msgs::FluidPressure p;
    p.header = header(c.stamp, c.frame);
    p.fluid_pressure = r.pressure;  // Pa
    p.variance = r.variance;
    pressure.publish(p);
    sensor_msgs::Temperature t;
    t.header = p.header;
    t.temperature = r.temperature - 273.15;  // sensor_msgs/Temperature: degrees Celsius
    temperature.publish(t);
  }
  ListenedPublisher pressure, temperature;
};

template <>
struct Publisher<RangefinderSensor> {
  static constexpr const char* kFrame = "range_link";
  Publisher(ros::NodeHandle& nh, bool on) {
    if (on) range = ListenedPublisher::advertise<sensor_msgs::Range>(nh, "range", 10);
  }
  bool listened() const { return range.listened(); }
  void publish(const Context& c) const {
    const RangefinderConfig& config = c.suite.config().rangefinder;
    sensor_msgs::Range r;
    r.header = header(c.stamp, c.frame);  // the beam along its +x
    r.radiation_type = sensor_msgs::Range::INFRARED;
    r.field_of_view = static_cast<float>(config.field_of_view);
    r.min_range = static_cast<float>(config.min_range);
    r.max_range = static_cast<float>(config.max_range);
    r.range = static_cast<float>(c.suite.rangefinder().reading.range);  // +-Inf per REP 117
    range.publish(r);
  }
  ListenedPublisher range;
};

template <>
struct Publisher<NoisyOdometrySensor> {
  static constexpr const char* kFrame = "odom_sensor_link";
  Publisher(ros::NodeHandle& nh, bool on) {
    if (on) odom = ListenedPublisher::advertise<nav_msgs::Odometry>(nh, "odom/noisy", 10);
  }
  bool listened() const { return odom.listened(); }
  void publish(const Context& c) const {
    const OdometryReading& r = c.suite.noisy_odometry().reading;
    const Eigen::Vector4d sigma = c.suite.noisy_odometry_model().sigmas();
    nav_msgs::Odometry m;
    m.header = header(c.stamp, c.world);
    m.child_frame_id = c.frame;
    m.pose.pose.position = to_point_msg(r.position);
    m.pose.pose.orientation = to_quaternion_msg(r.orientation);
    m.twist.twist.linear = to_vector3_msg(r.velocity);  // the child frame, as nav_msgs/Odometry says
    m.twist.twist.angular = to_vector3_msg(r.angular_velocity);
    diagonal(m.pose.covariance, 0, 3, sigma(0) * sigma(0));
    diagonal(m.pose.covariance, 3, 3, sigma(1) * sigma(1));
    diagonal(m.twist.covariance, 0, 3, sigma(2) * sigma(2));
    diagonal(m.twist.covariance, 3, 3, sigma(3) * sigma(3));
    odom.publish(m);
  }
  ListenedPublisher odom;
};

}  // namespace quadrotor_sim::sensor_topics
