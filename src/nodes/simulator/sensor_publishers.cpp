#include "quadrotor_sim/nodes/simulator/sensor_publishers.hpp"

#include <utility>

#include "quadrotor_sim/nodes/common/conversions.hpp"
#include "quadrotor_sim/nodes/common/param_reader.hpp"
#include "ray_topics.hpp"
#include "sensor_topics.hpp"

namespace quadrotor_sim {

using sensor_topics::Publisher;

// Every sensor's publisher, in the list's order (the order they advertise in).
struct SensorPublishers::Topics {
#define QS_SENSOR_PUBLISHER(Type, key) Publisher<Type##Sensor> key;
  QS_SENSORS(QS_SENSOR_PUBLISHER)
#undef QS_SENSOR_PUBLISHER
};

std::string sensor_frame(const std::string& body, Sensor s) {
#define QS_SENSOR_FRAME(Type, key) Publisher<Type##Sensor>::kFrame,
  static const char* const names[kSensorCount] = {QS_SENSORS(QS_SENSOR_FRAME)};
#undef QS_SENSOR_FRAME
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
#define QS_SENSOR_ADVERTISE(Type, key) Publisher<Type##Sensor>(nh, on.on(Sensor::k##Type)),
  topics_.reset(new Topics{QS_SENSORS(QS_SENSOR_ADVERTISE)});
#undef QS_SENSOR_ADVERTISE
}

SensorPublishers::~SensorPublishers() = default;

std::vector<geometry_msgs::TransformStamped> SensorPublishers::static_transforms() const {
  std::vector<geometry_msgs::TransformStamped> out;
  for (int i = 0; i < kSensorCount; ++i) {
    const Sensor s = static_cast<Sensor>(i);
    if (!suite().schedule().on(s)) continue;
    const Mounting& m = sensor_common(suite().config(), s).mounting;
    geometry_msgs::TransformStamped tf;
    tf.header.frame_id = body_frame_;
    tf.child_frame_id = frames_[i];
    tf.transform.translation = to_vector3_msg(m.position);
    tf.transform.rotation = to_quaternion_msg(Eigen::Quaterniond(m.rotation()));
    out.push_back(tf);
    if (s == Sensor::kDepthCamera) {
      // The image's optical frame beside the camera's (REP 103).
      tf.header.frame_id = frames_[i];
      tf.child_frame_id = sensor_topics::optical_frame(frames_[i]);
      tf.transform.translation = to_vector3_msg(Eigen::Vector3d::Zero());
      tf.transform.rotation = to_quaternion_msg(sensor_topics::optical_in_sensor());
      out.push_back(tf);
    }
  }
  return out;
}

void SensorPublishers::publish(const ros::Time& origin, double dt) {
  const SensorSuite& s = suite();
  // Each fresh reading stamped at the step it was measured at; a message
  // nobody listens to is not built (swarms).
  const auto fresh = [&](auto& publisher, Sensor sensor, long step) {
    if (!s.fresh(sensor) || !publisher.listened()) return;
    publisher.publish({s, vehicle_, origin + ros::Duration(static_cast<double>(step) * dt),
                       frames_[static_cast<int>(sensor)], world_frame_});
  };
#define QS_SENSOR_PUBLISH(Type, key) fresh(topics_->key, Sensor::k##Type, s.key().step);
  QS_SENSORS(QS_SENSOR_PUBLISH)
#undef QS_SENSOR_PUBLISH
}

}  // namespace quadrotor_sim
