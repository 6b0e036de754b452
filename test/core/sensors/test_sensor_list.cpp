// The list of the sensors (sensor_list.hpp) and what is made of it agree:
// each sensor has its key, its place, its member of the `sensors:` section
// (which takes exactly the listed keys), and a row that Python's
// world.sensor() and the offline runner's --sensors CSVs both write, with
// the names users see.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <new>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "quadrotor_sim/core/config/yaml_reader.hpp"
#include "quadrotor_sim/core/runtime/world.hpp"
#include "quadrotor_sim/core/sensors/sensor_suite.hpp"
#include "test_util.hpp"

namespace qs = quadrotor_sim;

namespace {

std::string joined(const std::vector<const char*>& names) {
  std::string out;
  for (const char* n : names) out += (out.empty() ? "" : ",") + std::string(n);
  return out;
}

std::string hummingbird_with(const std::string& sensors) {
  return qs::read_text_file<qs::AirframeError>(std::string(QS_AIRFRAME_DIR) + "/hummingbird_x.yaml", "airframe file") +
         "sensors:\n" + sensors;
}

// The default airframe with every sensor of the list on.
std::string every_sensor_on() {
  std::string sensors;
  for (int i = 0; i < qs::kSensorCount; ++i) {
    sensors += std::string("  ") + qs::sensor_key(static_cast<qs::Sensor>(i)) + ": {enabled: true}\n";
  }
  return hummingbird_with(sensors);
}

// The sensors as users know them, first in the list in this order (their
// noise streams 1 to 6): key, world.sensor's name, SENSOR_COLUMNS, the CSV's header.
struct Known {
  const char* key;
  const char* row;
  const char* columns;
  const char* csv;
};
const Known kKnown[] = {
    {"imu", "imu", "t,ax,ay,az,gx,gy,gz", "t,ax,ay,az,wx,wy,wz"},
    {"gps", "gps", "t,latitude,longitude,altitude,ve,vn,vu", "t,latitude,longitude,altitude,ve,vn,vu"},
    {"magnetometer", "magnetometer", "t,bx,by,bz", "t,bx,by,bz"},
    {"barometer", "barometer", "t,pressure,temperature", "t,pressure,temperature"},
    {"rangefinder", "rangefinder", "t,range", "t,range"},
    {"noisy_odometry", "odometry", "t,x,y,z,qw,qx,qy,qz,u,v,w,p,q,r", "t,x,y,z,qw,qx,qy,qz,u,v,w,p,q,r"},
};

}  // namespace

TEST(SensorList, EachSensorHasItsKeyItsPlaceAndARowWithTheTimeFirst) {
  const std::vector<qs::SensorRow>& rows = qs::sensor_rows();
  // Every sensor has a row but those whose readings have no fixed size
  // (the depth camera's image, the lidar's points, the laser's scan),
  // which come after the others.
  int rowless = 0;
  qs::for_each_sensor([&](auto tag) { rowless += decltype(tag)::Traits::kColumns.empty() ? 1 : 0; });
  ASSERT_EQ(rowless, 3);
  ASSERT_EQ(static_cast<int>(rows.size()), qs::kSensorCount - rowless);
  EXPECT_GE(static_cast<int>(qs::Sensor::kDepthCamera), static_cast<int>(rows.size()));
  ASSERT_GE(qs::kSensorCount, 7);
  std::set<std::string> keys, names;
  for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
    const qs::Sensor s = static_cast<qs::Sensor>(i);
    const qs::SensorRow& row = rows[i];
    EXPECT_EQ(row.sensor, s) << i;
    EXPECT_TRUE(keys.insert(qs::sensor_key(s)).second) << qs::sensor_key(s);
    EXPECT_TRUE(names.insert(row.name).second) << row.name;
    ASSERT_GE(row.columns.size(), 2u) << row.name;
    EXPECT_EQ(std::string(row.columns[0]), "t") << row.name;
    EXPECT_EQ(row.csv_columns.size(), row.columns.size()) << row.name;
    EXPECT_EQ(std::string(row.csv_columns[0]), "t") << row.name;
    EXPECT_NE(row.write, nullptr);
  }
  // The first sensors keep their names, columns and headers, and their places.
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(std::string(qs::sensor_key(static_cast<qs::Sensor>(i))), kKnown[i].key);
    EXPECT_EQ(std::string(rows[i].name), kKnown[i].row) << kKnown[i].key;
    EXPECT_EQ(joined(rows[i].columns), kKnown[i].columns) << kKnown[i].key;
    EXPECT_EQ(joined(rows[i].csv_columns), kKnown[i].csv) << kKnown[i].key;
  }
  EXPECT_EQ(qs::Sensor::kImu, static_cast<qs::Sensor>(0));
  EXPECT_EQ(qs::Sensor::kNoisyOdometry, static_cast<qs::Sensor>(5));
}

// Every listed key is read into its own sensor's configuration (the rate
// given under each lands in that sensor alone), and an unknown key's
// message lists exactly the seed and the listed keys, in the list's order.
TEST(SensorList, TheSensorsSectionTakesExactlyTheListedKeys) {
  std::string known = "seed";
  for (int i = 0; i < qs::kSensorCount; ++i) {
    const qs::Sensor s = static_cast<qs::Sensor>(i);
    known += std::string(", ") + qs::sensor_key(s);
    const qs::Airframe a = qs::parse_airframe(
        hummingbird_with(std::string("  ") + qs::sensor_key(s) + ": {enabled: true, rate: 7.5}\n"), "test.yaml");
    for (int j = 0; j < qs::kSensorCount; ++j) {
      const qs::SensorCommon& c = qs::sensor_common(a.sensors, static_cast<qs::Sensor>(j));
      EXPECT_EQ(c.rate == 7.5, i == j) << qs::sensor_key(s) << " in " << qs::sensor_key(static_cast<qs::Sensor>(j));
      if (i == j) {
        EXPECT_TRUE(c.enabled);
      }
    }
  }
  try {
    qs::parse_airframe(hummingbird_with("  zzzzzzzzzzzz: {}\n"), "test.yaml");
    FAIL() << "no error";
  } catch (const qs::AirframeError& e) {
    EXPECT_EQ(std::string(e.what()), "test.yaml: key 'sensors.zzzzzzzzzzzz': unknown key (known here: " + known + ")");
  }
}

