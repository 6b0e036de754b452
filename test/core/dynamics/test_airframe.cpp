// Airframe files: the shipped ones load; each bad value gives one error that
// names the file and the key.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <string>

#include "quadrotor_sim/core/dynamics/airframe.hpp"
#include "test_util.hpp"

namespace qs = quadrotor_sim;

namespace {

const std::string kGood = qs::test::kMinimalAirframe;

std::string replaced(const std::string& from, const std::string& to) {
  const std::size_t at = kGood.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  std::string s = kGood;
  s.replace(at, from.size(), to);
  return s;
}

// The error of parsing `yaml`, or "" if it parsed.
std::string error_of(const std::string& yaml) { return qs::test::airframe_error(yaml, "test.yaml"); }

}  // namespace

TEST(Airframe, ShippedFilesLoad) {
  for (const char* name : qs::test::kShippedAirframes) {
    const qs::Airframe a = qs::test::shipped(name);
    EXPECT_EQ(a.rotor_count(), 4) << name;
  }
  const qs::Airframe h = qs::test::shipped("hummingbird_x");
  EXPECT_DOUBLE_EQ(h.mass, 0.716);
  EXPECT_DOUBLE_EQ(h.inertia(2, 2), 0.012);
  EXPECT_DOUBLE_EQ(h.rotor_inertia, 7.67e-6);
  EXPECT_EQ(h.rotors[0].spin, qs::Spin::kCw);
}

