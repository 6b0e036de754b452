// The wind: Dryden turbulence against its closed forms (variance,
// autocorrelation, the corner of u's spectrum), the MIL-F-8785C scale
// lengths, the "1 - cosine" gusts, the parser, and the wind on a vehicle.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "quadrotor_sim/core/aero/wind.hpp"
#include "quadrotor_sim/core/runtime/world.hpp"
#include "test_util.hpp"

namespace qs = quadrotor_sim;
using Eigen::Vector3d;

namespace {

qs::TurbulenceConfig turbulence(Vector3d sigma, Vector3d L, std::uint32_t seed = 7) {
  qs::TurbulenceConfig c;
  c.enabled = true;
  c.intensity = sigma;
  c.scale_length = L;
  c.seed = seed;
  return c;
}

/// `n` samples of each axis at airspeed V, dt h.
std::vector<Vector3d> series(const qs::TurbulenceConfig& c, double V, double h, long n, std::uint32_t stream = 0) {
  qs::DrydenTurbulence d(c, stream);
  std::vector<Vector3d> out;
  out.reserve(n);
  for (long k = 0; k < n; ++k) out.push_back(d.step(h, V, 50.0));
  return out;
}

double autocorrelation(const std::vector<Vector3d>& x, int axis, long lag) {
  double c0 = 0.0, c = 0.0;
  const long n = static_cast<long>(x.size()) - lag;
  for (long k = 0; k < n; ++k) {
    c0 += x[k](axis) * x[k](axis);
    c += x[k](axis) * x[k + lag](axis);
  }
  return c / c0;
}

/// Averaged Hann-windowed periodogram of one axis at angular frequency
/// omega (rad/s), over segments of m samples.
double spectrum(const std::vector<Vector3d>& x, int axis, double h, long m, double omega) {
  double sum = 0.0;
  int segments = 0;
  for (long s = 0; s + m <= static_cast<long>(x.size()); s += m, ++segments) {
    std::complex<double> acc = 0.0, turn = std::polar(1.0, -omega * h), phase = 1.0;
    for (long k = 0; k < m; ++k) {
      const double w = 0.5 * (1.0 - std::cos(2.0 * M_PI * k / (m - 1)));
      acc += w * x[s + k](axis) * phase;
      phase *= turn;
    }
    sum += std::norm(acc);
  }
  return sum / segments;
}

}  // namespace

// MIL-F-8785C's Dryden forms have variance sigma^2 on every axis.
TEST(Dryden, EachAxisHasTheConfiguredIntensity) {
  const Vector3d sigma(1.5, 1.0, 0.7), L(20.0, 20.0, 10.0);
  const double V = 5.0, h = 0.05;
  const std::vector<Vector3d> x = series(turbulence(sigma, L), V, h, 2000000);  // 25000 L_u / V
  for (int axis = 0; axis < 3; ++axis) {
    double s2 = 0.0;
    for (const Vector3d& g : x) s2 += g(axis) * g(axis);
    const double measured = std::sqrt(s2 / x.size());
    EXPECT_NEAR(measured, sigma(axis), 0.1 * sigma(axis)) << "axis " << axis;
    EXPECT_NEAR(measured, sigma(axis), 0.03 * sigma(axis)) << "axis " << axis;  // in fact far closer
  }
}

// The correlations of the forms: R_u(xi) = e^-xi and
// R_v(xi) = R_w(xi) = e^-xi (1 - xi / 2), xi = V tau / L.
TEST(Dryden, TheAutocorrelationsAreThoseOfTheDrydenForms) {
  const Vector3d sigma(1.0, 1.0, 1.0), L(20.0, 30.0, 10.0);
  const double V = 5.0, h = 0.05;
  const std::vector<Vector3d> x = series(turbulence(sigma, L), V, h, 2000000);
  for (int axis = 0; axis < 3; ++axis) {
    const double T = L(axis) / V;
    for (const double xi : {0.5, 1.0, 2.0}) {
      const long lag = std::lround(xi * T / h);
      const double expected = axis == 0 ? std::exp(-xi) : std::exp(-xi) * (1.0 - xi / 2.0);
      // 0.03: over 25000 time constants the estimate's standard error is
      // about sqrt(2 T / duration) = 0.009.
      EXPECT_NEAR(autocorrelation(x, axis, lag), expected, 0.03) << "axis " << axis << ", xi " << xi;
    }
    // At one time constant L / V: u's is 1/e within 10 %.
    if (axis == 0) {
      EXPECT_NEAR(autocorrelation(x, 0, std::lround(T / h)), std::exp(-1.0), 0.1 * std::exp(-1.0));
    }
  }
}

