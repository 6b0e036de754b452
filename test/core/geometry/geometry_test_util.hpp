// Helpers of the geometry tests: a folder of this test case's own (ctest
// runs the cases in parallel), world files and models written into it.
#pragma once

#include <gtest/gtest.h>
#include <octomap/OcTree.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "quadrotor_sim/core/config/config_error.hpp"
#include "quadrotor_sim/core/geometry/world_geometry.hpp"

namespace quadrotor_sim::test {

/// A fresh folder for the running test case, removed with it.
class TempFolder {
 public:
  TempFolder() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() / ("qs_geometry_" + std::string(info->test_suite_name()) + "_" +
                                                      info->name() + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempFolder() { std::filesystem::remove_all(path_); }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;

  /// Writes `text` to the relative path `name` (folders made); its full path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path file = path_ / name;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file) << text;
    return file.string();
  }
  std::string path(const std::string& name = "") const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

/// A cube of edge 2 centred at the origin as an OBJ (8 vertices, 12 triangles).
inline std::string cube_obj() {
  return "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
         "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n"
         "f 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";
}

/// The same cube as an ASCII STL (each triangle's own three corners).
inline std::string cube_stl() {
  const double v[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                          {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  const int f[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                        {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  std::string s = "solid cube\n";
  for (const auto& t : f) {
    s += " facet normal 0 0 0\n  outer loop\n";
    for (int k : t) {
      s +=
          "   vertex " + std::to_string(v[k][0]) + " " + std::to_string(v[k][1]) + " " + std::to_string(v[k][2]) + "\n";
    }
    s += "  endloop\n endfacet\n";
  }
  return s + "endsolid cube\n";
}

/// models/cube.obj and models/cube.stl in `folder`: the cube above.
inline void write_cube_models(const TempFolder& folder) {
  folder.write("models/cube.obj", cube_obj());
  folder.write("models/cube.stl", cube_stl());
}

/// An octree of resolution `resolution` with the cells holding `occupied` marked occupied.
inline octomap::OcTree octree_with(double resolution, const std::vector<octomap::point3d>& occupied) {
  octomap::OcTree tree(resolution);
  for (const octomap::point3d& p : occupied) tree.updateNode(p, true);
  return tree;
}

/// The world of the YAML text `yaml`, read as the file `world.yaml` of `folder`.
inline WorldGeometry world_of(const TempFolder& folder, const std::string& yaml) {
  return load_world_geometry(folder.write("world.yaml", yaml));
}

/// What loading it throws ("" if it loads).
inline std::string error_of(const TempFolder& folder, const std::string& yaml) {
  try {
    world_of(folder, yaml);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace quadrotor_sim::test
