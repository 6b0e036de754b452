// A world file: the obstacles around the vehicles (boxes, spheres,
// cylinders, planes, meshes, octomaps and the seeded forest and room
// generators) and how a body meets them. Read strictly, like every file of
// the package: an unknown key or a wrong type is a ConfigError naming the
// file and the key. The format: docs/worlds.md. No ROS.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace quadrotor_sim {

/// What a loaded shape is. A forest gives cylinders, a room boxes and
/// cylinders, an octomap one kVoxels shape; none of them stays a generator.
enum class ShapeType { kBox, kSphere, kCylinder, kPlane, kMesh, kVoxels };

/// "box", "sphere", "cylinder", "plane", "mesh", "voxels".
const char* shape_type_name(ShapeType type);

/// One occupied leaf of an octomap: an axis-aligned cube of the map's frame.
struct Voxel {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< m, the shape's frame
  double size = 0.0;                                 ///< edge, m
};

/// One solid in the world frame. Its frame: `position` and `rotation`
/// (R_ws = Rz(yaw) Ry(pitch) Rx(roll), shape -> world, as a sensor's mounting).
struct Shape {
  ShapeType type = ShapeType::kBox;
  std::string name;       ///< unique in the world; a generator's parts: "NAME/tree3", "NAME/wall+x1"
  std::size_t entry = 0;  ///< index of the `shapes` entry it comes from
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< m, world
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  /// kBox: edge lengths along its x, y, z, centred on its position, m.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  /// kSphere, kCylinder: m.
  double radius = 0.0;
  /// kCylinder: length along its z, centred on its position, m.
  double height = 0.0;
  /// kPlane: the plane through its position, normal along its z, solid on
  /// the side of its -z (a half-space), infinite.
  /// kMesh: triangles in its frame (scaled), m; a surface, not a solid.
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  /// kVoxels: the octomap's occupied leaves in its frame.
  std::vector<Voxel> voxels;
};

/// How a body meets the obstacles (read and checked here; the defaults are
/// stated in docs/worlds.md).
struct ContactConfig {
  double restitution = 0.0;  ///< normal speed after / before, in [0, 1]: 0 stops it
  double friction = 0.5;     ///< Coulomb coefficient, >= 0
  double crash_speed = 4.0;  ///< m/s of normal speed at or above which a contact is a crash, > 0
};

/// A loaded world file.
struct WorldGeometry {
  std::vector<Shape> shapes;  ///< in the file's order, each generator's parts in theirs
  std::size_t entries = 0;    ///< entries of the file's `shapes` list
  ContactConfig contact;
};

/// Reads a world file; mesh and octomap paths are relative to its folder.
/// Throws ConfigError naming the file and the key (a missing mesh or
/// octomap file: its path too).
WorldGeometry load_world_geometry(const std::string& path);

/// The same from YAML text: `source` names it in errors, `base_dir` is the
/// folder relative paths start from.
WorldGeometry parse_world_geometry(const std::string& yaml_text, const std::string& source,
                                   const std::string& base_dir);

/// Throws ConfigError (naming `source` and the shape) unless every shape's
/// sizes are finite and positive and its frame finite, as the loader
/// guarantees (for worlds built in code).
void validate_world_geometry(const WorldGeometry& world, const std::string& source);

}  // namespace quadrotor_sim
