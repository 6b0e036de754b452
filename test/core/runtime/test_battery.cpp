// The flight battery: the load's current against the quadratic it solves,
// a hover's drain against the current the rotor speeds imply, the time to
// the cut-off of a constant-power load against t = C V / P, the voltage's
// limit on the rotors' speed as the pack sags, the cut-off, strict keys,
// and a battery turned off changing nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "quadrotor_sim/core/runtime/world.hpp"
#include "test_util.hpp"

namespace qs = quadrotor_sim;
using qs::test::shipped;

namespace {

std::string shipped_text(const std::string& name) {
  std::ifstream f(std::string(QS_AIRFRAME_DIR) + "/" + name + ".yaml");
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

/// hummingbird_x with `battery` appended as its battery section.
qs::Airframe with_battery(const std::string& battery) {
  return qs::parse_airframe(shipped_text("hummingbird_x") + "battery: " + battery + "\n", "test.yaml");
}

qs::WorldOptions quiet() {
  qs::WorldOptions o;
  o.dt = 0.001;
  o.imu_rate = 0.0;
  o.status_rate = 0.0;
  return o;
}

/// In the air at 10 m, the hover speeds held as long as the test runs.
qs::VehicleOptions hovering() {
  qs::VehicleOptions o;
  o.initial_position = Eigen::Vector3d(0.0, 0.0, 10.0);
  o.start_at_hover = true;
  o.command_timeout = 1e9;
  o.simulator.ground = false;
  return o;
}

// What the model implies, computed here from the airframe's figures alone.
/// Omega_h = sqrt(m g / (n k_f)).
double hover_speed(const qs::Airframe& a) {
  return std::sqrt(a.mass * a.gravity / (a.rotor_count() * a.thrust_coefficient));
}
/// P_elec = n k_m Omega^3 / eta.
double electrical_power(const qs::Airframe& a, double Omega) {
  return a.rotor_count() * a.torque_coefficient * Omega * Omega * Omega / a.battery.efficiency;
}
/// cells * V_oc(soc), linear between the curve's points.
double pack_ocv(const qs::BatteryConfig& b, double soc) {
  for (std::size_t i = 1; i < b.ocv.size(); ++i) {
    const qs::OcvPoint &lo = b.ocv[i - 1], &hi = b.ocv[i];
    if (soc <= hi.state_of_charge) {
      return b.cells * (lo.volts_per_cell + (soc - lo.state_of_charge) / (hi.state_of_charge - lo.state_of_charge) *
                                                (hi.volts_per_cell - lo.volts_per_cell));
    }
  }
  return b.cells * b.ocv.back().volts_per_cell;
}
/// The smaller root of R I^2 - V_oc I + P = 0.
double current(double V_oc, double R, double P) {
  return R == 0.0 ? P / V_oc : (V_oc - std::sqrt(V_oc * V_oc - 4.0 * R * P)) / (2.0 * R);
}

std::string error_of(const std::string& battery) {
  try {
    with_battery(battery);
  } catch (const qs::AirframeError& e) {
    return e.what();
  }
  return "(loaded)";
}

}  // namespace

TEST(Battery, LoadIsTheSmallerRootOfPEqualsVI) {
  // R I^2 - 12 I + 100 = 0 at R = 0.1: I = (12 - sqrt(104)) / 0.2.
  const qs::PackLoad l = qs::solve_load(12.0, 0.1, 100.0);
  EXPECT_NEAR(l.current, (12.0 - std::sqrt(104.0)) / 0.2, 1e-12);
  EXPECT_NEAR(l.voltage, 12.0 - 0.1 * l.current, 1e-12);
  EXPECT_NEAR(l.voltage * l.current, 100.0, 1e-9);
  EXPECT_TRUE(l.deliverable);
  // No resistance: I = P / V_oc, no sag.
  EXPECT_DOUBLE_EQ(qs::solve_load(12.0, 0.0, 60.0).current, 5.0);
  EXPECT_DOUBLE_EQ(qs::solve_load(12.0, 0.0, 60.0).voltage, 12.0);
  // More than V_oc^2 / (4 R) = 360 W: no real root; it gives its most, at V_oc / 2.
  const qs::PackLoad over = qs::solve_load(12.0, 0.1, 400.0);
  EXPECT_FALSE(over.deliverable);
  EXPECT_DOUBLE_EQ(over.current, 60.0);
  EXPECT_DOUBLE_EQ(over.voltage, 6.0);
  // No load, or a negative one (no regeneration): the open-circuit voltage.
  EXPECT_EQ(qs::solve_load(12.0, 0.1, -5.0).current, 0.0);
  EXPECT_EQ(qs::solve_load(12.0, 0.1, -5.0).voltage, 12.0);
}

TEST(Battery, DefaultsAreAThreeCellLipoOfTheCitedCurve) {
  const qs::BatteryConfig b;
  EXPECT_FALSE(b.enabled);
  const qs::Battery pack(b);
  // Chen and Rincon-Mora 2006's fit at soc 1 and 0.5, three cells.
  const auto fit = [](double s) {
    return -1.031 * std::exp(-35.0 * s) + 3.685 + 0.2156 * s - 0.1178 * s * s + 0.3201 * s * s * s;
  };
  EXPECT_NEAR(pack.full_voltage(), 3.0 * fit(1.0), 3e-4);
  EXPECT_NEAR(pack.open_circuit_voltage(0.5), 3.0 * fit(0.5), 3e-4);
  // Linear between points: halfway from 0.2 to 0.3.
  EXPECT_NEAR(pack.open_circuit_voltage(0.25), 3.0 * (3.725 + 3.7477) / 2.0, 1e-12);
  EXPECT_NEAR(pack.reading().voltage, pack.full_voltage(), 1e-12);  // no load
  EXPECT_EQ(pack.reading().status, qs::PowerSupplyStatus::kFull);
  // An airframe without the section has it off.
  EXPECT_FALSE(shipped("hummingbird_x").battery.enabled);
}

TEST(Battery, HoverDrainsThePackAtTheCurrentTheModelImplies) {
  const qs::Airframe a = shipped("hummingbird_x_battery");
  ASSERT_TRUE(a.battery.enabled);
  // The shipped file is hummingbird_x with a battery.
  const qs::Airframe x = shipped("hummingbird_x");
  EXPECT_EQ(a.mass, x.mass);
  EXPECT_EQ(a.inertia, x.inertia);
  EXPECT_EQ(a.thrust_coefficient, x.thrust_coefficient);
  EXPECT_EQ(a.torque_coefficient, x.torque_coefficient);
  EXPECT_EQ(a.max_speed, x.max_speed);
  EXPECT_EQ(a.rotor_inertia, x.rotor_inertia);
  ASSERT_EQ(a.rotor_count(), x.rotor_count());
  for (int i = 0; i < a.rotor_count(); ++i) {
    EXPECT_EQ(a.rotors[i].position, x.rotors[i].position);
    EXPECT_EQ(a.rotors[i].spin, x.rotors[i].spin);
  }
  qs::World w(quiet());
  qs::Vehicle& v = w.add_vehicle(a, hovering());
  ASSERT_NE(v.battery(), nullptr);
  const qs::BatteryConfig& b = a.battery;
  const double Omega = hover_speed(a), P = electrical_power(a, Omega), R = b.cells * b.internal_resistance;
  EXPECT_NEAR(P, 67.913, 1e-3);  // 4 k_m Omega^3 = 50.935 W of shaft power over 0.75
  const auto I_at = [&](double soc) { return current(pack_ocv(b, soc), R, P); };

  // Before a step: the load of the hover speeds on a full pack.
  const qs::BatteryReading& r = v.battery()->reading();
  EXPECT_NEAR(r.current, I_at(1.0), 1e-9);
  EXPECT_NEAR(r.voltage, pack_ocv(b, 1.0) - I_at(1.0) * R, 1e-9);
  EXPECT_NEAR(r.current, 5.59, 0.01);  // 67.9 W at 12.31 V less the 0.17 V sag
  EXPECT_EQ(r.status, qs::PowerSupplyStatus::kDischarging);

  // A minute of hover: the charge drawn is the mean current times the time
  // (the current rises 1 % as the pack sags: the trapezoid of its ends).
  const double T = 60.0;
  for (long k = 0; k < std::lround(T / w.dt()); ++k) w.step();
  const double soc_T = v.battery()->state_of_charge();
  const double drawn = b.capacity_ah * (1.0 - soc_T) * 3600.0;  // A s
  EXPECT_NEAR(drawn / T, (I_at(1.0) + I_at(soc_T)) / 2.0, 1e-4 * I_at(1.0));
  EXPECT_NEAR(v.battery()->reading().current, I_at(soc_T), 1e-3);
  EXPECT_GT(I_at(soc_T), I_at(1.0) * 1.002);  // the same power at a lower voltage
  // It still hovers: the rotors are not limited, nothing fell.
  EXPECT_NEAR(v.state().position.z(), 10.0, 1e-6);
  EXPECT_NEAR(v.state().rotor_speeds(0), Omega, 1e-6);
  EXPECT_EQ(v.counters().battery.limited, 0u);
  EXPECT_EQ(v.counters().battery.cutoffs, 0u);
}

TEST(Battery, ConstantPowerAtConstantVoltageReachesTheCutOffAtCVOverP) {
  // A flat curve and no resistance: I = P / V throughout, t = C V / P.
  const qs::Airframe a = with_battery(
      "{enabled: true, cells: 3, capacity_ah: 0.1, internal_resistance: 0.0, ocv: [[0, 3.7], [1, 3.7]], "
      "cutoff_voltage: 3.0, efficiency: 0.75}");
  qs::World w(quiet());
  qs::Vehicle& v = w.add_vehicle(a, hovering());
  const double P = electrical_power(a, hover_speed(a)), V = 3.0 * 3.7;
  const double t_closed = 0.1 * 3600.0 * V / P;
  EXPECT_NEAR(t_closed, 58.84, 0.01);
  while (v.counters().battery.cutoffs == 0 && w.time() < 2.0 * t_closed) w.step();
  ASSERT_EQ(v.counters().battery.cutoffs, 1u);
  EXPECT_NEAR(w.time(), t_closed, 0.01 * t_closed);
  EXPECT_NEAR(w.time(), t_closed, 2e-3);  // in fact within two steps
  std::cout << "flat_pack_time_to_cutoff_s " << w.time() << " closed_form_s " << t_closed << "\n";
  EXPECT_TRUE(v.last_step().battery_cut_off);
  EXPECT_EQ(v.battery()->state_of_charge(), 0.0);
  EXPECT_NEAR(v.state().position.z(), 10.0, 1e-6);  // it hovered until then

  // Cut off: the ESCs stop the motors, whatever is commanded; it falls.
  for (int k = 0; k < 300; ++k) w.step();
  v.command(qs::RotorVector::Constant(4, 600.0));
  for (int k = 0; k < 200; ++k) w.step();
  EXPECT_LT(v.state().rotor_speeds.maxCoeff(), 1e-6);
  EXPECT_LT(v.state().world_velocity().z(), -4.0);  // g t after 0.5 s less the spin-down
  EXPECT_EQ(v.battery()->reading().current, 0.0);
  EXPECT_EQ(v.battery()->reading().status, qs::PowerSupplyStatus::kNotCharging);
  EXPECT_EQ(v.counters().battery.cutoffs, 1u);  // counted once
  // A reset puts a fresh pack in.
  v.reset();
  EXPECT_FALSE(v.battery()->reading().cut_off);
  EXPECT_EQ(v.battery()->state_of_charge(), 1.0);
}

TEST(Battery, SaggingPackNeedsALargerFractionOfTheMaximumSpeedToHover) {
  const qs::Airframe shipped_pack = shipped("hummingbird_x_battery");
  const double Omega_h = hover_speed(shipped_pack), max_speed = shipped_pack.max_speed;
  double last_fraction = 0.0, last_climb = 1e9;
  for (const double soc : {1.0, 0.6, 0.3, 0.15}) {
    qs::Airframe a = shipped_pack;
    a.battery.initial_state_of_charge = soc;
    qs::World w(quiet());
    qs::Vehicle& v = w.add_vehicle(a, hovering());
    // Hover: the fraction of the effective maximum speed it needs.
    const qs::BatteryConfig& b = a.battery;
    const double R = b.cells * b.internal_resistance;
    const double V = pack_ocv(b, soc) - R * current(pack_ocv(b, soc), R, electrical_power(a, Omega_h));
    const double limit = max_speed * V / pack_ocv(b, 1.0);
    EXPECT_NEAR(v.battery()->speed_limit(max_speed), limit, 1e-9) << soc;
    const double fraction = Omega_h / limit;
    EXPECT_GT(fraction, last_fraction) << soc;
    last_fraction = fraction;
    std::cout << "soc " << soc << " hover_fraction_of_effective_max " << fraction << "\n";

    // Full throttle, held: the rotors reach the voltage's limit (which falls
    // as the climb draws more), not max_speed; the thrust, and so the climb,
    // falls with the charge.
    v.command(qs::RotorVector::Constant(4, max_speed));
    for (int k = 0; k < 200; ++k) w.step();  // 16 motor time constants
    const double Omega = v.state().rotor_speeds(0);
    EXPECT_NEAR(Omega, v.battery()->speed_limit(max_speed), 0.05) << soc;
    EXPECT_LT(Omega, 0.98 * max_speed) << soc;
    EXPECT_GT(v.counters().battery.limited, 150u) << soc;
    const double climb = 4.0 * a.thrust_coefficient * Omega * Omega / a.mass - a.gravity;
    EXPECT_LT(climb, last_climb) << soc;
    last_climb = climb;
    std::cout << "soc " << soc << " full_throttle_speed " << Omega << " climb_acceleration " << climb << "\n";
  }
  EXPECT_GT(last_fraction, 0.6);  // from 0.55 on a full pack (0.54 of max_speed with no battery)

  // Nearly empty, the hover still holds, but full throttle sags the pack
  // below its cut-off: the ESCs stop the motors.
  qs::Airframe a = shipped_pack;
  a.battery.initial_state_of_charge = 0.05;
  qs::World w(quiet());
  qs::Vehicle& v = w.add_vehicle(a, hovering());
  for (int k = 0; k < 1000; ++k) w.step();
  EXPECT_EQ(v.counters().battery.cutoffs, 0u);
  EXPECT_GT(v.battery()->reading().voltage, v.battery()->cutoff_voltage());
  v.command(qs::RotorVector::Constant(4, max_speed));
  for (int k = 0; k < 200 && v.counters().battery.cutoffs == 0; ++k) w.step();
  EXPECT_EQ(v.counters().battery.cutoffs, 1u);
  EXPECT_LT(v.battery()->reading().voltage, v.battery()->cutoff_voltage());
  EXPECT_GT(v.battery()->state_of_charge(), 0.04);
}

TEST(Battery, ShippedPackHoversToItsCutOffInAboutTwentyMinutes) {
  qs::World w(quiet());
  qs::Vehicle& v = w.add_vehicle(shipped("hummingbird_x_battery"), hovering());
  while (v.counters().battery.cutoffs == 0 && w.time() < 3600.0) w.step();
  ASSERT_EQ(v.counters().battery.cutoffs, 1u);
  const double minutes = w.time() / 60.0;
  std::cout << "hummingbird_x_battery_hover_minutes " << minutes << " soc_at_cutoff "
            << v.battery()->state_of_charge() << "\n";
  EXPECT_GT(minutes, 17.0);
  EXPECT_LT(minutes, 23.0);
  // Cut off under load at 3.3 V a cell, with charge left: the curve's knee.
  EXPECT_LT(v.battery()->reading().voltage, 9.9);
  EXPECT_GT(v.battery()->state_of_charge(), 0.0);
  EXPECT_LT(v.battery()->state_of_charge(), 0.1);
  EXPECT_EQ(v.counters().battery.overloads, 0u);
}

TEST(Battery, OffFliesBitwiseAsAnAirframeWithoutTheSection) {
  const qs::Airframe plain = shipped("hummingbird_x");
  const qs::Airframe off = with_battery("{enabled: false, cells: 6, capacity_ah: 0.01, internal_resistance: 1.0}");
  qs::World w(quiet());
  qs::VehicleOptions o;
  o.command_timeout = 0.2;
  qs::Vehicle& a = w.add_vehicle(plain, o);
  qs::Vehicle& b = w.add_vehicle(off, o);
  EXPECT_EQ(b.battery(), nullptr);
  // Take-off, uneven rotors, commands beyond the range, a timeout.
  for (long k = 0; k < 3000; ++k) {
    if (k < 2000 && k % 20 == 0) {
      const double s = 480.0 + 400.0 * std::sin(0.01 * static_cast<double>(k));
      const std::vector<double> cmd = {s, s + 3.0, s - 2.0, s + 1.0};
      a.command(cmd);
      b.command(cmd);
    }
    w.step();
    const qs::State &x = a.state(), &y = b.state();
    ASSERT_TRUE(x.position == y.position && x.velocity == y.velocity && x.attitude.coeffs() == y.attitude.coeffs() &&
                x.body_rates == y.body_rates && x.rotor_speeds == y.rotor_speeds)
        << "step " << k;
  }
  EXPECT_GT(a.state().position.z(), 0.5);  // it flew
  EXPECT_GT(a.counters().commands.clamped, 0u);
  EXPECT_EQ(a.counters().commands.timeouts, 1u);
}

TEST(Battery, BadKeysAreErrorsNamingTheKey) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{capacity_ah: -1}", "key 'battery.capacity_ah': must be > 0"},
      {"{capacity_ah: big}", "key 'battery.capacity_ah': expected a number"},
      {"{capcity_ah: 2}", "key 'battery.capcity_ah': unknown key; did you mean 'capacity_ah'?"},
      {"{cutoff: 3}", "key 'battery.cutoff': unknown key"},
      {"{cells: 2.5}", "key 'battery.cells': must be a whole number"},
      {"{cells: 0}", "key 'battery.cells': must be a whole number"},
      {"{enabled: maybe}", "key 'battery.enabled': expected true or false"},
      {"{internal_resistance: -0.01}", "key 'battery.internal_resistance': must be >= 0"},
      {"{efficiency: 1.2}", "key 'battery.efficiency': must be <= 1"},
      {"{efficiency: 0}", "key 'battery.efficiency': must be > 0"},
      {"{initial_state_of_charge: 1.1}", "key 'battery.initial_state_of_charge': must be in [0, 1]"},
      {"{rate: -1}", "key 'battery.rate': must be >= 0"},
      {"{rate: .nan}", "key 'battery.rate': must be finite"},
      {"{cutoff_voltage: 9.9}", "key 'battery.cutoff_voltage': must be below the full cell's 4.1029 V"},
      {"{ocv: [[0, 3.0], [0.5, 2.9], [1, 4.2]]}", "key 'battery.ocv[1]': the voltage must not fall"},
      {"{ocv: [[0, 3.0], [0.5, 3.5], [0.5, 3.6], [1, 4.2]]}", "key 'battery.ocv[2]': state_of_charge must increase"},
      {"{ocv: [[0, 3.0], [1.5, 4.2]]}", "key 'battery.ocv[1]': state_of_charge must be in [0, 1]"},
      {"{ocv: [[0.1, 3.0], [1, 4.2]]}", "key 'battery.ocv[0]': must start at state_of_charge 0"},
      {"{ocv: [[0, 3.0], [0.9, 4.2]]}", "key 'battery.ocv[1]': must end at state_of_charge 1"},
      {"{ocv: [[0, 3.0, 1], [1, 4.2]]}", "key 'battery.ocv[0]': expected [state_of_charge, volts_per_cell]"},
      {"{ocv: [[0, -3.0], [1, 4.2]]}", "key 'battery.ocv[0]': must be > 0"},
      {"{ocv: [[1, 4.2]]}", "key 'battery.ocv': needs at least 2 points"},
      {"{ocv: 3.7}", "key 'battery.ocv': expected a list"},
      {"5", "key 'battery': expected a mapping"},
  };
  for (const auto& [battery, expected] : cases) {
    const std::string message = error_of(battery);
    EXPECT_NE(message.find("test.yaml: " + expected), std::string::npos)
        << battery << ": expected '" << expected << "', got '" << message << "'";
  }
  // The same checks for a configuration built in code.
  qs::Airframe a = shipped("hummingbird_x");
  a.battery.capacity_ah = -1.0;
  EXPECT_THROW(qs::validate_airframe(a), qs::AirframeError);
}
