#include "quadrotor_sim/control/min_snap.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>

#include <Eigen/LU>
#include <Eigen/Sparse>

namespace quadrotor_sim {
namespace {

constexpr int kSnap = 4;             ///< r for the position: minimise int (d^4 x / dt^4)^2 dt
constexpr int kYawAcceleration = 2;  ///< r for the yaw: minimise int (d^2 psi / dt^2)^2 dt

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("min-snap planner: " + what); }

std::string number(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

/// k (k - 1) ... (k - q + 1): the factor of s^(k - q) in d^q s^k / ds^q.
double falling(int k, int q) {
  double f = 1.0;
  for (int j = 0; j < q; ++j) f *= k - j;
  return f;
}

/// C(q, j).
double binomial(int q, int j) { return falling(q, j) / falling(j, j); }

/// The angle in [-pi, pi].
double wrap(double a) { return std::remainder(a, 2.0 * M_PI); }

/// The minimum-derivative piecewise polynomials through given values
/// (Mellinger and Kumar 2011), solved as the unconstrained quadratic program
/// of Richter, Bry and Roy 2013.
///
/// Each of the M segments is a polynomial of degree N = 2r - 1 in the
/// normalised time s = (t - t_i) / T_i, p_i(s) = sum_k c_{i,k} s^k, k < 2r.
/// Its end-point derivatives d_i = (x, x', ..., x^(r-1) at s = 0, then at
/// s = 1), in time units, are A_i c_i = d_i, so that c_i = A_i^-1 d_i, and
/// its cost is
///   J_i = int_0^T_i (d^r x / dt^r)^2 dt = c_i^T Q_i c_i = d_i^T A_i^-T Q_i A_i^-1 d_i.
/// Writing every d_i with the derivatives of the knots (a selection matrix
/// C maps the knots' derivatives d = C^T [d_F; d_P] to the stacked d_i, so
/// the segments meeting at a knot share them), the total cost is
///   J = [d_F; d_P]^T R [d_F; d_P],  R = C A^-T Q A^-1 C^T,
/// with d_F the fixed derivatives (every knot's value; derivatives 1..r-1
/// zero at the first and last knot: rest) and d_P the free ones (derivatives
/// 1..r-1 at the interior knots). Setting dJ/dd_P = 0,
///   d_P* = -R_PP^-1 R_FP^T d_F.
/// The optimality condition makes derivatives r..2r-2 continuous too, so the
/// result is C^(2r-2) at every interior knot. (The monomial form serves for
/// the cost; the segments are then built in Bernstein form from d.)
///
/// `values` holds one row per knot and one column per independent axis (the
/// axes share R). Returns the knots' derivatives d: row j r + q is
/// d^q x / dt^q at knot j, one column per axis.
Eigen::MatrixXd minimum_derivative(int r, const std::vector<double>& T, const Eigen::MatrixXd& values) {
  const int n = 2 * r;  // coefficients per segment (degree 2r - 1)
  const int M = static_cast<int>(T.size());
  const int axes = static_cast<int>(values.cols());

  // A_s: the end-point derivatives d^q p / ds^q at s = 0 (rows q) and
  // s = 1 (rows r + q) of the coefficients.
  Eigen::MatrixXd A_s = Eigen::MatrixXd::Zero(n, n);
  for (int q = 0; q < r; ++q) {
    A_s(q, q) = falling(q, q);
    for (int k = q; k < n; ++k) A_s(r + q, k) = falling(k, q);
  }
  const Eigen::MatrixXd A_s_inv = A_s.fullPivLu().inverse();
  // Q_s: int_0^1 (d^r p / ds^r)^2 ds = c^T Q_s c.
  Eigen::MatrixXd Q_s = Eigen::MatrixXd::Zero(n, n);
  for (int j = r; j < n; ++j) {
    for (int k = r; k < n; ++k) Q_s(j, k) = falling(j, r) * falling(k, r) / (j + k - 2 * r + 1);
  }

  // In time units, d^q x / dt^q = T^-q d^q p / ds^q, so A_i = D_i A_s with
  // D_i = diag(T^-q), c_i = A_s^-1 D_i^-1 d_i, and dt = T ds gives
  // Q_i = T^(1 - 2r) Q_s.
  std::vector<Eigen::MatrixXd> H(M);  // A_i^-T Q_i A_i^-1
  for (int i = 0; i < M; ++i) {
    Eigen::VectorXd D_inv(n);
    for (int q = 0; q < r; ++q) D_inv(q) = D_inv(r + q) = std::pow(T[i], q);
    const Eigen::MatrixXd A_inv = A_s_inv * D_inv.asDiagonal();
    H[i] = std::pow(T[i], 1 - 2 * r) * A_inv.transpose() * Q_s * A_inv;
  }

  // The knots' derivatives: knot j, order q is entry j r + q. Segment i's
  // entry e r + q (end e) is the knot's (i + e) r + q: that is C.
  const int knot_entries = (M + 1) * r;
  auto is_free = [&](int g) { const int j = g / r, q = g % r; return q > 0 && j > 0 && j < M; };
  std::vector<int> free_index(knot_entries, -1);
  int P = 0;
  for (int g = 0; g < knot_entries; ++g) {
    if (is_free(g)) free_index[g] = P++;
  }
  Eigen::MatrixXd d(knot_entries, axes);  // the fixed values now, the free ones after the solve
  d.setZero();
  for (int j = 0; j <= M; ++j) d.row(j * r) = values.row(j);

  if (P > 0) {
    // R_PP, and the right-hand side -R_FP^T d_F, assembled segment by segment.
    std::vector<Eigen::Triplet<double>> R_PP_entries;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(P, axes);
    for (int i = 0; i < M; ++i) {
      for (int a = 0; a < n; ++a) {
        const int ga = (i + a / r) * r + a % r;
        if (!is_free(ga)) continue;
        for (int b = 0; b < n; ++b) {
          const int gb = (i + b / r) * r + b % r;
          if (is_free(gb)) {
            R_PP_entries.emplace_back(free_index[ga], free_index[gb], H[i](a, b));
          } else {
            rhs.row(free_index[ga]) -= H[i](a, b) * d.row(gb);
          }
        }
      }
    }
    Eigen::SparseMatrix<double> R_PP(P, P);
    R_PP.setFromTriplets(R_PP_entries.begin(), R_PP_entries.end());
    // Symmetric diagonal scaling: the free derivatives differ in units and
    // in powers of T, so solve (S R_PP S) y = S rhs, d_P = S y.
    const Eigen::VectorXd S = R_PP.diagonal().cwiseSqrt().cwiseInverse();
    const Eigen::SparseMatrix<double> R_scaled = S.asDiagonal() * R_PP * S.asDiagonal();
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(R_scaled);
    if (ldlt.info() != Eigen::Success) {
      fail("the segment durations give a singular problem (durations too short or too disparate)");
    }
    Eigen::MatrixXd d_P = S.asDiagonal() * ldlt.solve(S.asDiagonal() * rhs);
    // One step of iterative refinement: the residual R_PP d_P - rhs is the
    // cost's gradient, i.e. the jumps of snap and above at the knots.
    d_P += S.asDiagonal() * ldlt.solve(S.asDiagonal() * (rhs - R_PP * d_P));
    for (int g = 0; g < knot_entries; ++g) {
      if (free_index[g] >= 0) d.row(g) = d_P.row(free_index[g]);
    }
  }

  if (!d.allFinite()) fail("the segment durations give no finite solution (durations too short or too disparate)");
  return d;
}

/// The Bernstein control points b_0..b_n (n = 2r - 1) of the segment of
/// duration T with derivatives x^(q) = d_start(q) at its start and d_end(q)
/// at its end, q < r. With delta_q = T^q x^(q) (derivatives in s),
///   delta_q(0) = n!/(n-q)! Delta^q b_0,    Delta^q b_0 = sum_j (-1)^(q-j) C(q, j) b_j,
///   delta_q(1) = n!/(n-q)! nabla^q b_n,    nabla^q b_n = sum_j (-1)^j C(q, j) b_(n-j),
/// solved for b_q and b_(n-q) in turn.
Eigen::VectorXd bernstein_from_end_derivatives(int r, double T, const Eigen::VectorXd& d_start,
                                               const Eigen::VectorXd& d_end) {
  const int n = 2 * r - 1;
  Eigen::VectorXd b(n + 1);
  for (int q = 0; q < r; ++q) {
    const double scale = std::pow(T, q) / falling(n, q);  // delta_q (n-q)!/n!
    double from_start = d_start(q) * scale, from_end = d_end(q) * scale;
    for (int j = 0; j < q; ++j) {
      from_start -= ((q - j) % 2 ? -1.0 : 1.0) * binomial(q, j) * b(j);
      from_end -= (j % 2 ? -1.0 : 1.0) * binomial(q, j) * b(n - j);
    }
    b(q) = from_start;                        // the coefficient of b_q is 1
    b(n - q) = (q % 2 ? -1.0 : 1.0) * from_end;  // and of b_(n-q) is (-1)^q
  }
  return b;
}

/// The time of a rest-to-rest trapezoidal speed profile over a distance L:
/// accelerate at a_max to v_max, cruise, brake; or a triangle when L is too
/// short to reach v_max.
double trapezoid_time(double L, const KinematicLimits& lim) {
  const double v = lim.max_speed, a = lim.max_acceleration;
  if (L >= v * v / a) return L / v + v / a;
  return 2.0 * std::sqrt(L / a);
}

/// The largest f(s) on [0, 1]: sampled, then each sampled local maximum
/// refined by golden-section search in its neighbourhood.
double peak(const std::function<double(double)>& f) {
  constexpr int kSamples = 64;
  std::vector<double> y(kSamples + 1);
  for (int m = 0; m <= kSamples; ++m) y[m] = f(static_cast<double>(m) / kSamples);
  double best = *std::max_element(y.begin(), y.end());
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int m = 0; m <= kSamples; ++m) {
    if ((m > 0 && y[m] < y[m - 1]) || (m < kSamples && y[m] < y[m + 1])) continue;
    double lo = std::max(0, m - 1) / static_cast<double>(kSamples);
    double hi = std::min(kSamples, m + 1) / static_cast<double>(kSamples);
    double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    double f1 = f(x1), f2 = f(x2);
    for (int it = 0; it < 60; ++it) {
      if (f1 < f2) {
        lo = x1; x1 = x2; f1 = f2; x2 = lo + g * (hi - lo); f2 = f(x2);
      } else {
        hi = x2; x2 = x1; f2 = f1; x1 = hi - g * (hi - lo); f1 = f(x1);
      }
    }
    best = std::max({best, f1, f2});
  }
  return best;
}

void validate(const MinSnapProblem& problem) {
  const std::vector<Waypoint>& w = problem.waypoints;
  if (w.size() < 2) fail("needs at least 2 waypoints, got " + std::to_string(w.size()));
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (!w[i].position.allFinite()) fail("waypoint " + std::to_string(i) + ": position is not finite");
    if (w[i].yaw && !std::isfinite(*w[i].yaw)) fail("waypoint " + std::to_string(i) + ": yaw is not finite");
  }
  const std::size_t segments = w.size() - 1;
  const std::vector<double>& T = problem.segment_durations;
  if (!T.empty() && problem.limits) fail("give segment durations or limits, not both");
  if (T.empty() && !problem.limits) fail("give segment durations or limits (max_speed, max_acceleration) to choose them");
  if (!T.empty()) {
    if (T.size() != segments) {
      fail(std::to_string(T.size()) + " segment durations for " + std::to_string(w.size()) +
           " waypoints: need " + std::to_string(segments));
    }
    for (std::size_t i = 0; i < T.size(); ++i) {
      if (!(std::isfinite(T[i]) && T[i] > 0.0)) {
        fail("segment duration " + std::to_string(i) + " is " + number(T[i]) + ": must be positive and finite");
      }
    }
    return;
  }
  const KinematicLimits& lim = *problem.limits;
  if (!(std::isfinite(lim.max_speed) && lim.max_speed > 0.0)) {
    fail("max_speed is " + number(lim.max_speed) + ": must be positive and finite");
  }
  if (!(std::isfinite(lim.max_acceleration) && lim.max_acceleration > 0.0)) {
    fail("max_acceleration is " + number(lim.max_acceleration) + ": must be positive and finite");
  }
  for (std::size_t i = 0; i < segments; ++i) {
    if ((w[i + 1].position - w[i].position).norm() == 0.0) {
      fail("waypoints " + std::to_string(i) + " and " + std::to_string(i + 1) +
           " are at the same place: the limits give that segment no time; give segment durations");
    }
  }
}

}  // namespace

