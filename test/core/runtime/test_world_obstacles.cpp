// Vehicles against the shapes of a world file: the contact stops the motion
// into a surface (no penetration), a fast impact crashes the vehicle (its
// rotors stop), reset clears it; and the airframe's collision radius is the
// sphere it collides as.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "quadrotor_sim/core/runtime/world.hpp"
#include "test_util.hpp"

namespace qs = quadrotor_sim;
using Eigen::Vector3d;

namespace {

/// A world file in the test's temporary folder.
std::string world_file(const std::string& name, const std::string& yaml) {
  const std::string path = testing::TempDir() + "/" + name + ".yaml";
  std::ofstream(path) << yaml;
  return path;
}

// A wall whose face is the plane x = 2, and a tree (a cylinder) at x = 5, y = 3.
const char* const kWallAndTree = R"(shapes:
  - {type: box, name: wall, size: [0.2, 10, 10], position: [2.1, 0, 5]}
  - {type: cylinder, name: tree, radius: 0.15, height: 8, position: [5, 3, 4]}
)";

struct Flight {
  qs::World world;
  qs::Vehicle* v = nullptr;
  Flight(const std::string& world_path, const Vector3d& start, const Vector3d& velocity) : world([&] {
    qs::WorldOptions o;
    o.world = world_path;
    return o;
  }()) {
    qs::VehicleOptions vo;
    vo.initial_position = start;
    vo.start_at_hover = true;
    vo.command_timeout = 1e300;
    vo.sensors.enabled = false;
    v = &world.add_vehicle(qs::test::frozen("hummingbird_x_drag_free"), vo);
    qs::State x = v->state();
    x.velocity = x.attitude.conjugate() * velocity;
    v->place(x);
  }
};

}  // namespace

TEST(WorldObstacles, AtTwoMetresASecondTheDroneStopsAtTheWallLessItsRadius) {
  Flight f(world_file("wall", kWallAndTree), Vector3d(0.0, 0.0, 1.0), Vector3d(2.0, 0.0, 0.0));
  const double r = f.world.options().spheres.radius;  // the airframe gives none
  double deepest = 0.0;
  int began = 0;
  for (int k = 0; k < 2000; ++k) {
    f.world.step();
    began += f.v->last_step().contact_began;
    deepest = std::max(deepest, f.v->state().position.x() - (2.0 - r));
  }
  EXPECT_LE(deepest, 1e-3);  // never more than 1 mm into the wall
  EXPECT_EQ(began, 1);        // one contact, resting on the wall after it
  EXPECT_NEAR(f.v->state().position.x(), 2.0 - r, 1e-3);
  EXPECT_LT(std::abs(f.v->state().world_velocity().x()), 1e-3);
  EXPECT_FALSE(f.v->crashed());
  const qs::VehicleCounters c = f.v->counters();
  EXPECT_GE(c.collisions, 1u);
  EXPECT_EQ(c.crashes, 0u);
  const qs::WorldContact& contact = f.v->world_contact();
  EXPECT_EQ(f.world.scene()->shape_name(contact.shape), "wall");
  EXPECT_EQ(*contact.shape_name, "wall");
  EXPECT_NEAR(contact.normal.x(), -1.0, 1e-9);
  EXPECT_NEAR(contact.point.x(), 2.0, 1e-9);
}

TEST(WorldObstacles, AtEightMetresASecondIntoATreeItCrashesUntilReset) {
  Flight f(world_file("tree", kWallAndTree), Vector3d(3.0, 3.0, 1.0), Vector3d(8.0, 0.0, 0.0));  // past the wall
  bool crashed_now = false;
  double impact = 0.0;
  for (int k = 0; k < 1000 && !f.v->crashed(); ++k) {
    f.world.step();
    crashed_now = f.v->last_step().crashed;
    if (f.v->last_step().touched_world) impact = f.v->world_contact().impact_speed;
  }
  ASSERT_TRUE(f.v->crashed());
  EXPECT_TRUE(crashed_now);
  EXPECT_GT(impact, f.world.geometry().contact.crash_speed);
  EXPECT_EQ(f.world.scene()->shape_name(f.v->world_contact().shape), "tree");
  EXPECT_TRUE(f.v->state().rotor_speeds.isZero(0.0));  // stopped at once
  for (int k = 0; k < 100; ++k) f.world.step();
  EXPECT_TRUE(f.v->crashed());
  EXPECT_TRUE(f.v->rotor_commands().isZero(0.0));  // the held hover command no longer acts
  EXPECT_EQ(f.v->counters().crashes, 1u);
  f.v->reset();
  EXPECT_FALSE(f.v->crashed());
  f.world.step();
  EXPECT_FALSE(f.v->rotor_commands().isZero(0.0));
}