// u's spectrum is sigma^2 (2 L / (pi V)) / (1 + (L omega / V)^2): half its
// low-frequency value at the corner omega_c = V / L. From the measured
// ratio r = Phi(omega_1) / Phi(omega_0), the corner is
// sqrt((omega_1^2 - omega_0^2 / r) / (1 / r - 1)).
TEST(Dryden, TheCornerOfTheLongitudinalSpectrumIsAirspeedOverScaleLength) {
  const double V = 5.0, L_u = 20.0, h = 0.05;
  const std::vector<Vector3d> x = series(turbulence({1.0, 1.0, 1.0}, {L_u, L_u, L_u}), V, h, 4000000);
  const double omega_c = V / L_u;
  const long m = std::lround(200.0 * L_u / V / h);  // segments of 200 time constants
  const double omega_0 = omega_c / 4.0, omega_1 = omega_c;
  const double r = spectrum(x, 0, h, m, omega_1) / spectrum(x, 0, h, m, omega_0);
  const double corner = std::sqrt((omega_1 * omega_1 - omega_0 * omega_0 / r) / (1.0 / r - 1.0));
  EXPECT_NEAR(corner, omega_c, 0.1 * omega_c) << "ratio " << r;
  // The closed form of the ratio itself: (1 + 1/16) / 2.
  EXPECT_NEAR(r, (1.0 + 1.0 / 16.0) / 2.0, 0.1 * 0.53);
}

TEST(Dryden, AChangeOfAirspeedKeepsTheIntensity) {
  // States kept as sqrt(T) x: flying faster changes the time scale only.
  qs::DrydenTurbulence d(turbulence({1.0, 1.0, 1.0}, {20, 20, 20}), 0);
  double s2 = 0.0;
  long n = 0;
  for (long k = 0; k < 1000000; ++k) {
    const double V = (k / 20000) % 2 ? 12.0 : 2.0;  // switching every 1000 s
    const Vector3d g = d.step(0.05, V, 50.0);
    s2 += g(1) * g(1);
    ++n;
  }
  EXPECT_NEAR(std::sqrt(s2 / n), 1.0, 0.1);
}

TEST(Dryden, TheSameSeedAndStreamRepeatAndOtherStreamsDiffer) {
  const qs::TurbulenceConfig c = turbulence({1, 1, 1}, {20, 20, 20});
  const std::vector<Vector3d> a = series(c, 5.0, 0.01, 1000, 0), b = series(c, 5.0, 0.01, 1000, 0);
  const std::vector<Vector3d> other = series(c, 5.0, 0.01, 1000, 1);
  for (long k = 0; k < 1000; ++k) EXPECT_EQ(a[k], b[k]);
  EXPECT_GT((a.back() - other.back()).norm(), 1e-6);
}

TEST(Dryden, ScaleLengthsAtAHeightAreMilF8785CsLowAltitudeOnes) {
  // h = 100 ft = 30.48 m: L_w = 100 ft, L_u = L_v = 100 / (0.177 + 0.0823)^1.2 ft.
  const Vector3d L = qs::turbulence_scale_lengths(30.48);
  EXPECT_NEAR(L.z(), 30.48, 1e-9);
  EXPECT_NEAR(L.x(), 0.3048 * 100.0 / std::pow(0.2593, 1.2), 1e-9);
  EXPECT_EQ(L.x(), L.y());
  // Clamped to 10 ft below and 1000 ft above.
  EXPECT_NEAR(qs::turbulence_scale_lengths(0.0).z(), 3.048, 1e-9);
  EXPECT_NEAR(qs::turbulence_scale_lengths(1e4).z(), 304.8, 1e-9);
  EXPECT_NEAR(qs::turbulence_scale_lengths(1e4).x(), 304.8, 1e-6);  // 1000 / (0.177 + 0.823)^1.2
}

