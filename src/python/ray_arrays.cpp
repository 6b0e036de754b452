// The readings of the sensors that cast rays (the depth camera, the lidar,
// the laser scan) for every vehicle at once, as float32 numpy arrays: one
// copy of each vehicle's image or scan (a block each), no Python loop over
// pixels. Glue only: the readings are the core's (core/sensors/rays/).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "quadrotor_sim/core/sensors/sensor_suite.hpp"

namespace quadrotor_sim::python {

namespace {

using FloatArray = py::array_t<float, py::array::c_style>;
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

/// The buffer a batch of float32 readings is written to (output_of).
FloatArray float_output(const py::object& out, const std::vector<py::ssize_t>& shape, const std::string& what) {
  return output_of<float>(out, shape, "float32", what);
}

/// Every vehicle's `key` sensor's configuration, which must be on for each
/// and alike in `size` (the reading's shape per vehicle); ValueError
/// naming the first vehicle that differs.
template <typename Config, typename Size>
Size common_size(const World& w, Sensor s, const Config& (*config)(const SensorsConfig&), Size (*size)(const Config&),
                 const std::string& what) {
  if (w.size() == 0) throw py::value_error(what + ": the world has no vehicles");
  Size first{};
  for (int i = 0; i < w.size(); ++i) {
    const SensorSuite& suite = w.vehicle(i).sensors();
    if (!suite.schedule().on(s)) {
      throw py::value_error(what + ": vehicle " + std::to_string(i) + " has no " + sensor_key(s) +
                            " (its airframe's sensors." + sensor_key(s) + " is off or has no rate)");
    }
    const Size n = size(config(suite.config()));
    if (i == 0) {
      first = n;
    } else if (n != first) {
      throw py::value_error(what + ": the vehicles' " + sensor_key(s) + " readings differ in shape (vehicle " +
                            std::to_string(i) + " unlike vehicle 0)");
    }
  }
  return first;
}

struct ImageSize {
  py::ssize_t height = 0, width = 0;
  bool operator!=(const ImageSize& o) const { return height != o.height || width != o.width; }
};

const DepthCameraConfig& depth_config(const SensorsConfig& c) { return c.depth_camera; }
ImageSize depth_size(const DepthCameraConfig& c) { return {c.height, c.width}; }
const LidarConfig& lidar_config(const SensorsConfig& c) { return c.lidar; }
py::ssize_t lidar_beams(const LidarConfig& c) {
  return static_cast<py::ssize_t>(c.elevations().size()) * c.horizontal_samples;
}
const LaserScanConfig& scan_config(const SensorsConfig& c) { return c.laser_scan; }
py::ssize_t scan_beams(const LaserScanConfig& c) { return c.samples; }

/// M x H x W z-depths (m; +inf, -inf and NaN as the image has them; NaN
/// everywhere before a vehicle's first image).
FloatArray depth_images(const PyWorld& pw, const py::object& out) {
  const World& w = pw.world();
  const ImageSize n = common_size(w, Sensor::kDepthCamera, depth_config, depth_size, "depth_images");
  FloatArray a = float_output(out, {w.size(), n.height, n.width}, "depth_images");
  float* block = a.mutable_data();
  const auto pixels = static_cast<std::size_t>(n.height * n.width);
  for (int i = 0; i < w.size(); ++i, block += pixels) {
    const std::vector<float>& z = w.vehicle(i).sensors().depth_camera().reading.depth;
    if (z.size() == pixels) {
      std::memcpy(block, z.data(), pixels * sizeof(float));
    } else {
      std::fill(block, block + pixels, kNaN);
    }
  }
  return a;
}

/// M x N x 3 points (sensor frame, m), N = channels x horizontal_samples,
/// beam j of ring r at r horizontal_samples + j; NaN where a beam returned
/// nothing.
FloatArray lidar_points(const PyWorld& pw, const py::object& out) {
  const World& w = pw.world();
  const py::ssize_t beams = common_size(w, Sensor::kLidar, lidar_config, lidar_beams, "lidar_points");
  FloatArray a = float_output(out, {w.size(), beams, 3}, "lidar_points");
  float* block = a.mutable_data();
  for (int i = 0; i < w.size(); ++i, block += 3 * beams) {
    std::fill(block, block + 3 * beams, kNaN);
    for (const LidarPoint& p : w.vehicle(i).sensors().lidar().reading.points) {
      float* xyz = block + 3 * static_cast<py::ssize_t>(p.beam);
      xyz[0] = p.x;
      xyz[1] = p.y;
      xyz[2] = p.z;
    }
  }
  return a;
}

/// M x N ranges (m; +-inf per REP 117; NaN before a vehicle's first scan).
FloatArray laser_scans(const PyWorld& pw, const py::object& out) {
  const World& w = pw.world();
  const py::ssize_t beams = common_size(w, Sensor::kLaserScan, scan_config, scan_beams, "laser_scans");
  FloatArray a = float_output(out, {w.size(), beams}, "laser_scans");
  float* row = a.mutable_data();
  for (int i = 0; i < w.size(); ++i, row += beams) {
    const std::vector<float>& r = w.vehicle(i).sensors().laser_scan().reading.ranges;
    if (static_cast<py::ssize_t>(r.size()) == beams) {
      std::memcpy(row, r.data(), r.size() * sizeof(float));
    } else {
      std::fill(row, row + beams, kNaN);
    }
  }
  return a;
}

}  // namespace

void bind_ray_sensors(py::class_<PyWorld>& world) {
  world
      .def("depth_images", &depth_images, py::arg("out") = py::none(),
           "Every vehicle's latest depth image, M x height x width float32: z-depth (m) along the optical axis, "
           "+inf past max_range, -inf nearer than min_range, NaN for a dropout (REP 117/118); pixel (u, v) at "
           "[:, v, u]. All NaN before a vehicle's first image. Every vehicle needs sensors.depth_camera on, of "
           "one size.")
      .def("lidar_points", &lidar_points, py::arg("out") = py::none(),
           "Every vehicle's latest lidar scan, M x N x 3 float32 (x, y, z in the lidar's frame, m), N = channels "
           "x horizontal_samples: ring r (0 the lowest), column j at [:, r * horizontal_samples + j]; NaN where "
           "a beam returned nothing (or before the first scan).")
      .def("laser_scans", &laser_scans, py::arg("out") = py::none(),
           "Every vehicle's latest 2D scan, M x samples float32 ranges (m), beam i at angle_min + i "
           "angle_increment; +inf past max_range, -inf below min_range (REP 117); NaN before the first scan.");
}

}  // namespace quadrotor_sim::python
