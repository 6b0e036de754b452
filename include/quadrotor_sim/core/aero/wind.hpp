// The wind acting on a vehicle (no ROS): a mean wind, seeded Dryden
// turbulence and a schedule of discrete gusts, summed in the world frame.
//
//   wind(t) = mean + R_w (u_g, v_g, w_g) + sum of the gusts active at t
//
// The turbulence (u_g, v_g, w_g) is generated in the wind frame W: u_g along
// the mean wind's horizontal direction (world x when there is none), w_g up,
// v_g completing a right-handed frame; R_w turns it into the world.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace quadrotor_sim {

/// Dryden turbulence of MIL-F-8785C, section 3.7.2: intensities sigma and
/// scale lengths L per axis. A scale length of 0 takes the standard's
/// low-altitude value at the vehicle's height (turbulence_scale_lengths()).
struct TurbulenceConfig {
  bool enabled = false;
  Eigen::Vector3d intensity = Eigen::Vector3d::Zero();     ///< (sigma_u, sigma_v, sigma_w), m/s
  Eigen::Vector3d scale_length = Eigen::Vector3d::Zero();  ///< (L_u, L_v, L_w), m (0: from the height)
  std::uint32_t seed = 0;  ///< vehicle i draws from its own stream of this seed
};

/// A "1 - cosine" gust: zero at `start`, `velocity` at start + duration / 2,
/// zero again at start + duration.
struct Gust {
  double start = 0.0;                                  ///< s of sim time
  double duration = 0.0;                               ///< s, > 0
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< peak, world, m/s
};

struct WindConfig {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();  ///< world, m/s
  TurbulenceConfig turbulence;
  std::vector<Gust> gusts;

  bool steady() const { return !turbulence.enabled && gusts.empty(); }
  /// No mean, no turbulence, no gusts.
  bool calm() const { return steady() && mean.isZero(0.0); }
};

/// Parses `{mean: [x, y, z], turbulence: {intensity: [..], scale_length: [..],
/// seed: N}, gusts: [{start, duration, velocity: [..]}]}`, every key
/// optional, strictly (an unknown key names the nearest valid one; negative
/// intensities or lengths, a gust of no duration: errors naming the key).
/// Throws ConfigError (world.hpp) whose message starts with `source`.
WindConfig parse_wind(const std::string& yaml_text, const std::string& source);
/// The same from a file.
WindConfig load_wind(const std::string& path);

/// MIL-F-8785C low-altitude scale lengths at height h (m) above the ground:
/// with h in feet clamped to [10, 1000], L_w = h and
/// L_u = L_v = h / (0.177 + 0.000823 h)^1.2, returned in metres.
Eigen::Vector3d turbulence_scale_lengths(double height);

/// One vehicle's Dryden turbulence, stepped at a fixed dt.
///   u_g: H_u(s) = sigma_u sqrt(2 L_u / (pi V)) / (1 + (L_u / V) s)
///   v_g: H_v(s) = sigma_v sqrt(L_v / (pi V)) (1 + sqrt(3) (L_v / V) s) / (1 + (L_v / V) s)^2
///   w_g: as v_g with sigma_w and L_w
/// (MIL-F-8785C; the forms as in MIL-HDBK-1797, 1997, for the Dryden
/// model), each driven by its own unit white noise. Variance sigma^2; u_g's
/// spectrum has its corner at omega = V / L_u.
class DrydenTurbulence {
 public:
  /// Stream `stream` of the seed: vehicles of one world draw independently.
  DrydenTurbulence(const TurbulenceConfig& config, std::uint32_t stream);

  /// The airspeed floor V_min (m/s): at hover the forms would freeze the
  /// turbulence (T = L / V grows without bound); below V_min, V_min is used.
  static constexpr double kMinAirspeed = 1.0;

  /// Advances by dt (s) at airspeed V (m/s) and height (m) above the
  /// ground; returns (u_g, v_g, w_g) in the wind frame, m/s.
  Eigen::Vector3d step(double dt, double airspeed, double height);
  const Eigen::Vector3d& value() const { return gust_; }

 private:
  TurbulenceConfig config_;
  std::mt19937_64 generator_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  double u_ = 0.0;                       ///< u_g, the first-order process
  Eigen::Vector2d x1_ = Eigen::Vector2d::Zero();  ///< v, w: first lag's state
  Eigen::Vector2d x2_ = Eigen::Vector2d::Zero();  ///< v, w: second lag's state
  Eigen::Vector3d gust_ = Eigen::Vector3d::Zero();
};

/// The wind on one vehicle: the mean (replaced by set_mean, the `wind`
/// topic), the turbulence and the gusts.
class WindField {
 public:
  explicit WindField(WindConfig config = {}, std::uint32_t stream = 0);

  void set_mean(const Eigen::Vector3d& mean) { config_.mean = mean; }
  const Eigen::Vector3d& mean() const { return config_.mean; }
  /// The wind over the step from t to t + dt, for a body at `position`
  /// (world, m) moving at `velocity` (world, m/s) above a ground at
  /// `ground_height`. Advances the turbulence by dt.
  Eigen::Vector3d step(double t, double dt, const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                       double ground_height);
  /// The sum of the gusts at t (world, m/s).
  Eigen::Vector3d gusts_at(double t) const;
  const WindConfig& config() const { return config_; }

 private:
  WindConfig config_;
  DrydenTurbulence turbulence_;
};

}  // namespace quadrotor_sim