TEST(WindField, GustsAreOneMinusCosineAndAddToTheMean) {
  qs::WindConfig c;
  c.mean = Vector3d(1.0, 0.0, 0.0);
  c.gusts.push_back({2.0, 1.0, Vector3d(0.0, 3.0, 0.0)});
  qs::WindField f(c, 0);
  EXPECT_EQ(f.step(1.0, 0.001, Vector3d::Zero(), Vector3d::Zero(), 0.0), Vector3d(1.0, 0.0, 0.0));
  EXPECT_NEAR((f.step(2.5, 0.001, Vector3d::Zero(), Vector3d::Zero(), 0.0) - Vector3d(1, 3, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(f.gusts_at(2.25).y(), 1.5, 1e-12);  // (1 - cos(pi / 2)) / 2 of the peak
  EXPECT_NEAR(f.gusts_at(3.0).y(), 0.0, 1e-12);
  EXPECT_EQ(f.gusts_at(3.01).y(), 0.0);
}

TEST(WindField, TurbulenceIsInTheFrameOfTheMeanWind) {
  // Only u (along the mean) turbulent: the wind varies along the mean's direction only.
  qs::WindConfig c;
  c.mean = Vector3d(0.0, 4.0, 0.0);
  c.turbulence = turbulence({1.0, 0.0, 0.0}, {20, 20, 20});
  qs::WindField f(c, 0);
  double spread = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const Vector3d w = f.step(0.01 * k, 0.01, Vector3d(0, 0, 10), Vector3d::Zero(), 0.0);
    EXPECT_EQ(w.x(), 0.0);
    EXPECT_EQ(w.z(), 0.0);
    spread = std::max(spread, std::abs(w.y() - 4.0));
  }
  EXPECT_GT(spread, 0.1);
}

TEST(WindConfig, IsReadStrictly) {
  const qs::WindConfig w = qs::parse_wind(
      "{mean: [1, 2, 0], turbulence: {intensity: [1, 1, 0.5], scale_length: [30, 30, 10], seed: 3},"
      " gusts: [{start: 5, duration: 2, velocity: [0, 4, 0]}]}",
      "test");
  EXPECT_EQ(w.mean, Vector3d(1, 2, 0));
  EXPECT_TRUE(w.turbulence.enabled);
  EXPECT_EQ(w.turbulence.seed, 3u);
  ASSERT_EQ(w.gusts.size(), 1u);
  EXPECT_EQ(w.gusts[0].velocity, Vector3d(0, 4, 0));
  EXPECT_TRUE(qs::parse_wind("{}", "test").steady());
  const auto fails = [](const std::string& yaml, const std::string& part) {
    try {
      qs::parse_wind(yaml, "wind.yaml");
      ADD_FAILURE() << "accepted: " << yaml;
    } catch (const qs::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  fails("{turbulence: {intensty: [1, 1, 1]}}", "key 'turbulence.intensty': unknown key; did you mean 'intensity'?");
  fails("{turbulence: {intensity: [1, -1, 1]}}", "key 'turbulence.intensity': must be >= 0");
  fails("{turbulence: {intensity: [1, 1, 1], scale_length: [0, 1, 1]}}", "turbulence.scale_length': must be > 0");
  fails("{gusts: [{start: 1, duration: 0, velocity: [1, 0, 0]}]}", "key 'gusts[0].duration': must be > 0");
  fails("{mean: [1, 2]}", "key 'mean': expected 3 numbers");
  fails("{turbulence: {intensity: [1, 1, 1], seed: -1}}", "key 'turbulence.seed'");
  fails("{gust: []}", "did you mean 'gusts'?");
}

TEST(WindField, VehiclesOfOneWorldFeelTheirOwnTurbulenceAndSetWindMovesTheMean) {
  qs::WorldOptions o;
  o.imu_rate = 0.0;
  qs::World world(o);
  qs::VehicleOptions v;
  v.start_at_hover = true;
  v.initial_position = Vector3d(0, 0, 5);
  v.command_timeout = 100.0;
  v.wind.turbulence = turbulence({1.0, 1.0, 1.0}, {20, 20, 20});
  qs::Vehicle& a = world.add_vehicle(qs::test::shipped("hummingbird_x"), v);
  v.initial_position = Vector3d(3, 0, 5);
  qs::Vehicle& b = world.add_vehicle(qs::test::shipped("hummingbird_x"), v);
  ASSERT_TRUE(a.set_wind(Vector3d(2.0, 0.0, 0.0)));
  for (int k = 0; k < 1000; ++k) world.step();
  EXPECT_TRUE(a.wind().allFinite());
  EXPECT_GT((a.wind() - b.wind()).norm(), 1e-3);           // their own streams
  EXPECT_GT((a.wind() - Vector3d(2, 0, 0)).norm(), 1e-3);  // turbulent about the mean
  EXPECT_FALSE(a.set_wind(Vector3d(NAN, 0, 0)));           // refused, counted
  EXPECT_EQ(a.counters().inputs_rejected(), 1u);
}
