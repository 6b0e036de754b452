#include "quadrotor_sim/identification/identification.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "quadrotor_sim/core/aero/aerodynamics.hpp"
#include "quadrotor_sim/core/dynamics/model.hpp"

namespace quadrotor_sim {

using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;

double Estimate::relative_error() const {
  return value != 0.0 ? standard_error / std::abs(value) : std::numeric_limits<double>::infinity();
}

const Estimate& Identification::estimate(const std::string& name) const {
  for (const Estimate& e : estimates) {
    if (e.name == name) return e;
  }
  throw IdentificationError("no estimate named '" + name + "'");
}

namespace {

// ---------------------------------------------------------------------------
// Least squares with standard errors.

struct LeastSquares {
  VectorXd x;   ///< estimate
  VectorXd se;  ///< standard errors (infinite for a column the rows never excite)
  double sigma = 0.0;
};

/// min |A x - b|^2 with the columns scaled to unit norm first (the
/// coefficients differ by orders of magnitude). Covariance sigma^2 (A^T A)^-1
/// with sigma^2 = |r|^2 / (rows - columns) (Gauss-Markov; e.g. Ljung 1999,
/// "System Identification", eq. 7.66 / 9.13).
LeastSquares solve(const MatrixXd& A, const VectorXd& b) {
  const int n = static_cast<int>(A.cols());
  const int m = static_cast<int>(A.rows());
  VectorXd scale(n);
  MatrixXd As = A;
  std::vector<bool> used(n, true);
  for (int j = 0; j < n; ++j) {
    scale(j) = A.col(j).norm();
    if (!(scale(j) > 0.0)) {
      used[j] = false;
      scale(j) = 1.0;
    }
    As.col(j) /= scale(j);
  }
  MatrixXd N = As.transpose() * As;
  for (int j = 0; j < n; ++j) {
    if (!used[j]) {
      N.row(j).setZero();
      N.col(j).setZero();
      N(j, j) = 1.0;
    }
  }
  const Eigen::FullPivLU<MatrixXd> lu(N);
  const MatrixXd N_inv = lu.inverse();
  VectorXd xs = N_inv * (As.transpose() * b);
  for (int j = 0; j < n; ++j) {
    if (!used[j]) xs(j) = 0.0;
  }
  const VectorXd r = As * xs - b;
  const int dof = std::max(1, m - n);
  LeastSquares out;
  out.sigma = std::sqrt(r.squaredNorm() / dof);
  out.x = xs.cwiseQuotient(scale);
  out.se.resize(n);
  for (int j = 0; j < n; ++j) {
    const double var = out.sigma * out.sigma * N_inv(j, j);
    out.se(j) = used[j] && lu.isInvertible() && var >= 0.0 ? std::sqrt(var) / scale(j)
                                                          : std::numeric_limits<double>::infinity();
  }
  return out;
}

MatrixXd stack(const std::vector<VectorXd>& rows, int n) {
  MatrixXd A(static_cast<int>(rows.size()), n);
  for (int i = 0; i < static_cast<int>(rows.size()); ++i) A.row(i) = rows[i].transpose();
  return A;
}

VectorXd to_vector(const std::vector<double>& v) {
  return Eigen::Map<const VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

// ---------------------------------------------------------------------------
// Helpers on the log.

/// Value and first derivative at sample k of the degree-d polynomial fitted
/// by least squares to samples k-M..k+M (fewer at the ends): a local
/// polynomial (Savitzky-Golay) smoother and differentiator, written for
/// uneven spacing (Savitzky and Golay 1964, Anal. Chem. 36(8)).
std::pair<Vector3d, Vector3d> local_polynomial(const std::vector<FlightSample>& s, int k, int M, int d) {
  const int n = static_cast<int>(s.size());
  const int lo = std::max(0, k - M), hi = std::min(n - 1, k + M);
  const int rows = hi - lo + 1;
  const int cols = std::min(d, rows - 1) + 1;
  MatrixXd V(rows, cols);
  MatrixXd Y(rows, 3);
  const double t0 = s[k].t;
  const double scale = std::max(s[hi].t - s[lo].t, 1e-12);
  for (int j = lo; j <= hi; ++j) {
    const double x = (s[j].t - t0) / scale;
    double p = 1.0;
    for (int c = 0; c < cols; ++c, p *= x) V(j - lo, c) = p;
    Y.row(j - lo) = s[j].velocity.transpose();
  }
  const MatrixXd C = (V.transpose() * V).ldlt().solve(V.transpose() * Y);
  const Vector3d value = C.row(0).transpose();
  const Vector3d slope = cols > 1 ? Vector3d(C.row(1).transpose() / scale) : Vector3d::Zero();
  return {value, slope};
}

/// The interval spacing most samples share.
double median_spacing(const std::vector<FlightSample>& s) {
  std::vector<double> h;
  for (std::size_t k = 0; k + 1 < s.size(); ++k) h.push_back(s[k + 1].t - s[k].t);
  std::nth_element(h.begin(), h.begin() + h.size() / 2, h.end());
  return h[h.size() / 2];
}

/// The integrals over [0, h] of Omega and Omega^2 for the first-order lag
/// Omega(s) = c + (Omega_0 - c) e^{-s/tau} (model.cpp's motor, the command c
/// held): int Omega = c h + d tau (1 - E), int Omega^2 = c^2 h + 2 c d tau
/// (1 - E) + d^2 tau / 2 (1 - E^2), d = Omega_0 - c, E = e^{-h/tau}.
void lag_integrals(double Omega_0, double c, double h, double tau_up, double tau_down, double& I1, double& I2) {
  const double d = Omega_0 - c;
  const double tau = c >= Omega_0 ? tau_up : tau_down;
  const double E = std::exp(-h / tau);
  I1 = c * h + d * tau * (1.0 - E);
  I2 = c * c * h + 2.0 * c * d * tau * (1.0 - E) + 0.5 * d * d * tau * (1.0 - E * E);
}

struct Geometry {
  std::vector<Vector3d> r;  ///< r_i
  std::vector<double> s;    ///< s_i
  AeroModel ground;         ///< for the ground-effect ratio only
  bool ground_effect = false;
  explicit Geometry(const Airframe& a)
      : ground(a, true), ground_effect(a.aerodynamics.rotor_radius > 0.0 && a.ground_enabled) {
    for (const RotorGeometry& g : a.rotors) {
      r.push_back(g.position);
      s.push_back(spin_sign(g.spin));
    }
  }
  /// The Cheeseman-Bennett ratio of rotor i (1 without ground effect) with
  /// the centre of mass at height z above the ground.
  double ratio(int i, const Eigen::Matrix3d& R, double z) const {
    return ground_effect ? ground.ground_effect_ratio(z + R.row(2).dot(r[i])) : 1.0;
  }
};

Estimate make(const std::string& name, const std::string& key, const std::string& unit, double prior,
              double value, double se, double max_relative) {
  Estimate e{name, key, unit, prior, value, se, false};
  e.excited = value > 0.0 && std::isfinite(se) && se <= max_relative * value;
  return e;
}

void set_coefficient(Airframe& a, const Estimate& e) {
  if (!e.excited) return;
  const double v = e.value;
  if (e.name == "k_f") a.thrust_coefficient = v;
  if (e.name == "k_m") a.torque_coefficient = v;
  if (e.name == "tau_up") a.time_constant = v;
  if (e.name == "tau_down") a.time_constant_down = v;
  if (e.name == "k_h") a.aerodynamics.translational_lift = v;
  if (e.name == "k_flap") a.aerodynamics.flapping = v;
  if (e.name == "k_dx") a.aerodynamics.rotor_drag.x() = v;
  if (e.name == "k_dy") a.aerodynamics.rotor_drag.y() = v;
  if (e.name == "k_z") a.aerodynamics.rotor_drag.z() = v;
  if (e.name == "c_Dx") a.aerodynamics.parasitic_drag.x() = v;
  if (e.name == "c_Dy") a.aerodynamics.parasitic_drag.y() = v;
  if (e.name == "c_Dz") a.aerodynamics.parasitic_drag.z() = v;
}

}  // namespace

// ---------------------------------------------------------------------------

Identification identify(const FlightLog& log, const Airframe& prior, const IdentifyOptions& options) {
  const std::vector<FlightSample>& s = log.samples;
  const int n_rotors = prior.rotor_count();
  const int n = static_cast<int>(s.size());
  const int min_samples = 2 * options.derivative_half_window + 20;
  if (n < min_samples) {
    throw IdentificationError("the log has " + std::to_string(n) + " samples; at least " +
                              std::to_string(min_samples) + " are needed");
  }
  for (int k = 0; k < n; ++k) {
    if (s[k].rotor_speeds.size() != n_rotors || s[k].command.size() != n_rotors) {
      throw IdentificationError("sample " + std::to_string(k) + " has " + std::to_string(s[k].rotor_speeds.size()) +
                                " rotor speeds and " + std::to_string(s[k].command.size()) +
                                " commands; the airframe has " + std::to_string(n_rotors) + " rotors");
    }
    if (k > 0 && !(s[k].t > s[k - 1].t)) {
      throw IdentificationError("sample " + std::to_string(k) + ": time does not increase");
    }
  }
  const Geometry geo(prior);
  const double m = prior.mass;
  const double g = prior.gravity;
  const double h_med = median_spacing(s);
  auto airborne = [&](const FlightSample& x) {
    return !prior.ground_enabled || x.position.z() - prior.ground_height >= options.min_height;
  };
  const double rel = options.max_relative_error;
  Identification fit;
  fit.airframe = prior;
  Airframe& a = fit.airframe;

  // --- Motor time constants. For a command c held over [t_k, t_k + h] the
  // lag Omega_dot = (c - Omega) / tau gives exactly Omega_{k+1} - Omega_k =
  // (1 - e^{-h/tau}) (c - Omega_k) (model.cpp; tau the spin-up constant when
  // c > Omega_k, the spin-down one below it). A fit through the origin of
  // a = 1 - e^{-h/tau} on each side; tau = -h / ln(1 - a), its standard
  // error by the derivative dtau/da = -h / ((1 - a) ln(1 - a)^2).
  const double tau_prior[2] = {prior.time_constant,
                               prior.time_constant_down > 0.0 ? prior.time_constant_down : prior.time_constant};
  const char* const tau_name[2] = {"tau_up", "tau_down"};
  const char* const tau_key[2] = {"rotors.time_constant", "rotors.time_constant_down"};
  for (int side = 0; side < 2; ++side) {
    double see = 0.0, sed = 0.0, sdd = 0.0;
    int rows = 0;
    for (int k = 0; k + 1 < n; ++k) {
      if (std::abs(s[k + 1].t - s[k].t - h_med) > 1e-3 * h_med) continue;
      for (int i = 0; i < n_rotors; ++i) {
        const double c = std::clamp(s[k].command(i), prior.min_speed, prior.max_speed);
        const double e = c - s[k].rotor_speeds(i);
        if (std::abs(e) < 1e-3 * prior.max_speed || (side == 0) != (e > 0.0)) continue;
        const double d = s[k + 1].rotor_speeds(i) - s[k].rotor_speeds(i);
        see += e * e;
        sed += e * d;
        sdd += d * d;
        ++rows;
      }
    }
    double tau = 0.0, se = std::numeric_limits<double>::infinity();
    if (rows >= 2 && see > 0.0) {
      const double alpha = sed / see;
      const double rss = std::max(0.0, sdd - alpha * sed);
      const double se_alpha = std::sqrt(rss / (rows - 1) / see);
      if (alpha > 0.0 && alpha < 1.0) {
        const double L = std::log(1.0 - alpha);
        tau = -h_med / L;
        se = se_alpha * h_med / ((1.0 - alpha) * L * L);
      }
    }
    fit.motor_rows += rows;
    fit.estimates.push_back(make(tau_name[side], tau_key[side], "s", tau_prior[side], tau, se, rel));
    set_coefficient(a, fit.estimates.back());
  }
  if (a.time_constant_down == 0.0 && fit.estimate("tau_down").excited) {
    a.time_constant_down = fit.estimate("tau_down").value;
  }

  // --- Forces. The body-frame translation of model.cpp, m f = F with f the
  // specific force (aerodynamics.cpp for F_aero, per rotor i at hub air
  // speed v_i = v + omega x r_i, ground ratio rho_i, no wind):
  //   m f + d .* v + e .* |v| .* v =
  //     e_z sum_i rho_i (k_f Omega_i^2 + k_h (v_ix^2 + v_iy^2))
  //     - sum_i Omega_i diag(k_dx, k_dy, k_z) v_i - |v| diag(c_D) v,
  // linear in (k_f, k_h, k_dx, k_dy, k_z, c_Dx, c_Dy, c_Dz). f from the IMU
  // where the log has one, else f = v_dot + omega x v + g R^T e_z with v_dot
  // from the local polynomial fit.
  constexpr int kF = 8;
  std::vector<VectorXd> force_rows;
  std::vector<double> force_rhs;
  fit.force_from_imu = true;
  for (const FlightSample& x : s) fit.force_from_imu = fit.force_from_imu && x.has_specific_force;
  for (int k = 0; k < n; ++k) {
    const FlightSample& x = s[k];
    if (!airborne(x)) continue;
    const Eigen::Matrix3d R = x.attitude.toRotationMatrix();
    const Vector3d& v = x.velocity;
    const Vector3d& w = x.body_rates;
    Vector3d f;
    if (fit.force_from_imu) {
      f = x.specific_force;
    } else {
      if (k < options.derivative_half_window || k + options.derivative_half_window >= n) continue;
      const auto [value, v_dot] = local_polynomial(s, k, options.derivative_half_window, options.derivative_degree);
      (void)value;
      f = v_dot + w.cross(v) + g * R.row(2).transpose();
    }
    const double z = x.position.z() - prior.ground_height;
    VectorXd rx = VectorXd::Zero(kF), ry = VectorXd::Zero(kF), rz = VectorXd::Zero(kF);
    for (int i = 0; i < n_rotors; ++i) {
      const Vector3d v_i = v + w.cross(geo.r[i]);
      const double Omega_i = x.rotor_speeds(i);
      const double rho_i = geo.ratio(i, R, z);
      rz(0) += rho_i * Omega_i * Omega_i;
      rz(1) += rho_i * (v_i.x() * v_i.x() + v_i.y() * v_i.y());
      rx(2) -= Omega_i * v_i.x();
      ry(3) -= Omega_i * v_i.y();
      rz(4) -= Omega_i * v_i.z();
    }
    const double speed = v.norm();
    rx(5) = -speed * v.x();
    ry(6) = -speed * v.y();
    rz(7) = -speed * v.z();
    const Vector3d y = m * f + prior.drag_linear.cwiseProduct(v) +
                       prior.drag_quadratic.cwiseProduct(v.cwiseAbs().cwiseProduct(v));
    force_rows.push_back(rx);
    force_rhs.push_back(y.x());
    force_rows.push_back(ry);
    force_rhs.push_back(y.y());
    force_rows.push_back(rz);
    force_rhs.push_back(y.z());
  }
  fit.force_rows = static_cast<int>(force_rows.size());
  if (fit.force_rows < 3 * 20) {
    throw IdentificationError("only " + std::to_string(fit.force_rows / 3) + " samples of the log are at least " +
                              std::to_string(options.min_height) + " m above the ground; at least 20 are needed");
  }
  const LeastSquares F = solve(stack(force_rows, kF), to_vector(force_rhs));
  const Aerodynamics& pa = prior.aerodynamics;
  const struct {
    const char *name, *key, *unit;
    double prior;
  } force_terms[kF] = {
      {"k_f", "rotors.thrust_coefficient", "N/(rad/s)^2", prior.thrust_coefficient},
      {"k_h", "aerodynamics.translational_lift", "N/(m/s)^2", pa.translational_lift},
      {"k_dx", "aerodynamics.rotor_drag[0]", "N/((m/s)(rad/s))", pa.rotor_drag.x()},
      {"k_dy", "aerodynamics.rotor_drag[1]", "N/((m/s)(rad/s))", pa.rotor_drag.y()},
      {"k_z", "aerodynamics.rotor_drag[2]", "N/((m/s)(rad/s))", pa.rotor_drag.z()},
      {"c_Dx", "aerodynamics.parasitic_drag[0]", "N/(m/s)^2", pa.parasitic_drag.x()},
      {"c_Dy", "aerodynamics.parasitic_drag[1]", "N/(m/s)^2", pa.parasitic_drag.y()},
      {"c_Dz", "aerodynamics.parasitic_drag[2]", "N/(m/s)^2", pa.parasitic_drag.z()},
  };
  for (int j = 0; j < kF; ++j) {
    fit.estimates.push_back(make(force_terms[j].name, force_terms[j].key, force_terms[j].unit, force_terms[j].prior,
                                 F.x(j), F.se(j), rel));
    set_coefficient(a, fit.estimates.back());
  }

  // --- Torques, integrated over windows of W sample intervals so that the
  // rotors' fast lag and the impulsive spin-up torque enter exactly:
  //   J (omega(t_b) - omega(t_a)) + int omega x (J omega + h_r) dt
  //     + J_r sum_i s_i (Omega_i(t_b) - Omega_i(t_a)) e_z   [spin-up torque on]
  //     - sum_i r_i x int F_i dt
  //   = -k_m e_z sum_i s_i int Omega_i^2 dt + k_flap sum_i int Omega_i (v_iy, -v_ix, 0) dt
  // (model.cpp: J omega_dot = -omega x (J omega + h_r) + tau; aerodynamics.cpp:
  // F_i = e_z rho_i (k_f Omega_i^2 + k_h (v_ix^2 + v_iy^2)) - Omega_i K v_i
  // with the force fit's coefficients). The integrals of Omega_i and
  // Omega_i^2 over each interval follow the fitted lag exactly
  // (lag_integrals); v, omega and the gyroscopic term by the trapezoid rule.
  const Eigen::Matrix3d& J = prior.inertia;
  const double J_r = prior.rotor_inertia;
  const double tau_up = a.time_constant;
  const double tau_down = a.time_constant_down > 0.0 ? a.time_constant_down : a.time_constant;
  const Vector3d K = a.aerodynamics.rotor_drag;
  const double k_f = a.thrust_coefficient, k_h = a.aerodynamics.translational_lift;
  auto gyroscopic = [&](const FlightSample& x) {
    double Omega_r = 0.0;
    for (int i = 0; i < n_rotors; ++i) Omega_r += geo.s[i] * x.rotor_speeds(i);
    const Vector3d h_r(0.0, 0.0, J_r * Omega_r);
    return Vector3d(x.body_rates.cross(J * x.body_rates + h_r));
  };
  const int W = std::max(1, options.torque_window);
  std::vector<VectorXd> torque_rows;
  std::vector<double> torque_rhs;
  for (int k0 = 0; k0 + W < n;) {
    bool usable = true;
    for (int k = k0; k <= k0 + W; ++k) usable = usable && airborne(s[k]);
    if (!usable) {
      ++k0;
      continue;
    }
    Vector3d lhs = J * (s[k0 + W].body_rates - s[k0].body_rates);
    if (prior.spin_up_torque && J_r > 0.0) {
      for (int i = 0; i < n_rotors; ++i) {
        lhs.z() += J_r * geo.s[i] * (s[k0 + W].rotor_speeds(i) - s[k0].rotor_speeds(i));
      }
    }
    Vector3d phi_m = Vector3d::Zero(), phi_flap = Vector3d::Zero();
    for (int k = k0; k < k0 + W; ++k) {
      const FlightSample &x0 = s[k], &x1 = s[k + 1];
      const double h = x1.t - x0.t;
      lhs += 0.5 * h * (gyroscopic(x0) + gyroscopic(x1));
      const Vector3d v = 0.5 * (x0.velocity + x1.velocity);
      const Vector3d w = 0.5 * (x0.body_rates + x1.body_rates);
      const Eigen::Matrix3d R = x0.attitude.slerp(0.5, x1.attitude).toRotationMatrix();
      const double z = 0.5 * (x0.position.z() + x1.position.z()) - prior.ground_height;
      for (int i = 0; i < n_rotors; ++i) {
        double I1 = 0.0, I2 = 0.0;
        const double c = std::clamp(x0.command(i), prior.min_speed, prior.max_speed);
        lag_integrals(x0.rotor_speeds(i), c, h, tau_up, tau_down, I1, I2);
        const Vector3d v_i = v + w.cross(geo.r[i]);
        const double rho_i = geo.ratio(i, R, z);
        Vector3d F_i = -I1 * K.cwiseProduct(v_i);
        F_i.z() += rho_i * (k_f * I2 + k_h * (v_i.x() * v_i.x() + v_i.y() * v_i.y()) * h);
        lhs -= geo.r[i].cross(F_i);
        phi_m.z() -= geo.s[i] * I2;
        phi_flap += I1 * Vector3d(v_i.y(), -v_i.x(), 0.0);
      }
    }
    for (int axis = 0; axis < 3; ++axis) {
      VectorXd row(2);
      row << phi_m(axis), phi_flap(axis);
      torque_rows.push_back(row);
      torque_rhs.push_back(lhs(axis));
    }
    k0 += W;
  }
  fit.torque_rows = static_cast<int>(torque_rows.size());
  if (fit.torque_rows < 3 * 10) {
    throw IdentificationError("only " + std::to_string(fit.torque_rows / 3) + " windows of " + std::to_string(W) +
                              " airborne sample intervals in the log; at least 10 are needed");
  }
  const LeastSquares M = solve(stack(torque_rows, 2), to_vector(torque_rhs));
  fit.estimates.push_back(make("k_m", "rotors.torque_coefficient", "N m/(rad/s)^2", prior.torque_coefficient,
                               M.x(0), M.se(0), rel));
  set_coefficient(a, fit.estimates.back());
  fit.estimates.push_back(make("k_flap", "aerodynamics.flapping", "N m/((m/s)(rad/s))", pa.flapping, M.x(1),
                               M.se(1), rel));
  set_coefficient(a, fit.estimates.back());
  validate_airframe(a);
  return fit;
}


}  // namespace quadrotor_sim
