// Reading the files a world file names: triangle meshes (STL, OBJ, PLY,
// through Assimp) and octomaps (.bt, .ot, through OctoMap). Private to the
// world loader: their libraries stay out of the core's public headers.
#pragma once

#include <string>

#include "quadrotor_sim/core/geometry/world_geometry.hpp"

namespace quadrotor_sim {

/// Fills shape.vertices (times `scale`, per axis) and shape.triangles from
/// the mesh file at `path`; returns "" or why it could not.
std::string read_mesh_file(const std::string& path, const Eigen::Vector3d& scale, Shape& shape);

/// Fills shape.voxels with the occupied leaves of the octomap at `path`;
/// returns "" or why it could not.
std::string read_octomap_file(const std::string& path, Shape& shape);

}  // namespace quadrotor_sim
