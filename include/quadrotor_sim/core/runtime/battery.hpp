// The flight battery (no ROS): a pack of cells in series with an
// open-circuit voltage that follows the state of charge, an internal
// resistance, and the current the rotors draw from it. Its voltage under
// load limits the rotors' speed, as an ESC's output does. The `battery:`
// section of an airframe file configures it (docs/airframe_keys.md).
#pragma once

#include <string>
#include <vector>

namespace YAML {
class Node;
}

namespace quadrotor_sim {

/// One point of an open-circuit voltage curve.
struct OcvPoint {
  double state_of_charge = 0.0;  ///< soc in [0, 1]
  double volts_per_cell = 0.0;   ///< V
};

/// The open-circuit voltage of one lithium-polymer cell against its state of
/// charge: the fit V_oc(soc) = -1.031 e^(-35 soc) + 3.685 + 0.2156 soc
/// - 0.1178 soc^2 + 0.3201 soc^3 of M. Chen and G. A. Rincon-Mora, "Accurate
/// electrical battery model capable of predicting runtime and I-V
/// performance", IEEE Trans. Energy Conversion 21(2), 2006, sampled at 14
/// states of charge (2.654 V empty, 4.103 V full).
std::vector<OcvPoint> default_lipo_ocv();

/// The `battery:` section. Voltages and the resistance are per cell; the
/// pack is `cells` of them in series.
struct BatteryConfig {
  bool enabled = false;
  int cells = 3;
  double capacity_ah = 2.2;             ///< C, Ah
  double internal_resistance = 0.01;    ///< R per cell, ohm
  std::vector<OcvPoint> ocv = default_lipo_ocv();
  double cutoff_voltage = 3.3;          ///< V per cell under load: the ESC's low-voltage cut-off
  double efficiency = 0.7;              ///< eta: rotor shaft power over the pack's electrical power
  double initial_state_of_charge = 1.0;
  double rate = 10.0;                   ///< Hz of battery_state messages (0: none)
};

/// Reads the `battery:` mapping of the airframe file `source`; every key is
/// optional. Throws AirframeError naming the key (an unknown key with the
/// nearest valid one).
BatteryConfig parse_battery(const YAML::Node& section, const std::string& source);

/// Checks every value parse_battery checks (for configurations built in code).
void validate_battery(const BatteryConfig& config, const std::string& source);

/// The charging status as sensor_msgs/BatteryState's power_supply_status.
enum class PowerSupplyStatus { kUnknown = 0, kCharging = 1, kDischarging = 2, kNotCharging = 3, kFull = 4 };

/// What the pack gives at one instant.
struct BatteryReading {
  double voltage = 0.0;               ///< V, terminal voltage under the load
  double open_circuit_voltage = 0.0;  ///< V
  double current = 0.0;               ///< A drawn (>= 0; BatteryState's current is its negative)
  double power = 0.0;                 ///< W electrical, delivered
  double charge = 0.0;                ///< Ah left
  double capacity = 0.0;              ///< Ah when full
  double state_of_charge = 0.0;       ///< in [0, 1]: BatteryState's percentage
  double speed_fraction = 1.0;        ///< V / V_full: the rotors' maximum speed scales with it
  bool cut_off = false;               ///< below the cut-off (or empty): the ESCs stopped
  bool overloaded = false;            ///< the pack could not deliver the power asked
  PowerSupplyStatus status = PowerSupplyStatus::kNotCharging;
};

/// The current and terminal voltage of a source of open-circuit voltage V_oc
/// and internal resistance R delivering power P.
struct PackLoad {
  double current = 0.0;  ///< A
  double voltage = 0.0;  ///< V
  bool deliverable = true;  ///< false: P > V_oc^2 / (4 R), given the most it can (I = V_oc / (2 R))
};
PackLoad solve_load(double V_oc, double R, double P);

class Battery {
 public:
  explicit Battery(BatteryConfig config);

  /// Back to the initial state of charge, not cut off, no load.
  void reset();
  /// The load of shaft power P_mech (W) now, without draining the pack.
  void load(double P_mech);
  /// Draws shaft power P_mech (W) for dt s: the load now, then the charge
  /// falls by I dt; latches the cut-off when the voltage under load is below
  /// cells * cutoff_voltage or the pack is empty.
  void draw(double P_mech, double dt);

  /// The rotors' maximum speed at the present voltage: max_speed V / V_full;
  /// 0 once cut off.
  double speed_limit(double max_speed) const;

  /// cells * V_oc(soc) of the curve, linear between its points.
  double open_circuit_voltage(double soc) const;
  /// V_full = cells * V_oc(1).
  double full_voltage() const { return open_circuit_voltage(1.0); }
  double cutoff_voltage() const { return config_.cells * config_.cutoff_voltage; }
  /// The pack's resistance, cells * R.
  double resistance() const { return config_.cells * config_.internal_resistance; }

  const BatteryReading& reading() const { return reading_; }
  double state_of_charge() const { return soc_; }
  const BatteryConfig& config() const { return config_; }

 private:
  BatteryConfig config_;
  double soc_ = 1.0;
  BatteryReading reading_;
};

}  // namespace quadrotor_sim
