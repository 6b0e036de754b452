// The world's shapes as markers (nodes/simulator/world_markers.hpp), for
// what the rostest's world file does not hold: an octomap's voxels (a
// CUBE_LIST per leaf size) and a tilted plane (its slab's top face on it).
#include "quadrotor_sim/nodes/simulator/world_markers.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace quadrotor_sim {
namespace {

TEST(WorldMarkers, VoxelsMakeACubeListPerLeafSizeWithUniqueIds) {
  WorldGeometry world;
  Shape box;
  box.type = ShapeType::kBox;
  box.size = Eigen::Vector3d(1.0, 2.0, 3.0);
  world.shapes.push_back(box);
  Shape map;
  map.type = ShapeType::kVoxels;
  map.position = Eigen::Vector3d(10.0, 0.0, 0.0);
  map.voxels = {{Eigen::Vector3d(0.05, 0.05, 0.05), 0.1},
                {Eigen::Vector3d(0.4, 0.4, 0.4), 0.2},
                {Eigen::Vector3d(0.15, 0.05, 0.05), 0.1}};
  world.shapes.push_back(map);

  const visualization_msgs::MarkerArray array = to_world_markers(world, "map");
  ASSERT_EQ(array.markers.size(), 3u);
  EXPECT_EQ(array.markers[0].ns, "box");
  EXPECT_EQ(array.markers[0].id, 0);
  const visualization_msgs::Marker& fine = array.markers[1];
  const visualization_msgs::Marker& coarse = array.markers[2];
  for (const auto* m : {&fine, &coarse}) {
    EXPECT_EQ(m->type, visualization_msgs::Marker::CUBE_LIST);
    EXPECT_EQ(m->ns, "voxels");
    EXPECT_EQ(m->header.frame_id, "map");
    EXPECT_EQ(m->pose.position.x, 10.0);
  }
  EXPECT_EQ(fine.id, 1);
  EXPECT_EQ(coarse.id, 2);
  EXPECT_EQ(fine.scale.x, 0.1);
  EXPECT_EQ(fine.scale.z, 0.1);
  ASSERT_EQ(fine.points.size(), 2u);
  EXPECT_EQ(fine.points[1].x, 0.15);
  EXPECT_EQ(coarse.scale.y, 0.2);
  ASSERT_EQ(coarse.points.size(), 1u);
  EXPECT_EQ(coarse.points[0].z, 0.4);
}

TEST(WorldMarkers, ATiltedPlanesSlabHasItsTopFaceOnThePlane) {
  WorldGeometry world;
  Shape plane;
  plane.type = ShapeType::kPlane;
  plane.position = Eigen::Vector3d(1.0, 2.0, 3.0);
  plane.rotation = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();  // normal +x
  world.shapes.push_back(plane);

  const visualization_msgs::MarkerArray array = to_world_markers(world, "world");
  ASSERT_EQ(array.markers.size(), 1u);
  const visualization_msgs::Marker& m = array.markers[0];
  EXPECT_EQ(m.type, visualization_msgs::Marker::CUBE);
  EXPECT_EQ(m.scale.z, 0.01);
  // the centre half the thickness behind the plane, along its normal (+x)
  EXPECT_NEAR(m.pose.position.x, 1.0 - 0.005, 1e-12);
  EXPECT_NEAR(m.pose.position.y, 2.0, 1e-12);
  EXPECT_NEAR(m.pose.position.z, 3.0, 1e-12);
  // q of a quarter turn about y: (cos 45 deg, 0, sin 45 deg, 0)
  EXPECT_NEAR(m.pose.orientation.w, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(m.pose.orientation.y, std::sqrt(0.5), 1e-12);
}

}  // namespace
}  // namespace quadrotor_sim
