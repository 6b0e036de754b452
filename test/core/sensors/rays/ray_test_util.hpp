// Shapes for the ray sensors' tests: a box, a sphere, a cylinder, a scene
// of them.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "quadrotor_sim/core/config/yaml_reader.hpp"
#include "quadrotor_sim/core/dynamics/airframe.hpp"
#include "quadrotor_sim/core/geometry/scene.hpp"

namespace quadrotor_sim::test {

inline Shape box(const Eigen::Vector3d& position, const Eigen::Vector3d& size) {
  Shape s;
  s.type = ShapeType::kBox;
  s.position = position;
  s.size = size;
  return s;
}

inline Shape sphere(const Eigen::Vector3d& position, double radius) {
  Shape s;
  s.type = ShapeType::kSphere;
  s.position = position;
  s.radius = radius;
  return s;
}

/// Its axis along world z.
inline Shape cylinder(const Eigen::Vector3d& position, double radius, double height) {
  Shape s;
  s.type = ShapeType::kCylinder;
  s.position = position;
  s.radius = radius;
  s.height = height;
  return s;
}

inline Scene scene_of(std::vector<Shape> shapes) {
  WorldGeometry w;
  for (std::size_t k = 0; k < shapes.size(); ++k) shapes[k].name = "s" + std::to_string(k);
  w.shapes = std::move(shapes);
  w.entries = w.shapes.size();
  return Scene(w);
}

/// The default airframe with `sensors:\n  <key>: <section>`, as test.yaml.
inline Airframe with_sensor(const std::string& key, const std::string& section) {
  return parse_airframe(
      read_text_file<AirframeError>(std::string(QS_AIRFRAME_DIR) + "/hummingbird_x.yaml", "airframe file") +
          "sensors:\n  " + key + ": " + section + "\n",
      "test.yaml");
}

/// with_sensor's error ("" if it loads).
inline std::string sensor_error(const std::string& key, const std::string& section) {
  try {
    with_sensor(key, section);
  } catch (const AirframeError& e) {
    return e.what();
  }
  return "";
}

}  // namespace quadrotor_sim::test