// ---------------------------------------------------------------------------
void PiecewisePolynomial::set_durations(const std::vector<double>& T, double t0) {
  durations = T;
  knots.assign(1, t0);
  for (double Ti : T) knots.push_back(knots.back() + Ti);
}

int PiecewisePolynomial::segment_at(double t) const {
  const int M = static_cast<int>(durations.size());
  const int i = static_cast<int>(std::upper_bound(knots.begin(), knots.end(), t) - knots.begin()) - 1;
  return std::clamp(i, 0, M - 1);
}

double PiecewisePolynomial::derivative(int segment, double tau, int q) const {
  // A copy to work on, on the stack (degree 7 at most here).
  Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 8, 1> b = control_points[segment];
  const int n = static_cast<int>(b.size()) - 1;
  if (q > n) return 0.0;
  const double T = durations[segment];
  const double s = tau / T;
  // d^q/ds^q of a degree-n Bernstein polynomial: the degree n - q one of the
  // q-th differences times n!/(n-q)!.
  for (int l = 0; l < q; ++l) {
    for (int j = 0; j < n - l; ++j) b(j) = (n - l) * (b(j + 1) - b(j));
  }
  // de Casteljau.
  for (int m = n - q; m > 0; --m) {
    for (int j = 0; j < m; ++j) b(j) = (1.0 - s) * b(j) + s * b(j + 1);
  }
  return b(0) * std::pow(T, -q);
}

