// The integrator's sums and storage for the model's state, inlined into the
// stepping code of src/core/dynamics/model.cpp (private: the machinery of
// stepping fast, not part of the model's interface). No ROS.
#pragma once

#include "quadrotor_sim/core/dynamics/model.hpp"

namespace quadrotor_sim {

/// y_i = x_i + h k_i over n doubles (y may be x).
[[gnu::always_inline]] inline void scaled_sum(const double* x, const double* k, double h, double* y, int n) {
  for (int i = 0; i < n; ++i) y[i] = x[i] + h * k[i];
}

/// y = x + h k, member by member (the quaternion by its four coefficients);
/// y may be x. Inlined into the integrator's step, which calls it eight
/// times, as plain loops (Eigen's assignments were left as calls there).
/// `euler` false: y.euler is left as it is (the quaternion model, whose
/// derivative of it is zero, integrates only the quaternion).
template <typename Rotors>
[[gnu::always_inline]] inline void scaled_sum(const BasicState<Rotors>& x, const BasicState<Rotors>& k, double h,
                                              BasicState<Rotors>& y, bool euler = true) {
  scaled_sum(x.position.data(), k.position.data(), h, y.position.data(), 3);
  scaled_sum(x.velocity.data(), k.velocity.data(), h, y.velocity.data(), 3);
  scaled_sum(x.attitude.coeffs().data(), k.attitude.coeffs().data(), h, y.attitude.coeffs().data(), 4);
  scaled_sum(x.body_rates.data(), k.body_rates.data(), h, y.body_rates.data(), 3);
  y.rotor_speeds.resize(x.rotor_speeds.size());  // a no-op for a fixed count
  scaled_sum(x.rotor_speeds.data(), k.rotor_speeds.data(), h, y.rotor_speeds.data(),
             static_cast<int>(x.rotor_speeds.size()));
  if (euler) scaled_sum(x.euler.data(), k.euler.data(), h, y.euler.data(), 3);
}

/// x_{n+1} = x_n + h (k1/6 + 2 k2/6 + 2 k3/6 + k4/6) over n doubles, each
/// term added in that order (the same bits as four scaled_sum passes).
[[gnu::always_inline]] inline void rk4_sum(const double* x, const double* k1, const double* k2, const double* k3,
                                           const double* k4, double h, double* y, int n) {
  const double a = h / 6, b = 2 * h / 6;
  for (int i = 0; i < n; ++i) y[i] = x[i] + a * k1[i] + b * k2[i] + b * k3[i] + a * k4[i];
}

/// rk4_sum member by member, in one pass (rk4_step's final sum); `euler`
/// as in scaled_sum.
template <typename Rotors>
[[gnu::always_inline]] inline void rk4_sum(const BasicState<Rotors>& x, const BasicState<Rotors>& k1,
                                           const BasicState<Rotors>& k2, const BasicState<Rotors>& k3,
                                           const BasicState<Rotors>& k4, double h, BasicState<Rotors>& y,
                                           bool euler = true) {
  rk4_sum(x.position.data(), k1.position.data(), k2.position.data(), k3.position.data(), k4.position.data(), h,
          y.position.data(), 3);
  rk4_sum(x.velocity.data(), k1.velocity.data(), k2.velocity.data(), k3.velocity.data(), k4.velocity.data(), h,
          y.velocity.data(), 3);
  rk4_sum(x.attitude.coeffs().data(), k1.attitude.coeffs().data(), k2.attitude.coeffs().data(),
          k3.attitude.coeffs().data(), k4.attitude.coeffs().data(), h, y.attitude.coeffs().data(), 4);
  rk4_sum(x.body_rates.data(), k1.body_rates.data(), k2.body_rates.data(), k3.body_rates.data(),
          k4.body_rates.data(), h, y.body_rates.data(), 3);
  y.rotor_speeds.resize(x.rotor_speeds.size());
  rk4_sum(x.rotor_speeds.data(), k1.rotor_speeds.data(), k2.rotor_speeds.data(), k3.rotor_speeds.data(),
          k4.rotor_speeds.data(), h, y.rotor_speeds.data(), static_cast<int>(x.rotor_speeds.size()));
  if (euler) {
    rk4_sum(x.euler.data(), k1.euler.data(), k2.euler.data(), k3.euler.data(), k4.euler.data(), h, y.euler.data(),
            3);
  }
}

/// rk4_step's storage for a state: left unset but for euler.
template <typename Rotors>
BasicState<Rotors> rk4_storage(const BasicState<Rotors>& /*like*/) {
  return BasicState<Rotors>(typename BasicState<Rotors>::Unset{});
}

}  // namespace quadrotor_sim
