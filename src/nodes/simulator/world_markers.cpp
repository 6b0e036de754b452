#include "quadrotor_sim/nodes/simulator/world_markers.hpp"

#include <Eigen/Geometry>
#include <map>

namespace quadrotor_sim {
namespace {

// A plane is infinite; drawn as a square this wide, this thick (m), its
// top face on the plane.
constexpr double kPlaneSide = 200.0;
constexpr double kPlaneThickness = 0.01;

std_msgs::ColorRGBA colour_of(ShapeType type) {
  // Neutral, told apart by type: greys and muted earth tones.
  std_msgs::ColorRGBA c;
  c.a = 1.0;
  switch (type) {
    case ShapeType::kBox: c.r = 0.60; c.g = 0.60; c.b = 0.62; break;
    case ShapeType::kSphere: c.r = 0.55; c.g = 0.58; c.b = 0.65; break;
    case ShapeType::kCylinder: c.r = 0.50; c.g = 0.40; c.b = 0.30; break;
    case ShapeType::kPlane: c.r = 0.45; c.g = 0.47; c.b = 0.45; c.a = 0.6; break;
    case ShapeType::kMesh: c.r = 0.65; c.g = 0.62; c.b = 0.55; break;
    case ShapeType::kVoxels: c.r = 0.50; c.g = 0.55; c.b = 0.50; break;
  }
  return c;
}

geometry_msgs::Point point_of(const Eigen::Vector3d& p) {
  geometry_msgs::Point m;
  m.x = p.x();
  m.y = p.y();
  m.z = p.z();
  return m;
}

geometry_msgs::Pose pose_of(const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation) {
  geometry_msgs::Pose pose;
  pose.position = point_of(position);
  const Eigen::Quaterniond q(rotation);
  pose.orientation.w = q.w();
  pose.orientation.x = q.x();
  pose.orientation.y = q.y();
  pose.orientation.z = q.z();
  return pose;
}

void set_scale(visualization_msgs::Marker& m, double x, double y, double z) {
  m.scale.x = x;
  m.scale.y = y;
  m.scale.z = z;
}

}  // namespace

visualization_msgs::MarkerArray to_world_markers(const WorldGeometry& world, const std::string& frame) {
  visualization_msgs::MarkerArray array;
  int id = 0;
  for (const Shape& shape : world.shapes) {
    visualization_msgs::Marker m;
    m.header.frame_id = frame;  // stamp 0: the latest transform, for a static world
    m.ns = shape_type_name(shape.type);
    m.action = visualization_msgs::Marker::ADD;
    m.pose = pose_of(shape.position, shape.rotation);
    m.color = colour_of(shape.type);
    switch (shape.type) {
      case ShapeType::kBox:
        m.type = visualization_msgs::Marker::CUBE;
        set_scale(m, shape.size.x(), shape.size.y(), shape.size.z());
        break;
      case ShapeType::kSphere:
        m.type = visualization_msgs::Marker::SPHERE;
        set_scale(m, 2.0 * shape.radius, 2.0 * shape.radius, 2.0 * shape.radius);
        break;
      case ShapeType::kCylinder:
        m.type = visualization_msgs::Marker::CYLINDER;  // rviz's: axis along z, centred, as the shape's
        set_scale(m, 2.0 * shape.radius, 2.0 * shape.radius, shape.height);
        break;
      case ShapeType::kPlane: {
        // The solid is below z = 0 of its frame: the slab's top face on it.
        m.type = visualization_msgs::Marker::CUBE;
        const Eigen::Vector3d centre = shape.position - shape.rotation.col(2) * (0.5 * kPlaneThickness);
        m.pose = pose_of(centre, shape.rotation);
        set_scale(m, kPlaneSide, kPlaneSide, kPlaneThickness);
        break;
      }
      case ShapeType::kMesh:
        m.type = visualization_msgs::Marker::TRIANGLE_LIST;
        set_scale(m, 1.0, 1.0, 1.0);
        for (const auto& t : shape.triangles) {
          for (const std::uint32_t v : t) m.points.push_back(point_of(shape.vertices[v]));
        }
        break;
      case ShapeType::kVoxels: {
        // A CUBE_LIST has one cube size: one list per leaf size.
        std::map<double, visualization_msgs::Marker> by_size;
        for (const Voxel& v : shape.voxels) {
          auto [it, added] = by_size.try_emplace(v.size, m);
          if (added) {
            it->second.type = visualization_msgs::Marker::CUBE_LIST;
            set_scale(it->second, v.size, v.size, v.size);
          }
          it->second.points.push_back(point_of(v.centre));
        }
        for (auto& [size, list] : by_size) {
          list.id = id++;
          array.markers.push_back(list);
        }
        continue;
      }
    }
    m.id = id++;
    array.markers.push_back(m);
  }
  return array;
}

ros::Publisher publish_world_markers(ros::NodeHandle nh, const WorldGeometry& world, const std::string& frame) {
  ros::Publisher pub = nh.advertise<visualization_msgs::MarkerArray>("world/markers", 1, /*latch=*/true);
  pub.publish(to_world_markers(world, frame));
  return pub;
}

}  // namespace quadrotor_sim