double PiecewisePolynomial::derivative(double t, int q) const {
  if (t < knots.front()) return q == 0 ? derivative(0, 0.0, 0) : 0.0;
  const int last = static_cast<int>(durations.size()) - 1;
  if (t > knots.back()) return q == 0 ? derivative(last, durations[last], 0) : 0.0;
  const int i = segment_at(t);
  return derivative(i, std::clamp(t - knots[i], 0.0, durations[i]), q);
}

// ---------------------------------------------------------------------------
TrajectorySample Trajectory::make_sample(int i, double tau, double t) const {
  TrajectorySample out;
  out.t = t;
  for (int k = 0; k < 3; ++k) {
    out.position(k) = axes_[k].derivative(i, tau, 0);
    out.velocity(k) = axes_[k].derivative(i, tau, 1);
    out.acceleration(k) = axes_[k].derivative(i, tau, 2);
    out.jerk(k) = axes_[k].derivative(i, tau, 3);
    out.snap(k) = axes_[k].derivative(i, tau, 4);
  }
  if (yaw_.durations.empty()) {
    out.yaw = wrap(yaw_hold_);
  } else {
    out.yaw = wrap(yaw_.derivative(t, 0));
    out.yaw_rate = yaw_.derivative(t, 1);
  }
  return out;
}

