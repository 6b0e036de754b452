// SimulatorStatus carries the vehicle's counters as QS_VEHICLE_STATUS_COUNTERS
// lists them: the same fields, in the same order, with the same meanings, so
// the node's one-line fill cannot miss or misplace one.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "quadrotor_sim/SimulatorStatus.h"
#include "quadrotor_sim/core/runtime/vehicle.hpp"
#include "test_util.hpp"

namespace {

using Rows = std::vector<std::pair<std::string, std::string>>;

/// The uint64 fields of the message definition, with their comments.
Rows message_counters() {
  Rows rows;
  std::istringstream text(ros::message_traits::Definition<quadrotor_sim::SimulatorStatus>::value());
  std::string line;
  while (std::getline(text, line)) {
    if (line.rfind("uint64 ", 0) != 0) continue;
    const std::size_t hash = line.find('#');
    std::string name = line.substr(7, hash == std::string::npos ? std::string::npos : hash - 7);
    name.erase(name.find_last_not_of(' ') + 1);
    std::string meaning = hash == std::string::npos ? "" : line.substr(hash + 1);
    meaning.erase(0, meaning.find_first_not_of(' '));
    rows.emplace_back(name, meaning);
  }
  return rows;
}

}  // namespace

TEST(StatusCounters, TheMessageCarriesTheTableInItsOrder) {
  Rows table;
#define QS_ROW(field, value, meaning) table.emplace_back(#field, meaning);
  QS_VEHICLE_STATUS_COUNTERS(QS_ROW)
#undef QS_ROW
  const Rows message = message_counters();
  ASSERT_EQ(message.size(), 9u);
  EXPECT_EQ(message, table);
}

TEST(StatusCounters, EachRowReadsItsPartsCounter) {
  const quadrotor_sim::Airframe airframe = quadrotor_sim::test::shipped("hummingbird_x");
  quadrotor_sim::Vehicle v(airframe, {});
  v.command(std::vector<double>{1.0});                           // wrong length: rejected
  v.command(quadrotor_sim::RotorVector::Constant(airframe.rotor_count(), 1e9));  // clamped
  v.set_wind(Eigen::Vector3d(NAN, 0, 0));                        // refused
  v.apply_wrench(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), -1.0);  // refused
  for (int k = 0; k < 3; ++k) v.step(k, 0.001);
  quadrotor_sim::SimulatorStatus status;
  const quadrotor_sim::VehicleCounters c = v.counters();
#define QS_STATUS_FIELD(field, value, meaning) status.field = value;
  QS_VEHICLE_STATUS_COUNTERS(QS_STATUS_FIELD)
#undef QS_STATUS_FIELD
  EXPECT_EQ(status.steps, 3u);
  EXPECT_EQ(status.commands_rejected, 1u);
  EXPECT_EQ(status.commands_received, 1u);
  EXPECT_EQ(status.commands_clamped, 1u);
  EXPECT_EQ(status.inputs_rejected, 2u);
  EXPECT_EQ(status.command_timeouts, 0u);
}
