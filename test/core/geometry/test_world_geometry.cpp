// World files: every shape type and generator read as the file says, the
// generators reproducible from their seed, the shipped worlds, and each bad
// input refused naming its key or file.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "geometry_test_util.hpp"
#include "quadrotor_sim/core/geometry/world_geometry.hpp"

namespace qs = quadrotor_sim;
using qs::test::error_of;
using qs::test::TempFolder;
using qs::test::world_of;

namespace {

const char* const kForest = R"(
shapes:
  - type: forest
    name: woods
    position: [0, 0, 0.5]
    area: [[2, -10], [42, 10]]
    count: 300
    trunk_radius: [0.1, 0.3]
    height: [3, 8]
    seed: 11
)";

}  // namespace

TEST(WorldGeometry, ReadsTheAnalyticShapes) {
  TempFolder folder;
  const qs::WorldGeometry w = world_of(folder, R"(
shapes:
  - {type: box, name: crate, position: [1, 2, 3], rpy: [0.1, -0.2, 0.3], size: [1, 2, 4]}
  - {type: sphere, radius: 0.5}
  - {type: cylinder, radius: 0.25, height: 3, position: [0, 0, 1.5]}
  - {type: plane, position: [0, 0, -1], rpy: [0.5, 0, 0]}
)");
  ASSERT_EQ(w.shapes.size(), 4u);
  EXPECT_EQ(w.entries, 4u);
  const qs::Shape& box = w.shapes[0];
  EXPECT_EQ(box.type, qs::ShapeType::kBox);
  EXPECT_EQ(box.name, "crate");
  EXPECT_EQ(box.position, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(box.size, Eigen::Vector3d(1, 2, 4));
  // R = Rz(yaw) Ry(pitch) Rx(roll), written out.
  const double r = 0.1, p = -0.2, y = 0.3;
  Eigen::Matrix3d Rz, Ry, Rx;
  Rz << std::cos(y), -std::sin(y), 0, std::sin(y), std::cos(y), 0, 0, 0, 1;
  Ry << std::cos(p), 0, std::sin(p), 0, 1, 0, -std::sin(p), 0, std::cos(p);
  Rx << 1, 0, 0, 0, std::cos(r), -std::sin(r), 0, std::sin(r), std::cos(r);
  EXPECT_LT((box.rotation - Rz * Ry * Rx).cwiseAbs().maxCoeff(), 1e-15);
  // Default names: the type and the entry's index.
  EXPECT_EQ(w.shapes[1].name, "sphere1");
  EXPECT_EQ(w.shapes[1].radius, 0.5);
  EXPECT_EQ(w.shapes[1].rotation, Eigen::Matrix3d::Identity());
  EXPECT_EQ(w.shapes[2].name, "cylinder2");
  EXPECT_EQ(w.shapes[2].height, 3.0);
  EXPECT_EQ(w.shapes[3].type, qs::ShapeType::kPlane);
  EXPECT_STREQ(qs::shape_type_name(w.shapes[3].type), "plane");
  EXPECT_STREQ(qs::shape_type_name(qs::ShapeType::kVoxels), "voxels");
  EXPECT_NEAR(w.shapes[3].rotation.col(2).dot(Eigen::Vector3d(0, -std::sin(0.5), std::cos(0.5))), 1.0, 1e-15);
}

TEST(WorldGeometry, ContactDefaultsAndValues) {
  TempFolder folder;
  const qs::ContactConfig d = world_of(folder, "shapes: []\n").contact;
  EXPECT_EQ(d.restitution, 0.0);
  EXPECT_EQ(d.friction, 0.5);
  EXPECT_EQ(d.crash_speed, 4.0);
  const qs::ContactConfig c =
      world_of(folder, "shapes: []\ncontact: {restitution: 0.3, friction: 0.8, crash_speed: 2.5}\n").contact;
  EXPECT_EQ(c.restitution, 0.3);
  EXPECT_EQ(c.friction, 0.8);
  EXPECT_EQ(c.crash_speed, 2.5);
}

TEST(WorldGeometry, MeshesLoadRelativeToTheWorldFile) {
  TempFolder folder;
  qs::test::write_cube_models(folder);
  const qs::WorldGeometry w = world_of(folder, R"(
shapes:
  - {type: mesh, file: models/cube.obj, scale: [1, 2, 3]}
  - {type: mesh, file: models/cube.stl, scale: 0.5}
)");
  ASSERT_EQ(w.shapes.size(), 2u);
  for (const qs::Shape& s : w.shapes) {
    EXPECT_EQ(s.type, qs::ShapeType::kMesh);
    EXPECT_EQ(s.triangles.size(), 12u) << s.name;
  }
  EXPECT_EQ(w.shapes[0].vertices.size(), 8u);
  Eigen::Vector3d top = Eigen::Vector3d::Constant(-1e9);
  for (const Eigen::Vector3d& v : w.shapes[0].vertices) top = top.cwiseMax(v);
  EXPECT_EQ(top, Eigen::Vector3d(1, 2, 3));  // the cube's corner (1, 1, 1) scaled
  for (const Eigen::Vector3d& v : w.shapes[1].vertices) EXPECT_EQ(v.cwiseAbs(), Eigen::Vector3d::Constant(0.5));
}

TEST(WorldGeometry, OctomapsGiveTheirOccupiedLeavesAsVoxels) {
  TempFolder folder;
  // Two separate cells, and a 2 x 2 x 2 block that the binary file prunes
  // into one leaf twice their size.
  // (Cells of 0.2 m at their centres; the block's eight share a parent.)
  std::vector<octomap::point3d> cells = {{2.1f, 0.1f, 0.1f}, {-1.1f, 0.7f, 0.1f}};
  for (float x : {0.1f, 0.3f}) {
    for (float y : {3.3f, 3.5f}) {
      for (float z : {0.1f, 0.3f}) cells.emplace_back(x, y, z);
    }
  }
  octomap::OcTree tree = qs::test::octree_with(0.2, cells);
  tree.updateNode(octomap::point3d(5.1f, 5.1f, 5.1f), false);  // free: not a voxel
  ASSERT_TRUE(tree.writeBinary(folder.path("map.bt")));
  ASSERT_TRUE(tree.write(folder.path("map.ot")));
  const qs::WorldGeometry w = world_of(folder, R"(
shapes:
  - {type: octomap, file: map.bt}
  - {type: octomap, file: map.ot, position: [0, 0, 10]}
)");
  ASSERT_EQ(w.shapes.size(), 2u);
  const qs::Shape& bt = w.shapes[0];
  EXPECT_EQ(bt.type, qs::ShapeType::kVoxels);
  ASSERT_EQ(bt.voxels.size(), 3u);
  double total = 0.0;
  std::set<double> sizes;
  for (const qs::Voxel& v : bt.voxels) {
    total += v.size * v.size * v.size;
    sizes.insert(v.size);
    if (v.size > 0.3) {
      EXPECT_LT((v.centre - Eigen::Vector3d(0.2, 3.4, 0.2)).norm(), 1e-6);
    }
  }
  EXPECT_NEAR(total, 10 * 0.008, 1e-9);  // ten cells of 0.2^3
  EXPECT_EQ(sizes.size(), 2u);
  bool found = false;
  for (const qs::Voxel& v : bt.voxels) found |= (v.centre - Eigen::Vector3d(2.1, 0.1, 0.1)).norm() < 1e-6;
  EXPECT_TRUE(found);
  // The .ot: the same leaves.
  ASSERT_EQ(w.shapes[1].voxels.size(), 3u);
  double ot_total = 0.0;
  for (const qs::Voxel& v : w.shapes[1].voxels) ot_total += v.size * v.size * v.size;
  EXPECT_NEAR(ot_total, 10 * 0.008, 1e-9);
  EXPECT_EQ(w.shapes[1].position, Eigen::Vector3d(0, 0, 10));
}

TEST(WorldGeometry, ForestIsReproducibleFromItsSeed) {
  TempFolder folder;
  const qs::WorldGeometry a = world_of(folder, kForest);
  const qs::WorldGeometry b = world_of(folder, kForest);
  ASSERT_EQ(a.shapes.size(), 300u);
  ASSERT_EQ(b.shapes.size(), 300u);
  for (std::size_t k = 0; k < a.shapes.size(); ++k) {
    const qs::Shape &s = a.shapes[k], &t = b.shapes[k];
    EXPECT_EQ(s.type, qs::ShapeType::kCylinder);
    EXPECT_EQ(s.name, "woods/tree" + std::to_string(k));
    EXPECT_EQ(s.entry, 0u);
    // Bit for bit.
    EXPECT_EQ(s.position, t.position);
    EXPECT_EQ(s.radius, t.radius);
    EXPECT_EQ(s.height, t.height);
    // Inside the area, within the ranges, standing on z = 0.5.
    EXPECT_GE(s.position.x(), 2.0);
    EXPECT_LT(s.position.x(), 42.0);
    EXPECT_GE(s.position.y(), -10.0);
    EXPECT_LT(s.position.y(), 10.0);
    EXPECT_GE(s.radius, 0.1);
    EXPECT_LE(s.radius, 0.3);
    EXPECT_GE(s.height, 3.0);
    EXPECT_LE(s.height, 8.0);
    EXPECT_NEAR(s.position.z() - s.height / 2, 0.5, 1e-12);
  }
  // Spread over the area, not bunched: each half of it has 150 +- 40 trees.
  const auto east =
      std::count_if(a.shapes.begin(), a.shapes.end(), [](const qs::Shape& s) { return s.position.x() > 22; });
  EXPECT_NEAR(static_cast<double>(east), 150.0, 40.0);
  // Another seed, another forest.
  std::string other = kForest;
  other.replace(other.find("seed: 11"), 8, "seed: 12");
  const qs::WorldGeometry c = world_of(folder, other);
  EXPECT_NE(c.shapes[0].position, a.shapes[0].position);
}

TEST(WorldGeometry, ForestDensityGivesTreesPerSquareMetre) {
  TempFolder folder;
  const qs::WorldGeometry w = world_of(folder, R"(
shapes:
  - {type: forest, area: [[0, 0], [20, 10]], density: 0.125, trunk_radius: [0.2, 0.2], height: [5, 5], seed: 1}
)");
  ASSERT_EQ(w.shapes.size(), 25u);  // 0.125 x 200 m^2
  EXPECT_EQ(w.shapes[0].name, "forest0/tree0");
  EXPECT_EQ(w.shapes[24].radius, 0.2);
}

TEST(WorldGeometry, RoomWallsSplitAroundTheirOpenings) {
  TempFolder folder;
  const qs::WorldGeometry w = world_of(folder, R"(
shapes:
  - type: room
    name: hall
    size: [10, 6, 3]
    wall_thickness: 0.2
    floor: true
    openings:
      - {wall: +x, center: [0.5, 1.5], size: [1, 1]}
      - {wall: -y, center: [-3, 1], size: [1, 2]}
    seed: 4
)");
  std::map<std::string, double> area;  // of each wall's face, u by z
  double floor_volume = 0.0;
  for (const qs::Shape& s : w.shapes) {
    ASSERT_EQ(s.type, qs::ShapeType::kBox) << s.name;
    if (s.name == "hall/floor") {
      floor_volume = s.size.prod();
      continue;
    }
    ASSERT_EQ(s.name.rfind("hall/wall", 0), 0u) << s.name;
    const std::string wall = s.name.substr(9, 2);  // "hall/wall+x0" -> "+x"
    area[wall] += (wall[1] == 'x' ? s.size.y() : s.size.x()) * s.size.z();
    if (wall == "+x") {
      EXPECT_NEAR(s.position.x(), 5.1, 1e-12) << s.name;  // inside its wall's slab
    }
    if (wall == "-y") {
      EXPECT_NEAR(s.position.y(), -3.1, 1e-12) << s.name;
    }
  }
  // The +-x walls cover the corners: (6 + 2 x 0.2) x 3; the +-y walls 10 x 3.
  EXPECT_NEAR(area["+x"], 6.4 * 3 - 1.0, 1e-12);
  EXPECT_NEAR(area["-x"], 6.4 * 3, 1e-12);
  EXPECT_NEAR(area["+y"], 10 * 3, 1e-12);
  EXPECT_NEAR(area["-y"], 10 * 3 - 2.0, 1e-12);
  EXPECT_NEAR(floor_volume, 10.4 * 6.4 * 0.2, 1e-12);
  // The window's wall in 4 boxes: below it and above it the whole width,
  // beside it the rest; the door's in 3; one box for each other wall.
  EXPECT_EQ(w.shapes.size(), 4u + 1u + 1u + 3u + 1u);
  const auto has_box = [&](const Eigen::Vector3d& centre, const Eigen::Vector3d& size) {
    return std::any_of(w.shapes.begin(), w.shapes.end(), [&](const qs::Shape& s) {
      return (s.position - centre).norm() < 1e-12 && (s.size - size).norm() < 1e-12;
    });
  };
  EXPECT_TRUE(has_box({5.1, 0, 0.5}, {0.2, 6.4, 1}));     // the sill
  EXPECT_TRUE(has_box({5.1, 0, 2.5}, {0.2, 6.4, 1}));     // the lintel
  EXPECT_TRUE(has_box({5.1, -1.6, 1.5}, {0.2, 3.2, 1}));  // beside it: u from -3.2 to 0
  EXPECT_TRUE(has_box({5.1, 2.1, 1.5}, {0.2, 2.2, 1}));   // and from 1 to 3.2
  EXPECT_TRUE(has_box({-4.25, -3.1, 1}, {1.5, 0.2, 2}));  // beside the door: x from -5 to -3.5
  EXPECT_TRUE(has_box({1.25, -3.1, 1}, {7.5, 0.2, 2}));   // and from -2.5 to 5
  EXPECT_TRUE(has_box({0, -3.1, 2.5}, {10, 0.2, 1}));     // above it
}

TEST(WorldGeometry, RoomPillarsStandApartInside) {
  TempFolder folder;
  const char* room = R"(
shapes:
  - {type: room, size: [8, 8, 2.5], wall_thickness: 0.1, pillars: {count: 6, radius: 0.3}, seed: 9}
)";
  const qs::WorldGeometry w = world_of(folder, room);
  std::vector<const qs::Shape*> pillars;
  for (const qs::Shape& s : w.shapes) {
    if (s.type == qs::ShapeType::kCylinder) pillars.push_back(&s);
  }
  ASSERT_EQ(pillars.size(), 6u);
  for (std::size_t i = 0; i < pillars.size(); ++i) {
    EXPECT_EQ(pillars[i]->name, "room0/pillar" + std::to_string(i));
    EXPECT_EQ(pillars[i]->height, 2.5);
    EXPECT_EQ(pillars[i]->position.z(), 1.25);
    EXPECT_LE(std::abs(pillars[i]->position.x()), 4 - 0.3);
    EXPECT_LE(std::abs(pillars[i]->position.y()), 4 - 0.3);
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_GE((pillars[i]->position - pillars[j]->position).norm(), 0.6);
    }
  }
  EXPECT_EQ(world_of(folder, room).shapes.back().position, pillars.back()->position);
}

