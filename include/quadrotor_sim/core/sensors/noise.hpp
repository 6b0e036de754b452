// Seeded noise streams and the two random processes the sensors share: the
// random walk and the first-order Gauss-Markov process. No ROS.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <random>

namespace quadrotor_sim {

/// Standard normal draws from a generator seeded by (seed, stream): each
/// sensor has its own stream, so enabling one does not change another's
/// noise, and the same seed gives the same sequence.
class NoiseStream {
 public:
  NoiseStream(std::uint32_t seed, std::uint32_t stream) {
    std::seed_seq sequence{seed, stream};
    generator_.seed(sequence);
  }
  double normal() { return normal_(generator_); }
  /// A uniform draw in [0, 1).
  double uniform() { return uniform_(generator_); }
  Eigen::Vector3d normal3() {
    const double x = normal(), y = normal(), z = normal();
    return {x, y, z};
  }

 private:
  std::mt19937 generator_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
};

/// A first-order Gauss-Markov process of standard deviation sigma and time
/// constant tau sampled every dt, exactly (the discretisation of
/// dx = -x/tau dt + sigma sqrt(2/tau) dW; Maybeck, "Stochastic Models,
/// Estimation and Control" vol. 1, 1979, sec. 4.14):
///   x_{k+1} = phi x_k + sigma sqrt(1 - phi^2) w_k,  phi = exp(-dt/tau),
/// started at x0 (sigma w for its stationary distribution N(0, sigma^2)).
class GaussMarkov3 {
 public:
  GaussMarkov3() = default;
  GaussMarkov3(double sigma, double tau, double dt, const Eigen::Vector3d& x0)
      : phi_(std::exp(-dt / tau)), sigma_w_(sigma * std::sqrt(1.0 - phi_ * phi_)), x_(x0) {}
  const Eigen::Vector3d& step(NoiseStream& noise) {
    x_ = phi_ * x_ + sigma_w_ * noise.normal3();
    return x_;
  }
  const Eigen::Vector3d& value() const { return x_; }

 private:
  double phi_ = 0.0, sigma_w_ = 0.0;
  Eigen::Vector3d x_ = Eigen::Vector3d::Zero();
};

}  // namespace quadrotor_sim
