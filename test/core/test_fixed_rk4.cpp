// The core benchmark's fixed-size reference (bench/fixed_rk4.hpp) flies the
// same flight as the core: from rest on the ground, rotor commands changing
// every step, off the ground, climbing, turning and back down onto it. Both
// agree to 1e-12 at every step, so `core_vs_fixed_rk4_ratio` compares one
// model written twice.
#include <gtest/gtest.h>

#include <cmath>

#include "../../bench/fixed_rk4.hpp"
#include "quadrotor_sim/core/world.hpp"
#include "test_util.hpp"

namespace qs = quadrotor_sim;
using Reference = qs::bench::FixedRk4<4>;

namespace {

/// |a - b| within 1e-12, relative to the size of b above 1.
::testing::AssertionResult agree(const Eigen::VectorXd& core, const Eigen::VectorXd& reference, const char* what,
                                 long k) {
  for (int i = 0; i < core.size(); ++i) {
    const double tolerance = 1e-12 * std::max(1.0, std::abs(reference(i)));
    if (!(std::abs(core(i) - reference(i)) <= tolerance)) {
      return ::testing::AssertionFailure() << what << "(" << i << ") at step " << k << ": core " << core(i)
                                           << ", reference " << reference(i) << ", difference "
                                           << core(i) - reference(i);
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace

TEST(FixedRk4, AgreesWithTheCoreOverAFlightWithVaryingCommands) {
  const qs::Airframe a = qs::test::frozen("hummingbird_x_drag_free");
  qs::WorldOptions options;
  options.odom_rate = options.imu_rate = options.status_rate = 0.0;
  qs::World world(options);
  qs::VehicleOptions vehicle_options;
  vehicle_options.command_timeout = 1e300;
  vehicle_options.restart_on_failure = false;
  qs::Vehicle& vehicle = world.add_vehicle(a, vehicle_options);
  Reference reference(a);
  reference.reset(Reference::State());
  ASSERT_TRUE(vehicle.on_ground());

  const qs::RotorVector hover = vehicle.model().allocation().hover_speeds(a);
  const double dt = world.dt();
  bool flew = false, landed = false;
  double top = 0.0, max_tilt = 0.0, max_yaw = 0.0;
  for (long k = 0; k < 6000; ++k) {
    const double t = static_cast<double>(k) * dt;
    // 2.5 s of climbing with a yawing, rolling wobble, then less than the
    // weight: it comes back down and sits on the ground. Commands past the
    // maximum speed test the clamping.
    const double gain = t < 2.5 ? 1.2 : 0.9;
    Reference::Rotors u;
    for (int i = 0; i < 4; ++i) u(i) = gain * hover(i) * (1.0 + 0.03 * std::sin(7.0 * t + 1.3 * i));
    if (k % 997 == 0) u(1) = 2000.0;
    ASSERT_TRUE(vehicle.command(qs::RotorVector(u)).accepted);
    world.step();
    ASSERT_FALSE(vehicle.last_step().failed) << vehicle.last_step().error;
    ASSERT_TRUE(reference.step(u, dt));

    const qs::State& x = vehicle.state();
    const Reference::State& y = reference.state();
    ASSERT_TRUE(agree(x.position, y.p, "position", k));
    ASSERT_TRUE(agree(x.velocity, y.v, "velocity", k));
    ASSERT_TRUE(agree(Eigen::Vector4d(x.attitude.w(), x.attitude.x(), x.attitude.y(), x.attitude.z()), y.q,
                      "attitude", k));
    ASSERT_TRUE(agree(x.body_rates, y.omega, "body_rates", k));
    ASSERT_TRUE(agree(x.rotor_speeds, y.Omega, "rotor_speeds", k));
    if (!vehicle.on_ground()) flew = true;
    if (flew && vehicle.on_ground()) landed = true;
    top = std::max(top, x.position.z());
    max_yaw = std::max(max_yaw, std::abs(qs::euler_from_quaternion(x.attitude).psi));
    max_tilt = std::max(max_tilt, 2.0 * std::acos(std::min(1.0, std::hypot(x.attitude.w(), x.attitude.z()))));
  }
  // The flight is what the comment says: up by metres, tilting, turning, down.
  EXPECT_TRUE(flew);
  EXPECT_TRUE(landed);
  EXPECT_GT(top, 1.0);
  EXPECT_GT(max_tilt, 0.01);
  EXPECT_GT(max_yaw, 0.01);
}

TEST(FixedRk4, KeepsTheLastGoodStateOnANonFiniteStep) {
  const qs::Airframe a = qs::test::frozen("hummingbird_x_drag_free");
  Reference reference(a);
  Reference::State x0;
  x0.p = Eigen::Vector3d(0, 0, 1);
  reference.reset(x0);
  ASSERT_TRUE(reference.step(Reference::Rotors::Constant(500.0), 0.001));
  const Reference::State good = reference.state();
  EXPECT_FALSE(reference.step(Reference::Rotors::Constant(500.0), NAN));
  EXPECT_EQ(reference.state().p, good.p);
  EXPECT_EQ(reference.state().Omega, good.Omega);
}

TEST(FixedRk4, RefusesAnAirframeWithTermsItDoesNotModel) {
  EXPECT_THROW(Reference(qs::test::shipped("hummingbird_x_aero")), std::invalid_argument);
  qs::Airframe dragged = qs::test::frozen("hummingbird_x_drag_free");
  dragged.drag_linear = Eigen::Vector3d(0.1, 0.1, 0.1);
  EXPECT_THROW(Reference{dragged}, std::invalid_argument);
}