TEST(WorldGeometry, ShippedWorldsLoad) {
  const std::string dir = std::string(QS_CONFIG_DIR) + "/worlds/";
  EXPECT_TRUE(qs::load_world_geometry(dir + "empty.yaml").shapes.empty());

  const qs::WorldGeometry forest = qs::load_world_geometry(dir + "forest.yaml");
  std::size_t trees = 0;
  double nearest = 1e9;
  for (const qs::Shape& s : forest.shapes) {
    if (s.type != qs::ShapeType::kCylinder) continue;
    ++trees;
    nearest = std::min(nearest, s.position.head<2>().norm() - s.radius);
  }
  EXPECT_GE(trees, 500u);
  EXPECT_GE(nearest, 2.0);  // a clear start at the origin

  const qs::WorldGeometry indoor = qs::load_world_geometry(dir + "indoor.yaml");
  int walls = 0, pillars = 0;
  for (const qs::Shape& s : indoor.shapes) {
    walls += s.name.find("/wall") != std::string::npos;
    pillars += s.name.find("/pillar") != std::string::npos;
  }
  EXPECT_GT(walls, 4);  // at least one wall split around an opening
  EXPECT_GE(pillars, 2);
}

TEST(WorldGeometry, RefusesBadFilesNamingTheKey) {
  TempFolder folder;
  const auto refused = [&](const std::string& yaml, const std::vector<std::string>& parts) {
    const std::string e = error_of(folder, yaml);
    EXPECT_NE(e, "") << yaml;
    EXPECT_NE(e.find(folder.path("world.yaml")), std::string::npos) << e;
    for (const std::string& p : parts) EXPECT_NE(e.find(p), std::string::npos) << "'" << p << "' not in: " << e;
  };
  // Unknown keys, with the nearest known one.
  refused("shapes:\n  - {type: box, sise: [1, 1, 1]}\n", {"'shapes[0].sise'", "did you mean 'size'"});
  refused("shapes: []\nshape: []\n", {"'shape'", "did you mean 'shapes'"});
  refused("shapes: []\ncontact: {frictoin: 1}\n", {"'contact.frictoin'", "did you mean 'friction'"});
  refused("shapes:\n  - {type: boxx, size: [1, 1, 1]}\n", {"'shapes[0].type'", "did you mean 'box'"});
  refused("shapes:\n  - {type: sphere, radius: 1, size: [1, 1, 1]}\n", {"'shapes[0].size'", "unknown key"});
  // Wrong types.
  refused("shapes:\n  - {type: box, size: big}\n", {"'shapes[0].size'", "expected a list of numbers"});
  refused("shapes:\n  - {type: sphere, radius: [1]}\n", {"'shapes[0].radius'", "expected a number"});
  refused("shapes:\n  - {type: sphere, radius: 1, position: [1, 2]}\n", {"'shapes[0].position'", "expected 3 numbers"});
  refused("shapes: {type: box}\n", {"'shapes'", "expected a list"});
  refused("shapes:\n  - {type: room, size: [4, 4, 2], wall_thickness: 0.1, floor: maybe, seed: 1}\n",
          {"'shapes[0].floor'", "true or false"});
  // Sizes and numbers.
  refused("shapes:\n  - {type: box, size: [1, -2, 1]}\n", {"'shapes[0].size'", "must be > 0, got -2"});
  refused("shapes:\n  - {type: cylinder, radius: 1, height: 0}\n", {"'shapes[0].height'", "must be > 0"});
  refused("shapes:\n  - {type: sphere, radius: .nan}\n", {"'shapes[0].radius'", "finite"});
  refused("shapes:\n  - {type: sphere}\n", {"'shapes[0].radius'", "missing"});
  refused("shapes:\n  - {type: mesh, file: m.obj, scale: -1}\n", {"'shapes[0].scale'", "must be > 0"});
  refused("shapes: []\ncontact: {restitution: 1.5}\n", {"'contact.restitution'", "[0, 1]"});
  refused("shapes: []\ncontact: {crash_speed: 0}\n", {"'contact.crash_speed'", "must be > 0"});
  // Model files.
  refused("shapes:\n  - {type: mesh, file: models/none.stl}\n", {"'shapes[0].file'", folder.path("models/none.stl")});
  refused("shapes:\n  - {type: octomap, file: none.bt}\n", {"'shapes[0].file'", folder.path("none.bt")});
  folder.write("model.dae", "x");
  refused("shapes:\n  - {type: mesh, file: model.dae}\n", {"'shapes[0].file'", "STL, OBJ or PLY"});
  folder.write("broken.stl", "solid nothing\n");
  refused("shapes:\n  - {type: mesh, file: broken.stl}\n", {"'shapes[0].file'", folder.path("broken.stl")});
  folder.write("broken.bt", "not an octree\n");
  refused("shapes:\n  - {type: octomap, file: broken.bt}\n", {"'shapes[0].file'", "octomap"});
  // Generators.
  const std::string trees = "trunk_radius: [0.1, 0.2], height: [2, 4]";
  refused("shapes:\n  - {type: forest, area: [[0, 0], [10, 10]], count: 5, " + trees + "}\n",
          {"'shapes[0].seed'", "missing", "seed"});
  refused("shapes:\n  - {type: room, size: [4, 4, 2], wall_thickness: 0.1}\n", {"'shapes[0].seed'", "missing"});
  refused("shapes:\n  - {type: forest, area: [[0, 0], [10, 10]], count: 2.5, seed: 1, " + trees + "}\n",
          {"'shapes[0].count'", "whole number"});
  refused("shapes:\n  - {type: forest, area: [[0, 0], [10, 10]], count: -1, seed: 1, " + trees + "}\n",
          {"'shapes[0].count'", "whole number"});
  refused("shapes:\n  - {type: forest, area: [[0, 0], [10, 10]], count: 1, density: 1, seed: 1, " + trees + "}\n",
          {"'shapes[0]'", "one of count and density"});
  refused(
      "shapes:\n  - {type: forest, area: [[0, 0], [10, 10]], count: 1, seed: 1, trunk_radius: [0.3, 0.2], height: [2, "
      "4]}\n",
      {"'shapes[0].trunk_radius'", "greater than max"});
  refused("shapes:\n  - {type: forest, area: [[10, 0], [0, 10]], count: 1, seed: 1, " + trees + "}\n",
          {"'shapes[0].area'", "xmin < xmax"});
  refused("shapes:\n  - {type: forest, area: [0, 0, 10, 10], count: 1, seed: 1, " + trees + "}\n",
          {"'shapes[0].area'"});
  refused("shapes:\n  - {type: forest, area: [[0, 0], [10, 10]], count: 1, seed: -3, " + trees + "}\n",
          {"'shapes[0].seed'", "whole number"});
  const std::string room = "{type: room, size: [4, 4, 2], wall_thickness: 0.1, seed: 1, ";
  refused("shapes:\n  - " + room + "openings: [{wall: x+, center: [0, 1], size: [1, 1]}]}\n",
          {"'shapes[0].openings[0].wall'", "did you mean '+x'"});
  refused("shapes:\n  - " + room + "openings: [{wall: +x, center: [1.8, 1], size: [1, 1]}]}\n",
          {"'shapes[0].openings[0]'", "does not fit in wall +x"});
  refused("shapes:\n  - " + room + "openings: [{wall: +y, center: [0, 1], size: [1, 1], depth: 1}]}\n",
          {"'shapes[0].openings[0].depth'", "unknown key"});
  refused("shapes:\n  - " + room + "pillars: {count: 50, radius: 0.5}}\n",
          {"'shapes[0].pillars.count'", "cannot place"});
  // Names are unique.
  refused("shapes:\n  - {type: sphere, radius: 1, name: a}\n  - {type: sphere, radius: 1, name: a}\n",
          {"'shapes[1].name'", "shapes[0]"});
  refused(
      "shapes:\n  - {type: sphere, radius: 1, name: forest1/tree0}\n  - {type: forest, area: [[0, 0], [1, 1]], count: "
      "1, trunk_radius: [0.1, 0.1], height: [1, 1], seed: 1}\n",
      {"'shapes[1].name'", "'forest1/tree0'"});
  // Not YAML, a key twice.
  refused("shapes: [\n", {"not valid YAML"});
  refused("shapes:\n  - {type: sphere, radius: 1, radius: 2}\n", {"'shapes[0].radius'", "given twice"});
}

TEST(WorldGeometry, RefusesAShapeBuiltInCodeThatIsNotValid) {
  qs::WorldGeometry w;
  qs::Shape s;
  s.name = "bad";
  s.type = qs::ShapeType::kSphere;
  s.radius = -1.0;
  w.shapes.push_back(s);
  try {
    qs::validate_world_geometry(w, "code");
    FAIL() << "a negative radius was taken";
  } catch (const qs::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("shape 'bad' radius"), std::string::npos) << e.what();
  }
}