TEST(WorldObstacles, TheAirframesCollisionRadiusIsTheSphere) {
  qs::Airframe a = qs::test::frozen("hummingbird_x_drag_free");
  a.collision_radius = 0.1;
  qs::WorldOptions o;
  o.world = world_file("wall_radius", kWallAndTree);
  qs::World w(o);
  qs::VehicleOptions vo;
  vo.initial_position = Vector3d(1.95, 0.0, 1.0);  // 0.05 m from the wall
  vo.start_at_hover = true;
  vo.command_timeout = 1e300;
  vo.sensors.enabled = false;
  qs::Vehicle& v = w.add_vehicle(a, vo);
  w.step();
  EXPECT_NEAR(v.state().position.x(), 2.0 - 0.1, 1e-6);  // pushed out to 0.1 m, not 0.25 m
}

TEST(WorldObstacles, ABadWorldFileIsRefusedNamingIt) {
  qs::WorldOptions o;
  o.world = world_file("bad", "shapes:\n  - {type: box, size: [1, -1, 1]}\n");
  try {
    qs::World w(o);
    FAIL() << "a negative size was taken";
  } catch (const qs::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("size"), std::string::npos) << e.what();
  }
}

TEST(WorldObstacles, TheAirframeKeyIsReadAndChecked) {
  const std::string text = qs::test::read_file(std::string(QS_TEST_AIRFRAME_DIR) + "/hummingbird_x_drag_free.yaml");
  EXPECT_DOUBLE_EQ(*qs::parse_airframe(text + "\ncollision: {radius: 0.3}\n", "c.yaml").collision_radius, 0.3);
  EXPECT_FALSE(qs::parse_airframe(text, "c.yaml").collision_radius.has_value());
  EXPECT_THROW(qs::parse_airframe(text + "\ncollision: {radius: -1}\n", "c.yaml"), qs::AirframeError);
  EXPECT_THROW(qs::parse_airframe(text + "\ncollision: {radus: 1}\n", "c.yaml"), qs::AirframeError);
}

// The World gives its vehicles' sensors its shapes: a rangefinder pointing
// down over a box 1.5 m tall reads its height above the box's top; beside
// the box, above the airframe's ground (z = 0).
TEST(WorldObstacles, TheRangefinderSeesTheWorldsShapesAndTheGround) {
  qs::WorldOptions o;
  o.world = world_file("pedestal", "shapes:\n  - {type: box, name: pedestal, size: [2, 2, 1.5], position: [0, 0, 0.75]}\n");
  qs::World world(o);
  qs::Airframe a = qs::test::frozen("hummingbird_x_drag_free");
  for (int i = 0; i < qs::kSensorCount; ++i) qs::sensor_common(a.sensors, static_cast<qs::Sensor>(i)).enabled = false;
  a.sensors.rangefinder.enabled = true;
  a.sensors.rangefinder.noise = false;
  const auto range_at = [&](const Vector3d& p) {
    qs::VehicleOptions vo;
    vo.initial_position = p;
    vo.start_at_hover = true;
    vo.command_timeout = 1e300;
    qs::Vehicle& v = world.add_vehicle(a, vo);
    for (int k = 0; k < 20; ++k) world.step();
    EXPECT_GT(v.sensors().rangefinder().step, 0);
    return v.sensors().rangefinder().reading.range;
  };
  EXPECT_NEAR(range_at(Vector3d(0.2, 0.1, 4.0)), 4.0 - 1.5, 1e-2);
  EXPECT_NEAR(range_at(Vector3d(6.0, 0.0, 4.0)), 4.0, 1e-2);
}
