// Classic fourth-order Runge-Kutta step (seed 001 eq. 10), generic over the
// state type. A state type X needs copy and scaled_sum(x, k, h, y):
// y = x + h k, where y may be x itself. The derivative f(x, t) returns an X.
#pragma once

#include <Eigen/Core>
#include <type_traits>

namespace quadrotor_sim {

/// y = x + h k for Eigen vectors.
template <typename Derived>
void scaled_sum(const Eigen::MatrixBase<Derived>& x, const Eigen::MatrixBase<Derived>& k, double h,
                Eigen::MatrixBase<Derived>& y) {
  y = x + h * k;
}

/// Storage that a stage writes whole before anything reads it: a
/// default-constructed X unless X's own overload of rk4_storage (found by
/// argument-dependent lookup) leaves it unset, which saves setting the
/// six states of a step to values nothing reads.
template <typename X>
X rk4_storage(const X& /*like*/) {
  return X();
}

/// One RK4 step of x' = f(x, t) from (x_n, t_n) to t_n + h (seed 001 eq. 10):
///   k1 = f(x_n, t_n)
///   k2 = f(x_n + h/2 k1, t_n + h/2)
///   k3 = f(x_n + h/2 k2, t_n + h/2)
///   k4 = f(x_n + h k3, t_n + h)
///   x_{n+1} = x_n + h (k1/6 + 2 k2/6 + 2 k3/6 + k4/6)
/// `sum(x, k, h, y)` computes y = x + h k (y may be x); the overload below
/// uses scaled_sum. A `sum` that can also be called as
/// sum(x_n, k1, k2, k3, k4, h, y) writes x_{n+1} in one pass; it must add
/// the terms in the order above, so that both ways give the same bits.
template <typename X, typename F, typename Sum>
X rk4_step(const X& x_n, double t_n, double h, F&& f, Sum&& sum) {
  // Each stage's state is written once from x_n (no copy of x_n first),
  // and x_{n+1} sums the k_i in the order above.
  const X k1 = f(x_n, t_n);
  X x = rk4_storage(x_n);
  sum(x_n, k1, h / 2, x);
  const X k2 = f(x, t_n + h / 2);
  sum(x_n, k2, h / 2, x);
  const X k3 = f(x, t_n + h / 2);
  sum(x_n, k3, h, x);
  const X k4 = f(x, t_n + h);
  X x_next = rk4_storage(x_n);
  if constexpr (std::is_invocable_v<Sum&, const X&, const X&, const X&, const X&, const X&, double, X&>) {
    sum(x_n, k1, k2, k3, k4, h, x_next);
  } else {
    sum(x_n, k1, h / 6, x_next);
    sum(x_next, k2, 2 * h / 6, x_next);
    sum(x_next, k3, 2 * h / 6, x_next);
    sum(x_next, k4, h / 6, x_next);
  }
  return x_next;
}

template <typename X, typename F>
X rk4_step(const X& x_n, double t_n, double h, F&& f) {
  return rk4_step(x_n, t_n, h, f, [](const X& x, const X& k, double step, X& y) { scaled_sum(x, k, step, y); });
}

}  // namespace quadrotor_sim