TEST(Airframe, OptionalKeysDefaultAndAreRead) {
  const qs::Airframe a = qs::parse_airframe(kGood, "good.yaml");
  EXPECT_TRUE(a.drag_linear.isZero());
  EXPECT_TRUE(a.drag_quadratic.isZero());
  EXPECT_TRUE(a.ground_enabled);
  EXPECT_EQ(a.ground_height, 0.0);
  EXPECT_EQ(a.rotor_inertia, 0.0);
  const qs::Airframe b = qs::parse_airframe(
      kGood + "drag: {linear: [0.1, 0.2, 0.3], quadratic: [0.01, 0.02, 0.03]}\n"
              "ground: {enabled: false, height: -2.5}\n",
      "good.yaml");
  EXPECT_EQ(b.drag_linear, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(b.drag_quadratic, Eigen::Vector3d(0.01, 0.02, 0.03));
  EXPECT_FALSE(b.ground_enabled);
  EXPECT_EQ(b.ground_height, -2.5);
}

TEST(Airframe, FullInertiaMatrixIsAccepted) {
  const qs::Airframe a = qs::parse_airframe(
      replaced("inertia: [0.01, 0.01, 0.02]",
               "inertia: [0.01, 0.001, 0.0, 0.001, 0.012, 0.0, 0.0, 0.0, 0.02]"),
      "full.yaml");
  EXPECT_DOUBLE_EQ(a.inertia(0, 1), 0.001);
  EXPECT_DOUBLE_EQ(a.inertia(1, 0), 0.001);
  EXPECT_DOUBLE_EQ(a.inertia(1, 1), 0.012);
}

struct BadCase {
  const char* from;
  const char* to;
  const char* key;  // must appear in the message
};

TEST(Airframe, EachBadValueNamesFileAndKey) {
  const BadCase cases[] = {
      {"mass: 1.0", "", "'mass': missing"},
      {"mass: 1.0", "mass: -1.0", "'mass': must be > 0"},
      {"mass: 1.0", "mass: 0", "'mass': must be > 0"},
      {"mass: 1.0", "mass: .nan", "'mass': must be finite"},
      {"mass: 1.0", "mass: heavy", "'mass': expected a number"},
      {"mass: 1.0", "mass: [1, 2]", "'mass': expected a number"},
      {"inertia: [0.01, 0.01, 0.02]", "", "'inertia': missing"},
      {"inertia: [0.01, 0.01, 0.02]", "inertia: [0.01, 0.01]", "'inertia': expected [Ixx, Iyy, Izz]"},
      {"inertia: [0.01, 0.01, 0.02]", "inertia: [0.01, -0.01, 0.02]", "'inertia': must be positive definite"},
      {"inertia: [0.01, 0.01, 0.02]", "inertia: [0.01, 0.005, 0, 0, 0.01, 0, 0, 0, 0.02]", "'inertia': must be symmetric"},
      {"inertia: [0.01, 0.01, 0.02]", "inertia: [0.01, x, 0.02]", "'inertia[1]': expected a number"},
      {"gravity: 9.81", "", "'gravity': missing"},
      {"gravity: 9.81", "gravity: -9.81", "'gravity': must be >= 0"},
      {"thrust_coefficient: 1.0e-5", "thrust_coefficient: 0", "'rotors.thrust_coefficient': must be > 0"},
      {"torque_coefficient: 1.0e-7", "torque_coefficient: -1e-7", "'rotors.torque_coefficient': must be > 0"},
      {"time_constant: 0.02", "time_constant: 0", "'rotors.time_constant': must be > 0"},
      {"time_constant: 0.02", "", "'rotors.time_constant': missing"},
      {"min_speed: 0.0", "min_speed: -5", "'rotors.min_speed': must be >= 0"},
      {"max_speed: 1000.0", "max_speed: 0.0", "'rotors.max_speed': must be > 0"},
      {"min_speed: 0.0", "min_speed: 2000", "'rotors.max_speed': must be greater than rotors.min_speed"},
      {"spin: cw}\n    - {position: [ 0.1,  0.1", "spin: left}\n    - {position: [ 0.1,  0.1",
       "'rotors.layout[0].spin': expected cw or ccw"},
      {"{position: [-0.1,  0.1, 0.0], spin: cw}", "{spin: cw}", "'rotors.layout[2].position': missing"},
      {"[-0.1, -0.1, 0.0]", "[0.1, 0.1, 0.0]", "'rotors.layout[3].position': duplicates rotors.layout[1]"},
      {"[-0.1, -0.1, 0.0]", "[-0.1, -0.1]", "'rotors.layout[3].position': expected 3 numbers"},
  };
  for (const BadCase& c : cases) {
    const std::string message = error_of(replaced(c.from, c.to));
    EXPECT_NE(message.find("test.yaml: "), std::string::npos) << c.to << " -> " << message;
    EXPECT_NE(message.find(c.key), std::string::npos) << c.to << " -> " << message;
  }
}

TEST(Airframe, LayoutsThatCannotControlEveryAxisAreRejected) {
  // All spins alike: no yaw torque.
  std::string same_spin = kGood;
  same_spin = std::regex_replace(same_spin, std::regex("spin: ccw"), "spin: cw");
  EXPECT_NE(error_of(same_spin).find("'rotors.layout': cannot produce"), std::string::npos);
  // All rotors on the x axis: no roll torque.
  const std::string on_a_line = kGood.substr(0, kGood.find("  layout:\n")) + R"(  layout:
    - {position: [ 0.2, 0.0, 0.0], spin: cw}
    - {position: [ 0.1, 0.0, 0.0], spin: ccw}
    - {position: [-0.1, 0.0, 0.0], spin: cw}
    - {position: [-0.2, 0.0, 0.0], spin: ccw}
)";
  EXPECT_NE(error_of(on_a_line).find("rank 3 < 4"), std::string::npos) << error_of(on_a_line);
  const std::string no_rotors = kGood.substr(0, kGood.find("  layout:")) + "  layout: []\n";
  EXPECT_NE(error_of(no_rotors).find("'rotors.layout': is empty"), std::string::npos) << error_of(no_rotors);
}

