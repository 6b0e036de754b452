#include "sensor_csv.hpp"

#include <cstdio>

#include "command_line.hpp"

namespace quadrotor_sim::cli {

namespace {

// The columns after t, each sensor's reading in its message's units
// (sensor_msgs: m/s^2, rad/s, deg, m, T, Pa, K; ENU and the sensor frame).
const char* const kColumns[kSensorCount] = {
    "ax,ay,az,wx,wy,wz",                       // imu: specific force and rate, sensor frame
    "latitude,longitude,altitude,ve,vn,vu",    // gps: WGS84 deg and m, ENU velocity
    "bx,by,bz",                                // magnetometer: T, sensor frame
    "pressure,temperature",                    // barometer: Pa, K
    "range",                                   // rangefinder: m, +-inf out of range (REP 117)
    "x,y,z,qw,qx,qy,qz,u,v,w,p,q,r",           // noisy_odometry: world pose, sensor-frame twist
};

void put(std::ostream& out, double v) {
  char buf[32];
  // 17 significant digits: the bits read back as they were.
  std::snprintf(buf, sizeof buf, ",%.17g", v);
  out << buf;
}

void put(std::ostream& out, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) put(out, v(i));
}

}  // namespace

SensorCsv::SensorCsv(const std::string& prefix, const SensorSuite& suite) : files_(kSensorCount) {
  for (int i = 0; i < kSensorCount; ++i) {
    if (!suite.schedule().on(static_cast<Sensor>(i))) continue;
    const std::string path = prefix + "." + sensor_key(static_cast<Sensor>(i)) + ".csv";
    files_[i] = std::make_unique<std::ofstream>(path);
    if (!*files_[i]) bad("--sensors: cannot write '" + path + "'");
    *files_[i] << "t," << kColumns[i] << '\n';
    paths_.push_back(path);
  }
}

void SensorCsv::write_fresh(const SensorSuite& s, double dt) {
  for (int i = 0; i < kSensorCount; ++i) {
    const Sensor sensor = static_cast<Sensor>(i);
    if (!files_[i] || !s.fresh(sensor)) continue;
    std::ostream& out = *files_[i];
    const auto stamp = [&](long step) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(step) * dt);
      out << buf;
    };
    switch (sensor) {
      case Sensor::kImu:
        stamp(s.imu().step);
        put(out, s.imu().reading.linear_acceleration);
        put(out, s.imu().reading.angular_velocity);
        break;
      case Sensor::kGps: {
        const GpsReading& g = s.gps().reading;
        stamp(s.gps().step);
        put(out, g.latitude);
        put(out, g.longitude);
        put(out, g.altitude);
        put(out, g.velocity);
        break;
      }
      case Sensor::kMagnetometer:
        stamp(s.magnetic_field().step);
        put(out, s.magnetic_field().reading);
        break;
      case Sensor::kBarometer:
        stamp(s.barometer().step);
        put(out, s.barometer().reading.pressure);
        put(out, s.barometer().reading.temperature);
        break;
      case Sensor::kRangefinder:
        stamp(s.range().step);
        put(out, s.range().reading.range);
        break;
      case Sensor::kNoisyOdometry: {
        const OdometryReading& o = s.odometry().reading;
        stamp(s.odometry().step);
        put(out, o.position);
        put(out, o.orientation.w());
        put(out, o.orientation.x());
        put(out, o.orientation.y());
        put(out, o.orientation.z());
        put(out, o.velocity);
        put(out, o.angular_velocity);
        break;
      }
    }
    out << '\n';
  }
}

bool SensorCsv::good() const {
  for (const auto& f : files_) {
    if (f && !(f->flush())) return false;
  }
  return true;
}

}  // namespace quadrotor_sim::cli
