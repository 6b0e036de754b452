#include "model_files.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <octomap/AbstractOcTree.h>
#include <octomap/OcTree.h>

#include <assimp/Importer.hpp>
#include <memory>

namespace quadrotor_sim {

std::string read_mesh_file(const std::string& path, const Eigen::Vector3d& scale, Shape& shape) {
  Assimp::Importer importer;
  // Every face a triangle, shared corners once, the file's node transforms
  // applied (an OBJ or STL has none; a PLY may).
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices);
  if (!scene) return std::string("not a mesh Assimp can read: ") + importer.GetErrorString();
  shape.vertices.clear();
  shape.triangles.clear();
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    const auto first = static_cast<std::uint32_t>(shape.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      shape.vertices.emplace_back(scale.x() * p.x, scale.y() * p.y, scale.z() * p.z);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by triangulation
      shape.triangles.push_back({first + face.mIndices[0], first + face.mIndices[1], first + face.mIndices[2]});
    }
  }
  for (const Eigen::Vector3d& v : shape.vertices) {
    if (!v.allFinite()) return "a vertex is not finite";
  }
  if (shape.triangles.empty()) return "it has no triangle";
  return "";
}

std::string read_octomap_file(const std::string& path, Shape& shape) {
  std::unique_ptr<octomap::OcTree> tree;
  if (path.size() >= 3 && path.compare(path.size() - 3, 3, ".bt") == 0) {
    tree = std::make_unique<octomap::OcTree>(0.1);  // the file sets the resolution
    if (!tree->readBinary(path)) return "not a binary octomap (.bt) OctoMap can read";
  } else {
    std::unique_ptr<octomap::AbstractOcTree> read(octomap::AbstractOcTree::read(path));
    if (!read) return "not an octomap (.ot) OctoMap can read";
    auto* occupancy = dynamic_cast<octomap::OcTree*>(read.get());
    if (!occupancy) return "an octomap of type " + read->getTreeType() + ", not OcTree";
    read.release();
    tree.reset(occupancy);
  }
  shape.voxels.clear();
  for (auto it = tree->begin_leafs(), end = tree->end_leafs(); it != end; ++it) {
    if (!tree->isNodeOccupied(*it)) continue;
    shape.voxels.push_back({Eigen::Vector3d(it.getX(), it.getY(), it.getZ()), it.getSize()});
  }
  return "";
}

}  // namespace quadrotor_sim