TrajectorySample Trajectory::sample(double t) const {
  if (segment_count() == 0) throw std::logic_error("Trajectory::sample: empty trajectory (not planned)");
  if (!std::isfinite(t)) throw std::invalid_argument("Trajectory::sample: t is not finite");
  const double t_in = std::clamp(t, 0.0, duration());
  const int i = axes_[0].segment_at(t_in);
  TrajectorySample out = make_sample(i, std::clamp(t_in - axes_[0].knots[i], 0.0, durations_[i]), t_in);
  out.t = t;
  if (t != t_in) {  // at rest at the ends
    out.velocity.setZero();
    out.acceleration.setZero();
    out.jerk.setZero();
    out.snap.setZero();
    out.yaw_rate = 0.0;
  }
  return out;
}

TrajectorySample Trajectory::sample_segment(int i, double tau) const {
  if (i < 0 || i >= segment_count()) {
    throw std::invalid_argument("Trajectory::sample_segment: segment " + std::to_string(i) + " of " +
                                std::to_string(segment_count()));
  }
  if (!(tau >= 0.0 && tau <= durations_[i])) {
    throw std::invalid_argument("Trajectory::sample_segment: tau " + number(tau) + " outside [0, " +
                                number(durations_[i]) + "]");
  }
  return make_sample(i, tau, axes_[0].knots[i] + tau);
}