// With every sensor on, each row written from a World's vehicle fills all
// its columns, t first: the step of the sensor's latest reading times dt.
TEST(SensorList, EveryRowFillsEachOfItsColumns) {
  qs::WorldOptions o;
  o.dt = 0.002;
  qs::World w(o);
  qs::VehicleOptions vo;
  vo.initial_position = Eigen::Vector3d(0.0, 0.0, 1.0);
  vo.start_at_hover = true;
  qs::Vehicle& v = w.add_vehicle(qs::parse_airframe(every_sensor_on(), "every_sensor.yaml"), vo);
  for (int k = 0; k < 500; ++k) w.step();
  for (const qs::SensorRow& row : qs::sensor_rows()) {
    ASSERT_TRUE(v.sensors().schedule().on(row.sensor)) << row.name;
    const double unset = -1234.5;
    std::vector<double> values(row.columns.size() + 1, unset);
    row.write(v.sensors(), w.dt(), values.data());
    EXPECT_GT(values[0], 0.5) << row.name;  // a reading in the last half second of 1 s
    EXPECT_LE(values[0], 1.0) << row.name;
    for (std::size_t i = 1; i < row.columns.size(); ++i) EXPECT_NE(values[i], unset) << row.name << " " << i;
    EXPECT_EQ(values.back(), unset) << row.name << ": wrote past its columns";
  }
  EXPECT_EQ(qs::sensor_rows()[0].name, std::string("imu"));
  qs::SensorRow imu = qs::sensor_rows()[0];
  std::vector<double> values(imu.columns.size());
  imu.write(v.sensors(), w.dt(), values.data());
  EXPECT_EQ(values[0], static_cast<double>(v.sensors().imu().step) * w.dt());
  EXPECT_EQ(values[3], v.sensors().imu().reading.linear_acceleration.z());
  EXPECT_EQ(values[4], v.sensors().imu().reading.angular_velocity.x());
}

// Before its first reading a sensor's row holds a default-made reading:
// zeros, and the odometry's identity attitude (qw = 1), never what the
// memory held (each reading is made here on memory filled with 0xab).
TEST(SensorList, BeforeTheFirstReadingEveryRowIsZero) {
  qs::for_each_sensor([](auto tag) {
    using S = typename decltype(tag)::Traits;
    using Reading = typename S::Reading;
    if constexpr (S::kColumns.size() == 0) return;  // no row
    alignas(Reading) unsigned char memory[sizeof(Reading)];
    std::memset(memory, 0xab, sizeof memory);
    const Reading* r = new (memory) Reading;
    std::vector<double> values(S::kColumns.size(), -1.0);
    S::write(*r, values.data() + 1);
    for (std::size_t i = 1; i < values.size(); ++i) {
      EXPECT_EQ(values[i], std::string(S::kColumns[i]) == "qw" ? 1.0 : 0.0) << S::kRow << " " << S::kColumns[i];
    }
    r->~Reading();
  });
  // And a suite's rows before it samples: t = 0, the same values.
  const qs::SensorsConfig c = qs::parse_airframe(every_sensor_on(), "every_sensor.yaml").sensors;
  const qs::SensorSuite suite(c, qs::schedule_sensors(c, 0.001, "test"), 0.0, true);
  for (const qs::SensorRow& row : qs::sensor_rows()) {
    std::vector<double> values(row.columns.size());
    row.write(suite, 0.001, values.data());
    for (std::size_t i = 0; i < values.size(); ++i) {
      EXPECT_EQ(values[i], std::string(row.columns[i]) == "qw" ? 1.0 : 0.0) << row.name << " " << row.columns[i];
    }
  }
}

// The offline runner writes PREFIX.<key>.csv for each sensor that is on,
// headed by its row's CSV columns, each line as many numbers.
TEST(SensorList, TheOfflineRunnersCsvsAreTheRows) {
  const std::string prefix = qs::test::scratch("sensor_list");
  const std::string airframe = prefix + "_airframe.yaml";
  std::ofstream(airframe) << every_sensor_on();
  const qs::test::ProgramResult r = qs::test::run_program(
      QS_OFFLINE_RUNNER,
      "--airframe " + airframe + " --duration 0.5 --initial-position 0,0,1 --rotor-speeds 440,440,440,440 --sensors " +
          prefix + " --output " + prefix + ".csv",
      qs::test::scratch("sensor_list_stderr.txt"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const qs::SensorRow& row : qs::sensor_rows()) {
    const std::string path = prefix + "." + qs::sensor_key(row.sensor) + ".csv";
    std::ifstream file(path);
    ASSERT_TRUE(file) << path;
    std::string line;
    std::getline(file, line);
    EXPECT_EQ(line, joined(row.csv_columns)) << path;
    int lines = 0;
    while (std::getline(file, line)) {
      ++lines;
      std::stringstream fields(line);
      std::string field;
      std::size_t n = 0;
      while (std::getline(fields, field, ',')) ++n;
      ASSERT_EQ(n, row.csv_columns.size()) << path << ": " << line;
    }
    EXPECT_GT(lines, 0) << path;
    std::remove(path.c_str());
  }
  std::remove((prefix + ".csv").c_str());
  std::remove(airframe.c_str());
}
