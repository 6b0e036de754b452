#include "quadrotor_sim/nodes/simulator/battery_publisher.hpp"

#include <cstdint>
#include <limits>

#include "quadrotor_sim/core/runtime/world.hpp"

namespace quadrotor_sim {

using Msg = sensor_msgs::BatteryState;
static_assert(static_cast<int>(PowerSupplyStatus::kDischarging) == Msg::POWER_SUPPLY_STATUS_DISCHARGING &&
                  static_cast<int>(PowerSupplyStatus::kNotCharging) == Msg::POWER_SUPPLY_STATUS_NOT_CHARGING &&
                  static_cast<int>(PowerSupplyStatus::kFull) == Msg::POWER_SUPPLY_STATUS_FULL,
              "the core's status is the message's");

sensor_msgs::BatteryState to_battery_msg(const BatteryReading& r, int cells) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  Msg m;
  m.voltage = static_cast<float>(r.voltage);
  m.temperature = nan;  // not modelled
  m.current = static_cast<float>(-r.current);  // negative when discharging
  m.charge = static_cast<float>(r.charge);
  m.capacity = static_cast<float>(r.capacity);
  m.design_capacity = static_cast<float>(r.capacity);
  m.percentage = static_cast<float>(r.state_of_charge);
  m.power_supply_status = static_cast<std::uint8_t>(r.status);  // the core's enum has the message's values
  m.power_supply_health = r.cut_off ? Msg::POWER_SUPPLY_HEALTH_DEAD : Msg::POWER_SUPPLY_HEALTH_GOOD;
  m.power_supply_technology = Msg::POWER_SUPPLY_TECHNOLOGY_LIPO;
  m.present = true;
  // Equal cells in series share the voltage; their temperatures are unknown.
  m.cell_voltage.assign(cells, static_cast<float>(r.voltage / cells));
  m.cell_temperature.assign(cells, nan);
  return m;
}

void BatteryPublishers::add(ros::NodeHandle nh, const Vehicle& vehicle, double dt, const std::string& frame) {
  const Battery* battery = vehicle.battery();
  if (!battery) return;
  const Cadence cadence(battery->config().rate, dt, "battery.rate", vehicle.airframe().source + ": ");
  if (!cadence.on()) return;  // rate 0: no messages
  entries_.push_back({&vehicle, cadence, frame, ListenedPublisher::advertise<sensor_msgs::BatteryState>(nh, "battery_state", 10)});
}

void BatteryPublishers::publish_due(long steps, const ros::Time& stamp) {
  for (Entry& e : entries_) {
    if (!e.cadence.due(steps)) continue;
    const Battery& battery = *e.vehicle->battery();
    const BatteryReading& r = battery.reading();
    sensor_msgs::BatteryState msg = to_battery_msg(r, battery.config().cells);
    msg.header.stamp = stamp;
    msg.header.frame_id = e.frame;
    e.pub.publish(msg);
    if (r.cut_off && !e.cut_off_told) {
      ROS_WARN("%s: the pack is below its cut-off (%.2f V under load, %.0f %% charge): the ESCs stopped the rotors "
               "until a reset",
               e.pub.topic().c_str(), r.voltage, 100.0 * r.state_of_charge);
    }
    e.cut_off_told = r.cut_off;
  }
}

}  // namespace quadrotor_sim