// ---------------------------------------------------------------------------
Trajectory plan_min_snap(const MinSnapProblem& problem) {
  validate(problem);
  const std::vector<Waypoint>& w = problem.waypoints;
  const int M = static_cast<int>(w.size()) - 1;

  std::vector<double> T = problem.segment_durations;
  if (T.empty()) {
    for (int i = 0; i < M; ++i) T.push_back(trapezoid_time((w[i + 1].position - w[i].position).norm(), *problem.limits));
  }

  // Position: minimum snap, the three axes at once (they share R).
  Eigen::MatrixXd values(M + 1, 3);
  for (int j = 0; j <= M; ++j) values.row(j) = w[j].position.transpose();
  const Eigen::MatrixXd d = minimum_derivative(kSnap, T, values);

  Trajectory traj;
  traj.durations_ = T;
  for (int k = 0; k < 3; ++k) {
    traj.axes_[k].set_durations(T);
    for (int i = 0; i < M; ++i) {
      traj.axes_[k].control_points.push_back(bernstein_from_end_derivatives(
          kSnap, T[i], d.col(k).segment(i * kSnap, kSnap), d.col(k).segment((i + 1) * kSnap, kSnap)));
    }
  }

  if (problem.limits) {
    // Scaling every T_i by lambda leaves the control points (and the
    // optimality) as they are and divides velocity by lambda, acceleration
    // by lambda^2: choose lambda so that the binding limit is met exactly.
    double v_peak = 0.0, a_peak = 0.0;
    for (int i = 0; i < M; ++i) {
      auto norm_of = [&](int q) {
        return [&traj, i, q, Ti = T[i]](double s) {
          Eigen::Vector3d v;
          for (int k = 0; k < 3; ++k) v(k) = traj.axes_[k].derivative(i, s * Ti, q);
          return v.norm();
        };
      };
      v_peak = std::max(v_peak, peak(norm_of(1)));
      a_peak = std::max(a_peak, peak(norm_of(2)));
    }
    const double lambda =
        std::max(v_peak / problem.limits->max_speed, std::sqrt(a_peak / problem.limits->max_acceleration));
    for (double& Ti : T) Ti *= lambda;
    traj.durations_ = T;
    for (PiecewisePolynomial& axis : traj.axes_) axis.set_durations(T);
  }

  // Yaw: minimum acceleration through the waypoints that give one, each
  // unwrapped to the shortest turn from the previous.
  std::vector<double> yaw_knot_t, yaw_value;
  for (int j = 0; j <= M; ++j) {
    if (!w[j].yaw) continue;
    const double psi = yaw_value.empty() ? *w[j].yaw : yaw_value.back() + wrap(*w[j].yaw - yaw_value.back());
    yaw_knot_t.push_back(traj.axes_[0].knots[j]);
    yaw_value.push_back(psi);
  }
  traj.yaw_hold_ = yaw_value.empty() ? 0.0 : yaw_value.front();
  if (yaw_value.size() >= 2) {
    std::vector<double> T_yaw;
    for (std::size_t j = 0; j + 1 < yaw_knot_t.size(); ++j) T_yaw.push_back(yaw_knot_t[j + 1] - yaw_knot_t[j]);
    const Eigen::MatrixXd psi = Eigen::Map<const Eigen::VectorXd>(yaw_value.data(), yaw_value.size());
    const Eigen::VectorXd d_yaw = minimum_derivative(kYawAcceleration, T_yaw, psi);
    traj.yaw_.set_durations(T_yaw, yaw_knot_t.front());
    for (std::size_t j = 0; j < T_yaw.size(); ++j) {
      traj.yaw_.control_points.push_back(bernstein_from_end_derivatives(
          kYawAcceleration, T_yaw[j], d_yaw.segment(j * kYawAcceleration, kYawAcceleration),
          d_yaw.segment((j + 1) * kYawAcceleration, kYawAcceleration)));
    }
  }
  return traj;
}

Reference to_reference(const TrajectorySample& s) {
  Reference r;
  r.level = Level::kPosition;
  r.position = s.position;
  r.velocity = s.velocity;
  r.acceleration = s.acceleration;
  r.yaw = s.yaw;
  return r;
}

}  // namespace quadrotor_sim
