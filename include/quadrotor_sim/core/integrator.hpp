// Classic fourth-order Runge-Kutta step (seed 001 eq. 10), generic over the
// state type. A state type X needs copy and add_scaled(X& y, const X& k, h):
// y += h k. The derivative f(x, t) returns an X.
#pragma once

#include <Eigen/Core>

namespace quadrotor_sim {

/// y += h k for Eigen vectors.
template <typename Derived>
void add_scaled(Eigen::MatrixBase<Derived>& y, const Eigen::MatrixBase<Derived>& k, double h) {
  y += h * k;
}

/// One RK4 step of x' = f(x, t) from (x_n, t_n) to t_n + h (seed 001 eq. 10):
///   k1 = f(x_n, t_n)
///   k2 = f(x_n + h/2 k1, t_n + h/2)
///   k3 = f(x_n + h/2 k2, t_n + h/2)
///   k4 = f(x_n + h k3, t_n + h)
///   x_{n+1} = x_n + h (k1/6 + 2 k2/6 + 2 k3/6 + k4/6)
template <typename X, typename F>
X rk4_step(const X& x_n, double t_n, double h, F&& f) {
  const X k1 = f(x_n, t_n);
  X x = x_n;
  add_scaled(x, k1, h / 2);
  const X k2 = f(x, t_n + h / 2);
  x = x_n;
  add_scaled(x, k2, h / 2);
  const X k3 = f(x, t_n + h / 2);
  x = x_n;
  add_scaled(x, k3, h);
  const X k4 = f(x, t_n + h);
  X x_next = x_n;
  add_scaled(x_next, k1, h / 6);
  add_scaled(x_next, k2, 2 * h / 6);
  add_scaled(x_next, k3, 2 * h / 6);
  add_scaled(x_next, k4, h / 6);
  return x_next;
}

}  // namespace quadrotor_sim
