#include "quadrotor_sim/core/runtime/battery.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

#include "quadrotor_sim/core/dynamics/airframe.hpp"
#include "quadrotor_sim/core/config/yaml_reader.hpp"

namespace quadrotor_sim {

std::vector<OcvPoint> default_lipo_ocv() {
  // Chen and Rincon-Mora 2006: V_oc(soc) = -1.031 e^(-35 soc) + 3.685
  // + 0.2156 soc - 0.1178 soc^2 + 0.3201 soc^3, to 0.1 mV.
  return {{0.0, 2.654},  {0.02, 3.1773}, {0.05, 3.5164}, {0.1, 3.6746}, {0.15, 3.7104},
          {0.2, 3.725},  {0.3, 3.7477},  {0.4, 3.7729},  {0.5, 3.8034}, {0.6, 3.8411},
          {0.7, 3.888},  {0.8, 3.946},   {0.9, 4.017},   {1.0, 4.1029}};
}

BatteryConfig parse_battery(const YAML::Node& section, const std::string& source) {
  const YamlReader<AirframeError> in(source);
  in.check_keys(section, "battery",
                {"enabled", "cells", "capacity_ah", "internal_resistance", "ocv", "cutoff_voltage", "efficiency",
                 "initial_state_of_charge", "rate"});
  BatteryConfig b;
  if (const YAML::Node en = section["enabled"]) b.enabled = in.boolean(en, "battery.enabled");
  if (const YAML::Node n = section["cells"]) {
    const double cells = in.number(n, "battery.cells");
    if (cells != std::floor(cells) || cells < 1.0 || cells > 100.0) {
      in.fail("battery.cells", "must be a whole number from 1 to 100, got " + format_number(cells));
    }
    b.cells = static_cast<int>(cells);
  }
  const auto read = [&](const char* name, double& value) {
    if (const YAML::Node node = section[name]) value = in.number(node, std::string("battery.") + name);
  };
  read("capacity_ah", b.capacity_ah);
  read("internal_resistance", b.internal_resistance);
  read("cutoff_voltage", b.cutoff_voltage);
  read("efficiency", b.efficiency);
  read("initial_state_of_charge", b.initial_state_of_charge);
  read("rate", b.rate);
  if (const YAML::Node ocv = section["ocv"]) {
    if (!ocv.IsSequence()) in.fail("battery.ocv", "expected a list of [state_of_charge, volts_per_cell]");
    b.ocv.clear();
    for (std::size_t i = 0; i < ocv.size(); ++i) {
      const std::string key = "battery.ocv[" + std::to_string(i) + "]";
      const std::vector<double> point = in.numbers(ocv[i], key);
      if (point.size() != 2) {
        in.fail(key, "expected [state_of_charge, volts_per_cell], got " + std::to_string(point.size()) + " numbers");
      }
      b.ocv.push_back({point[0], point[1]});
    }
  }
  validate_battery(b, source);
  return b;
}

void validate_battery(const BatteryConfig& b, const std::string& source) {
  const YamlReader<AirframeError> in(source);
  if (b.cells < 1) in.fail("battery.cells", "must be >= 1, got " + std::to_string(b.cells));
  in.positive(b.capacity_ah, "battery.capacity_ah");
  in.non_negative(b.internal_resistance, "battery.internal_resistance");
  in.positive(b.efficiency, "battery.efficiency");
  if (b.efficiency > 1.0) in.fail("battery.efficiency", "must be <= 1, got " + format_number(b.efficiency));
  const double soc0 = b.initial_state_of_charge;
  if (!(std::isfinite(soc0) && soc0 >= 0.0 && soc0 <= 1.0)) {
    in.fail("battery.initial_state_of_charge", "must be in [0, 1], got " + format_number(soc0));
  }
  in.non_negative(b.rate, "battery.rate");
  const std::vector<OcvPoint>& ocv = b.ocv;
  if (ocv.size() < 2) in.fail("battery.ocv", "needs at least 2 points, from state_of_charge 0 to 1");
  for (std::size_t i = 0; i < ocv.size(); ++i) {
    const std::string key = "battery.ocv[" + std::to_string(i) + "]";
    const double soc = ocv[i].state_of_charge, V = ocv[i].volts_per_cell;
    if (!(std::isfinite(soc) && soc >= 0.0 && soc <= 1.0)) {
      in.fail(key, "state_of_charge must be in [0, 1], got " + format_number(soc));
    }
    in.positive(V, key);
    if (i > 0 && !(soc > ocv[i - 1].state_of_charge)) {
      in.fail(key, "state_of_charge must increase along the curve, got " + format_number(soc) + " after " +
                       format_number(ocv[i - 1].state_of_charge));
    }
    if (i > 0 && V < ocv[i - 1].volts_per_cell) {
      in.fail(key, "the voltage must not fall as the state of charge rises, got " + format_number(V) + " V after " +
                       format_number(ocv[i - 1].volts_per_cell) + " V");
    }
  }
  if (ocv.front().state_of_charge != 0.0) in.fail("battery.ocv[0]", "must start at state_of_charge 0");
  if (ocv.back().state_of_charge != 1.0) {
    in.fail("battery.ocv[" + std::to_string(ocv.size() - 1) + "]", "must end at state_of_charge 1");
  }
  in.positive(b.cutoff_voltage, "battery.cutoff_voltage");
  if (b.cutoff_voltage >= ocv.back().volts_per_cell) {
    in.fail("battery.cutoff_voltage", "must be below the full cell's " + format_number(ocv.back().volts_per_cell) +
                                          " V (volts per cell, as the ocv curve), got " +
                                          format_number(b.cutoff_voltage));
  }
}

PackLoad solve_load(double V_oc, double R, double P) {
  PackLoad out;
  out.voltage = V_oc;
  if (!(P > 0.0)) return out;  // no load; no regeneration into the pack
  // P = V I = (V_oc - I R) I, so R I^2 - V_oc I + P = 0; the smaller root,
  // I = (V_oc - sqrt(V_oc^2 - 4 R P)) / (2 R), written 2 P / (V_oc + sqrt(..))
  // (exact at R = 0: I = P / V_oc). No real root: P exceeds the most the
  // pack can give, V_oc^2 / (4 R) at I = V_oc / (2 R) (maximum power
  // transfer), which it then gives.
  const double discriminant = V_oc * V_oc - 4.0 * R * P;
  if (discriminant < 0.0) {
    out.deliverable = false;
    out.current = V_oc / (2.0 * R);
  } else {
    out.current = 2.0 * P / (V_oc + std::sqrt(discriminant));
  }
  out.voltage = V_oc - out.current * R;
  return out;
}

Battery::Battery(BatteryConfig config) : config_(std::move(config)) { reset(); }

double Battery::open_circuit_voltage(double soc) const {
  const std::vector<OcvPoint>& c = config_.ocv;
  soc = std::clamp(soc, 0.0, 1.0);
  std::size_t i = 1;
  while (i + 1 < c.size() && c[i].state_of_charge < soc) ++i;
  const double s = (soc - c[i - 1].state_of_charge) / (c[i].state_of_charge - c[i - 1].state_of_charge);
  return config_.cells * (c[i - 1].volts_per_cell + s * (c[i].volts_per_cell - c[i - 1].volts_per_cell));
}

void Battery::reset() {
  soc_ = config_.initial_state_of_charge;
  reading_ = BatteryReading();
  load(0.0);
}

void Battery::load(double P_mech) {
  const bool cut_off = reading_.cut_off;
  const double V_oc = open_circuit_voltage(soc_);
  // P_elec = P_mech / eta: the motors and ESCs lose the rest as heat. Once
  // cut off, the ESCs draw nothing and the rotors coast down.
  const double P_elec = cut_off ? 0.0 : P_mech / config_.efficiency;
  const PackLoad pack = solve_load(V_oc, resistance(), P_elec);
  BatteryReading& r = reading_;
  r.open_circuit_voltage = V_oc;
  r.voltage = pack.voltage;
  r.current = pack.current;
  r.power = pack.voltage * pack.current;
  r.overloaded = !pack.deliverable;
  r.capacity = config_.capacity_ah;
  r.charge = soc_ * config_.capacity_ah;
  r.state_of_charge = soc_;
  // The ESCs' output voltage, and with it the speed a motor reaches, is at
  // most the supply's: max_speed_eff = max_speed V / V_full.
  r.speed_fraction = std::clamp(pack.voltage / full_voltage(), 0.0, 1.0);
  // Discharging while it delivers more than a battery monitor resolves
  // (1 mA): the motor lag leaves stopped rotors a vanishing speed.
  r.status = r.current > 1e-3 ? PowerSupplyStatus::kDischarging
             : soc_ >= 1.0 && !cut_off ? PowerSupplyStatus::kFull
                                       : PowerSupplyStatus::kNotCharging;
}

void Battery::draw(double P_mech, double dt) {
  load(P_mech);
  // d soc / dt = -I / C (C in A s), the current held over the step.
  soc_ = std::max(0.0, soc_ - reading_.current * dt / (3600.0 * config_.capacity_ah));
  reading_.charge = soc_ * config_.capacity_ah;
  reading_.state_of_charge = soc_;
  if (!reading_.cut_off && (reading_.voltage < cutoff_voltage() || soc_ <= 0.0)) reading_.cut_off = true;
}

double Battery::speed_limit(double max_speed) const {
  return reading_.cut_off ? 0.0 : max_speed * reading_.speed_fraction;
}

}  // namespace quadrotor_sim