TEST(Airframe, UnreadableFilesAreReported) {
  try {
    qs::load_airframe("no/such/airframe.yaml");
    FAIL() << "expected an AirframeError";
  } catch (const qs::AirframeError& e) {
    EXPECT_NE(std::string(e.what()).find("no/such/airframe.yaml: cannot open"), std::string::npos);
  }
  EXPECT_NE(error_of("mass: [1, 2").find("test.yaml: not valid YAML"), std::string::npos);
  EXPECT_NE(error_of("- 1\n- 2\n").find("test.yaml: expected a YAML mapping"), std::string::npos);
}

TEST(Airframe, MisspeltKeysAreRefusedWithTheKeyMeant) {
  // Each of these once loaded, silently without the physics it meant.
  const BadCase cases[] = {
      {"gravity: 9.81", "gravity: 9.81\ndrag: {lineer: [0.1, 0.1, 0.1]}",
       "test.yaml: key 'drag.lineer': unknown key; did you mean 'linear'?"},
      {"gravity: 9.81", "gravity: 9.81\nground: {enabeld: false}",
       "test.yaml: key 'ground.enabeld': unknown key; did you mean 'enabled'?"},
      {"time_constant: 0.02", "time_constant: 0.02\n  intertia: 1.0e-6",
       "test.yaml: key 'rotors.intertia': unknown key; did you mean 'inertia'?"},
      {"gravity: 9.81", "gravity: 9.81\ndarg: {linear: [0.1, 0.1, 0.1]}",
       "test.yaml: key 'darg': unknown key; did you mean 'drag'?"},
      {"{position: [-0.1,  0.1, 0.0], spin: cw}", "{position: [-0.1,  0.1, 0.0], spinn: cw}",
       "test.yaml: key 'rotors.layout[2].spinn': unknown key; did you mean 'spin'?"},
      {"gravity: 9.81", "gravity: 9.81\ndrag: {linear: [0.1, 0.1, 0.1], quadratic: [0, 0, 0], lienar: [1, 1, 1]}",
       "test.yaml: key 'drag.lienar': unknown key; did you mean 'linear'?"},
  };
  for (const BadCase& c : cases) {
    const std::string message = error_of(replaced(c.from, c.to));
    EXPECT_NE(message.find(c.key), std::string::npos) << c.to << " -> " << message;
  }
  // Nothing near: no guess, the keys that would do.
  const std::string far = error_of(kGood + "colour: red\n");
  EXPECT_NE(far.find("test.yaml: key 'colour': unknown key (known here: mass, inertia, gravity, drag, ground, rotors, sensors, battery, aerodynamics"),
            std::string::npos)
      << far;
  EXPECT_EQ(far.find("did you mean"), std::string::npos) << far;
}

TEST(Airframe, KeysGivenTwiceAreRefused) {
  const BadCase cases[] = {
      {"mass: 1.0", "mass: 1.0\nmass: 2.0", "test.yaml: key 'mass': given twice (lines 2 and 3)"},
      {"max_speed: 1000.0", "max_speed: 1000.0\n  max_speed: 900.0", "test.yaml: key 'rotors.max_speed': given twice"},
      {"{position: [ 0.1,  0.1, 0.0], spin: ccw}", "{position: [ 0.1,  0.1, 0.0], spin: ccw, spin: cw}",
       "test.yaml: key 'rotors.layout[1].spin': given twice"},
      {"gravity: 9.81", "gravity: 9.81\nground: {height: 0.0, enabled: true, height: 1.0}",
       "test.yaml: key 'ground.height': given twice"},
  };
  for (const BadCase& c : cases) {
    const std::string message = error_of(replaced(c.from, c.to));
    EXPECT_NE(message.find(c.key), std::string::npos) << c.to << " -> " << message;
  }
}

TEST(Airframe, TestAirframeFilesLoad) {
  const qs::Airframe a = qs::load_airframe(std::string(QS_AIRFRAME_DIR) + "/../../test/config/drag_airframe.yaml");
  EXPECT_EQ(a.drag_linear, Eigen::Vector3d(0.3, 0.3, 0.3));
}
