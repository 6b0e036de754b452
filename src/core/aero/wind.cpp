#include "quadrotor_sim/core/aero/wind.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

#include "quadrotor_sim/core/runtime/world.hpp"
#include "quadrotor_sim/core/config/yaml_reader.hpp"

namespace quadrotor_sim {
namespace {

/// f_n(x) = integral from 0 to x of s^n e^(-s) ds, n = 0, 1, 2, without the
/// cancellation the closed forms n! (1 - e^-x sum_k<=n x^k / k!) suffer at small x.
double f_n(int n, double x) {
  if (x > 0.5) {
    const double e = std::exp(-x);
    if (n == 0) return -std::expm1(-x);
    if (n == 1) return 1.0 - e * (1.0 + x);
    return 2.0 - e * (x * x + 2.0 * x + 2.0);
  }
  // sum_j (-1)^j x^(n+1+j) / (j! (n+1+j)); at x <= 0.5, 20 terms reach rounding.
  double term = std::pow(x, n + 1), sum = 0.0;
  for (int j = 0; j < 20; ++j) {
    sum += term / (n + 1 + j);
    term *= -x / (j + 1);
  }
  return sum;
}

constexpr double kFeetPerMetre = 1.0 / 0.3048;

}  // namespace

WindConfig parse_wind(const std::string& yaml_text, const std::string& source) {
  const YamlReader<ConfigError> in(source);
  const YAML::Node root = load_yaml_mapping<ConfigError>(yaml_text, source, "wind keys");
  in.check_keys(root, "", {"mean", "turbulence", "gusts"});
  WindConfig w;
  if (const YAML::Node mean = root["mean"]) w.mean = in.vector3(mean, "mean");
  if (const YAML::Node t = root["turbulence"]) {
    in.check_keys(t, "turbulence", {"intensity", "scale_length", "seed"});
    w.turbulence.enabled = true;
    w.turbulence.intensity = in.vector3(in.child(t, "intensity", "turbulence.intensity", true),
                                        "turbulence.intensity");
    in.non_negative(w.turbulence.intensity, "turbulence.intensity");
    if (const YAML::Node L = t["scale_length"]) {
      w.turbulence.scale_length = in.vector3(L, "turbulence.scale_length");
      in.positive(w.turbulence.scale_length, "turbulence.scale_length");
    }
    if (const YAML::Node seed = t["seed"]) {
      const double s = in.number(seed, "turbulence.seed");
      if (s < 0.0 || s > 4294967295.0 || s != std::floor(s)) {
        in.fail("turbulence.seed", "expected a whole number from 0 to 4294967295, got " + seed.Scalar());
      }
      w.turbulence.seed = static_cast<std::uint32_t>(s);
    }
  }
  if (const YAML::Node gusts = root["gusts"]) {
    if (!gusts.IsSequence()) in.fail("gusts", "expected a list of {start, duration, velocity}");
    for (std::size_t i = 0; i < gusts.size(); ++i) {
      const std::string key = "gusts[" + std::to_string(i) + "]";
      in.check_keys(gusts[i], key, {"start", "duration", "velocity"});
      Gust g;
      g.start = in.number(gusts[i], "start", key + ".start");
      g.duration = in.number(gusts[i], "duration", key + ".duration");
      in.positive(g.duration, key + ".duration");
      g.velocity = in.vector3(gusts[i], "velocity", key + ".velocity");
      w.gusts.push_back(g);
    }
  }
  return w;
}

WindConfig load_wind(const std::string& path) {
  return parse_wind(read_text_file<ConfigError>(path, "wind file"), path);
}

Eigen::Vector3d turbulence_scale_lengths(double height) {
  // MIL-F-8785C, 3.7.2.3 (low altitude, h in ft): L_w = h,
  // L_u = L_v = h / (0.177 + 0.000823 h)^1.2, for 10 ft <= h <= 1000 ft.
  const double h = std::clamp(height * kFeetPerMetre, 10.0, 1000.0);
  const double L_uv = h / std::pow(0.177 + 0.000823 * h, 1.2);
  return Eigen::Vector3d(L_uv, L_uv, h) / kFeetPerMetre;
}

DrydenTurbulence::DrydenTurbulence(const TurbulenceConfig& config, std::uint32_t stream) : config_(config) {
  // One stream per vehicle: the seed and the stream index, mixed.
  std::seed_seq seq{config.seed, stream, 0x44727964u};
  generator_.seed(seq);
}

Eigen::Vector3d DrydenTurbulence::step(double dt, double airspeed, double height) {
  if (!config_.enabled) return gust_;
  const double V = std::max(std::isfinite(airspeed) ? airspeed : 0.0, kMinAirspeed);
  Eigen::Vector3d L = config_.scale_length;
  if (L.minCoeff() <= 0.0) {
    const Eigen::Vector3d L_h = turbulence_scale_lengths(height);
    for (int k = 0; k < 3; ++k) {
      if (L(k) <= 0.0) L(k) = L_h(k);
    }
  }
  const double h = dt;
  // u_g: H_u = sigma_u sqrt(2 T) / (1 + T s) with T = L_u / V on unit white
  // noise, a first-order Gauss-Markov process of variance sigma_u^2, taken
  // exactly over the step: u+ = phi u + sqrt(1 - phi^2) eta, phi = e^(-h / T).
  {
    const double phi = std::exp(-h * V / L(0));
    u_ = phi * u_ + std::sqrt(-std::expm1(-2.0 * h * V / L(0))) * normal_(generator_);
  }
  // v_g, w_g: H = sigma sqrt(T) (1 + sqrt(3) T s) / (1 + T s)^2 on unit white
  // noise n, realised as two lags x1' = (n - x1) / T, x2' = (x1 - x2) / T and
  // the output sigma sqrt(T) ((1 - sqrt(3)) x2 + sqrt(3) x1); its variance is
  // sigma^2 (integral of |H|^2 over 2 pi: 1 / T times T). The states are
  // kept as sqrt(T) x, whose stationary variance does not depend on T, so
  // that a change of airspeed does not change the intensity. Over a step
  // the linear system is taken exactly: x+ = Phi x + chol(Q) eta with
  // Phi = e^(-h/T) [[1, 0], [h/T, 1]] and Q = T integral_0^h e^(As) B B^T e^(A^T s) ds,
  // Q = [[f_0 / 2, f_1 / 4], [f_1 / 4, f_2 / 8]] at 2 h / T (f_n above).
  const double sqrt3 = std::sqrt(3.0);
  Eigen::Vector2d out;
  for (int k = 0; k < 2; ++k) {
    const double T = L(k + 1) / V;
    const double e = std::exp(-h / T);
    const double x = 2.0 * h / T;
    const double Q11 = f_n(0, x) / 2.0, Q12 = f_n(1, x) / 4.0, Q22 = f_n(2, x) / 8.0;
    const double l11 = std::sqrt(Q11), l21 = Q12 / l11, l22 = std::sqrt(std::max(0.0, Q22 - l21 * l21));
    const double eta1 = normal_(generator_), eta2 = normal_(generator_);
    const double x1 = e * x1_(k) + l11 * eta1;
    const double x2 = e * (x2_(k) + (h / T) * x1_(k)) + l21 * eta1 + l22 * eta2;
    x1_(k) = x1;
    x2_(k) = x2;
    out(k) = config_.intensity(k + 1) * ((1.0 - sqrt3) * x2 + sqrt3 * x1);
  }
  gust_ = Eigen::Vector3d(config_.intensity(0) * u_, out(0), out(1));
  return gust_;
}

WindField::WindField(WindConfig config, std::uint32_t stream)
    : config_(std::move(config)), turbulence_(config_.turbulence, stream) {}

Eigen::Vector3d WindField::gusts_at(double t) const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Gust& g : config_.gusts) {
    const double s = (t - g.start) / g.duration;
    // The "1 - cosine" shape: v = V_peak (1 - cos(2 pi s)) / 2 for 0 <= s <= 1.
    if (s >= 0.0 && s <= 1.0) sum += g.velocity * (0.5 * (1.0 - std::cos(2.0 * M_PI * s)));
  }
  return sum;
}

Eigen::Vector3d WindField::step(double t, double dt, const Eigen::Vector3d& position,
                                const Eigen::Vector3d& velocity, double ground_height) {
  Eigen::Vector3d wind = config_.mean + gusts_at(t);
  if (!config_.turbulence.enabled) return wind;
  // The wind frame: u along the mean wind's horizontal direction (world x
  // without one), w up.
  const Eigen::Vector2d mean_xy = config_.mean.head<2>();
  const double n = mean_xy.norm();
  const Eigen::Vector2d e_u = n > 1e-9 ? Eigen::Vector2d(mean_xy / n) : Eigen::Vector2d::UnitX();
  // Taylor's frozen field: the body flies through it at its airspeed.
  const double V = (velocity - config_.mean).norm();
  const Eigen::Vector3d g = turbulence_.step(dt, V, position.z() - ground_height);
  wind.x() += e_u.x() * g.x() - e_u.y() * g.y();
  wind.y() += e_u.y() * g.x() + e_u.x() * g.y();
  wind.z() += g.z();
  return wind;
}

}  // namespace quadrotor_sim
