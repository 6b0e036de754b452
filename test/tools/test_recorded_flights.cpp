// The core held to flights it recorded: the offline runner flies frozen
// copies of the shipped airframes (test/config/airframes) and of the
// controller file, and its trajectory must equal the one recorded in
// test/config/flights to 1e-9 in position and quaternion. A change that
// moves the physics or the control law by more fails here; one that means
// to re-records them:
//   QS_RECORD_FLIGHTS=1 devel/lib/quadrotor_sim/test_core_recorded_flights
// and says why in its commit.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "test_util.hpp"

namespace {

struct Flight {
  const char* name;  ///< test/config/flights/NAME.csv
  std::string args;  ///< the runner's arguments
};

std::string frozen_airframe(const std::string& name) {
  return std::string(QS_TEST_AIRFRAME_DIR) + "/" + name + ".yaml";
}

std::string closed_loop(const std::string& airframe) {
  const std::string config = std::string(QS_TEST_AIRFRAME_DIR) + "/..";
  return "--airframe " + frozen_airframe(airframe) + " --duration 12 --every 500 --controller " + config +
         "/frozen_controller.yaml --setpoints " + config + "/square_setpoints.csv";
}

std::vector<Flight> flights() {
  const std::string wind = std::string(QS_TEST_AIRFRAME_DIR) + "/../wind_turbulent.yaml";
  return {
      {"hummingbird_x_square", closed_loop("hummingbird_x")},
      {"hummingbird_plus_square", closed_loop("hummingbird_plus")},
      {"hummingbird_x_aero_square", closed_loop("hummingbird_x_aero")},
      {"hummingbird_x_battery_square", closed_loop("hummingbird_x_battery")},
      {"hummingbird_x_drag_free_square", closed_loop("hummingbird_x_drag_free")},
      {"hummingbird_x_square_turbulence", closed_loop("hummingbird_x") + " --wind " + wind},
      {"seed001_euler", "--airframe " + frozen_airframe("seed001") +
                            " --duration 5 --every 500 --attitude-only --attitude-model euler"
                            " --initial-rpy 0.1,0.7853981633974483,0 --rotor-speeds-squared 110,120,90,80"},
      {"seed001_quaternion", "--airframe " + frozen_airframe("seed001") +
                                 " --duration 5 --every 500 --attitude-only"
                                 " --initial-rpy 0.1,0.7853981633974483,0 --rotor-speeds-squared 110,120,90,80"},
      {"seed003_climb", "--airframe " + frozen_airframe("seed003") + " --duration 3 --every 500 --no-ground"
                                                                     " --rotor-speeds 500,520,500,480"},
  };
}

std::vector<std::vector<double>> rows_of(const std::string& csv) {
  std::vector<std::vector<double>> rows;
  std::stringstream in(csv);
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

std::string recorded_path(const Flight& f) { return std::string(QS_TEST_AIRFRAME_DIR) + "/../flights/" + f.name + ".csv"; }

}  // namespace

TEST(RecordedFlights, TheRunnerFliesEachAsRecordedToANanometre) {
  const bool record = std::getenv("QS_RECORD_FLIGHTS") != nullptr;
  for (const Flight& f : flights()) {
    const quadrotor_sim::test::ProgramResult r = quadrotor_sim::test::run_program(
        QS_OFFLINE_RUNNER, f.args, testing::TempDir() + std::to_string(getpid()) + "_recorded_stderr.txt");
    ASSERT_EQ(r.exit_code, 0) << f.name << ": " << r.err;
    if (record) {
      std::ofstream(recorded_path(f)) << r.out;
      continue;
    }
    std::ifstream file(recorded_path(f));
    ASSERT_TRUE(file) << "no recording " << recorded_path(f);
    std::stringstream text;
    text << file.rdbuf();
    const auto want = rows_of(text.str()), got = rows_of(r.out);
    ASSERT_EQ(got.size(), want.size()) << f.name;
    ASSERT_GE(want.size(), 7u) << f.name;
    for (std::size_t i = 0; i < want.size(); ++i) {
      ASSERT_EQ(got[i][0], want[i][0]) << f.name << " row " << i;  // t
      // x, y, z (columns 1 to 3) and qw, qx, qy, qz (4 to 7).
      for (int c = 1; c <= 7; ++c) {
        EXPECT_NEAR(got[i][c], want[i][c], 1e-9) << f.name << " t = " << want[i][0] << " column " << c;
      }
    }
  }
}
