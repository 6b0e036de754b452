#include "quadrotor_sim/core/dynamics/model.hpp"

#include <Eigen/LU>
#include <cassert>
#include <cmath>
#include <sstream>
#include <type_traits>

#include "quadrotor_sim/core/dynamics/integrator.hpp"
#include "core/dynamics/state_sums.hpp"
#include "core/aero/aero_wrench.hpp"

namespace quadrotor_sim {

namespace {

/// Omega limited to [lo, hi], in the storage `Rotors`.
template <typename Rotors, typename Derived>
Rotors clamped(const Eigen::MatrixBase<Derived>& Omega, double lo, double hi) {
  return Eigen::Map<const Rotors>(Omega.derived().data(), Omega.size()).cwiseMax(lo).cwiseMin(hi);
}

/// Below this a rotor has stopped (rad/s). The lag's exponential decay
/// towards a zero command, in floating point, would go on into the
/// subnormal numbers (about 9 s after the command on hummingbird_x) and
/// stay at the smallest ones, and every operation on a subnormal is many
/// times slower on x86. 1e-100 keeps Omega^2 times any coefficient normal
/// (Omega^2 >= 1e-200); a thrust of k_f Omega^2 ~ 1e-205 N is nothing.
constexpr double kStoppedRotorSpeed = 1e-100;

/// Rotor speeds nearer zero than kStoppedRotorSpeed set to zero.
template <typename Rotors>
[[gnu::always_inline]] inline Rotors stopped_at_zero(const Rotors& Omega) {
  return (Omega.array().abs() < kStoppedRotorSpeed).select(0.0, Omega.array()).matrix();
}

}  // namespace

Model::Model(Airframe airframe, ModelOptions options)
    : airframe_(std::move(airframe)),
      options_(options),
      allocation_(airframe_),
      aero_(airframe_, airframe_.ground_enabled) {
  assert(airframe_.mass > 0.0 && "mass must be positive");
  J_ = airframe_.inertia;
  J_inv_ = J_.inverse();
  assert(J_inv_.allFinite() && "inertia must be invertible");
  spin_.resize(airframe_.rotor_count());
  for (int i = 0; i < airframe_.rotor_count(); ++i) spin_(i) = spin_sign(airframe_.rotors[i].spin);
  efficiency_ = RotorVector::Ones(airframe_.rotor_count());
  diagonal_inertia_ = J_.isDiagonal(0.0);
  has_drag_ = !airframe_.drag_linear.isZero(0.0) || !airframe_.drag_quadratic.isZero(0.0);
  asymmetric_motor_ = airframe_.time_constant_down > 0.0;
  inv_tau_up_ = 1.0 / airframe_.time_constant;
  inv_tau_down_ = 1.0 / (asymmetric_motor_ ? airframe_.time_constant_down : airframe_.time_constant);
  spin_up_torque_ = airframe_.spin_up_torque && airframe_.rotor_inertia > 0.0;
  extended_ = any_extended_term();
}

Wrench Model::rotor_wrench(const RotorVector& Omega) const {
  return allocation_.wrench(Omega.array().square().cwiseProduct(efficiency_.array()).matrix());
}

double Model::rotor_power(const RotorVector& Omega) const {
  // P_mech = sum_i eta_i k_m Omega_i^2 |Omega_i|: torque times speed.
  return airframe_.torque_coefficient *
         efficiency_.dot(Omega.array().square().cwiseProduct(Omega.array().abs()).matrix());
}

void Model::set_rotor_efficiency(int rotor, double efficiency) {
  assert(rotor >= 0 && rotor < airframe_.rotor_count() && "rotor index");
  assert(efficiency >= 0.0 && efficiency <= 1.0 && "efficiency in [0, 1]");
  efficiency_(rotor) = efficiency;
}

RotorVector Model::clamp_speeds(const RotorVector& Omega) const {
  return clamped<RotorVector>(Omega, airframe_.min_speed, airframe_.max_speed);
}

// Inlined into the stages, as the aerodynamic wrench is.
template <typename Rotors>
[[gnu::always_inline]] inline Eigen::Vector3d Model::body_force(const Eigen::Matrix3d& R, const Eigen::Vector3d& v,
                                                                double T, const StageInput<Rotors>& u) const {
  const auto Rt = R.transpose();
  Eigen::Vector3d F(0.0, 0.0, T);  // F_thrust along body +z
  if (has_drag_) {
    // Drag against the air: v_air = v - R^T wind (body frame), linear and
    // quadratic per body axis, F_drag = -d v_air - e |v_air| v_air
    // (seed 002 "-d/m u" terms, extended by the quadratic part).
    const Eigen::Vector3d v_air = v - Rt * u.in.wind;
    F -= airframe_.drag_linear.cwiseProduct(v_air) +
         airframe_.drag_quadratic.cwiseProduct(v_air.cwiseAbs().cwiseProduct(v_air));
  }
  if (u.external_force) F += Rt * u.in.external_force;
  return F;
}

template <typename Rotors>
BodyWrench Model::aero_wrench(const BasicState<Rotors>& x, const Eigen::Matrix3d& R,
                              const StageInput<Rotors>& u) const {
  // Body air speed v_a = R^T (v_world - wind) = v - R^T wind (Kai et al.
  // 2017; RotorPy), the centre of mass at height z above the ground plane.
  const Eigen::Vector3d v_a = u.wind ? Eigen::Vector3d(x.velocity - R.transpose() * u.in.wind) : x.velocity;
  const double z = x.position.z() - airframe_.ground_height;
  // The world's up axis in the body frame, scaled by |q|^2 of the stage's
  // quaternion as it is, so that the ground effect divides once and does not
  // wait for the rotation's square root and division; R's third row for the
  // Euler model.
  double n_up = 1.0;
  const Eigen::Vector3d up_n = options_.attitude_model == AttitudeModel::kEuler
                                   ? Eigen::Vector3d(R.row(2).transpose())
                                   : scaled_up_axis(x.attitude, n_up);
  return aero_.wrench<Rotors::RowsAtCompileTime>(up_n, n_up, v_a, x.body_rates, z, x.rotor_speeds.data(),
                                                 efficiency_.data());
}

Eigen::Vector3d Model::specific_force(const State& x, const Input& in) const {
  const StageInput<RotorVector> u(in, in.rotor_speed_commands);
  const Eigen::Matrix3d R = x.attitude.normalized().toRotationMatrix();
  Eigen::Vector3d F = body_force(R, x.velocity, rotor_wrench(x.rotor_speeds).thrust, u);
  if (aero_.active()) F += aero_wrench(x, R, u).force;
  return F / airframe_.mass;
}

State Model::derivative(const State& x, const Input& in) const {
  State dx;
  derivative(x, StageInput<RotorVector>(in, in.rotor_speed_commands), dx);
  return dx;
}

// Flattened: every call in a stage is inlined into it. With the wrench's
// copies for planar hubs and for every term on, GCC's size limits left
// Eigen's rotation matrix and cross products as calls, and spilled around
// them.
template <typename Rotors, bool Extended>
[[gnu::flatten]] void Model::derivative_as(const BasicState<Rotors>& x, const StageInput<Rotors>& u,
                          BasicState<Rotors>& dx) const {
  // The terms that only the extended path has (Extended false: none of them
  // is compiled in, and extended_ is false).
  const bool aero_on = Extended && aero_.active();
  const bool asymmetric_motor = Extended && asymmetric_motor_;
  const bool spin_up_torque = Extended && spin_up_torque_;
  const double m = airframe_.mass;
  const double g = airframe_.gravity;
  const double tau_m = airframe_.time_constant;
  const double J_r = airframe_.rotor_inertia;
  const Eigen::Vector3d& v = x.velocity;       // (u, v, w)
  const Eigen::Vector3d& omega = x.body_rates;  // (p, q, r)
  const Rotors& Omega = x.rotor_speeds;
  const int n = static_cast<int>(Omega.size());
  // The rotors' constants in the stepped storage: eta_i, s_i and A.
  const Eigen::Map<const Rotors> eta(efficiency_.data(), n);
  const Eigen::Map<const Rotors> s(spin_.data(), n);
  const double* const A = allocation_.matrix().data();  // 4 x n, column i rotor i's

  // Rotation body -> world. RK4 stages carry slightly non-unit quaternions.
  const bool euler_model = options_.attitude_model == AttitudeModel::kEuler;
  const Eigen::Matrix3d R =
      euler_model ? rotation_from_euler({x.euler.x(), x.euler.y(), x.euler.z()})
                  : x.attitude.normalized().toRotationMatrix();
  const auto Rt = R.transpose();

  // [T, tau]^T = A (eta Omega^2)                (rotor_wrench; eta_i = 1 unless failing)
  // Column by column, in the order of Eigen's unrolled product for 4, 6 and
  // 8 rotors (the columns scaled and added from the first): a Map of A in
  // the product was copied member by member into its evaluator, about 24
  // instructions a stage.
  assert(n > 0 && "an airframe has rotors");
  const Rotors w = (Omega.array().square() * eta.array()).matrix();
  Eigen::Vector4d wrench = Eigen::Map<const Eigen::Vector4d>(A) * w(0);
  for (int i = 1; i < n; ++i) wrench += Eigen::Map<const Eigen::Vector4d>(A + 4 * i) * w(i);
  const double T = wrench(0);
  // Omega_r = sum_i s_i Omega_i                   (seed 003 M_G, s_i from each spin)
  const double Omega_r = s.dot(Omega);
  if (asymmetric_motor) {
    // Omega_dot_i = (Omega_cmd,i - Omega_i) / tau_i, tau_i = tau_m while the
    // rotor speeds up and tau_down while it slows down (the two constants of
    // the RotorS and PX4 motor models). Without a branch: max(e, 0) / tau_m
    // + min(e, 0) / tau_down, one of the two products zero.
    const auto e = (u.Omega_cmd - Omega).array();
    dx.rotor_speeds = (e.max(0.0) * inv_tau_up_ + e.min(0.0) * inv_tau_down_).matrix();
  } else {
    // Omega_dot = (Omega_cmd - Omega) / tau_m     (motor lag)
    dx.rotor_speeds = (u.Omega_cmd - Omega) / tau_m;
  }
  BodyWrench aero;
  if (aero_on) aero = aero_wrench(x, R, u);

  if (options_.attitude_only) {
    dx.position.setZero();
    dx.velocity.setZero();
  } else {
    // Gravity in the body frame, R^T (0, 0, -g) = -g (third row of R).
    const Eigen::Vector3d g_body = -g * R.row(2).transpose();
    Eigen::Vector3d F = body_force(R, v, T, u);
    if (aero_on) F += aero.force;  // F_aero (core/aero/aerodynamics.hpp)
    // m (v_dot + omega x v) = F_thrust + F_drag + R^T F_ext + m R^T g
    // (seed 002 "Body Frame" m v_dot + omega x m v = F; seed 003 eq. with
    // m R^T g, here with z up so g_world = (0, 0, -g)).
    dx.velocity = F / m + g_body - omega.cross(v);
    // p_dot = R v (seed 003 "Kinematics").
    dx.position = R * v;
  }

  // Rotor angular momentum about body z: h_r = J_r Omega_r e_z (seed 003 M_G).
  const Eigen::Vector3d h_r(0.0, 0.0, J_r * Omega_r);
  Eigen::Vector3d tau = wrench.tail<3>();
  if (u.external_torque) tau += Rt * u.in.external_torque;
  if (aero_on) tau += aero.torque;
  if (spin_up_torque) {
    // The rotors' angular momentum J_r sum_i s_i Omega_i e_z changes as they
    // speed up; the motors' reaction on the body is its rate of change,
    // -J_r sum_i s_i Omega_dot_i e_z (seed 003 M_G, differentiated).
    tau.z() -= J_r * s.dot(dx.rotor_speeds);
  }
  // J omega_dot = -omega x J omega + tau - omega x h_r   (seed 001 eq. 11, seed 003 M_G)
  if (diagonal_inertia_) {
    const Eigen::Vector3d J_omega = J_.diagonal().cwiseProduct(omega);
    dx.body_rates = (tau - omega.cross(J_omega + h_r)).cwiseQuotient(J_.diagonal());
  } else {
    dx.body_rates = J_inv_ * (tau - omega.cross(J_ * omega + h_r));
  }

  if (euler_model) {
    // eta_dot = W(eta) omega (seed 001 eq. 1); throws at pitch +-90 deg.
    dx.euler = euler_rate_from_body_rate({x.euler.x(), x.euler.y(), x.euler.z()}, omega);
    dx.attitude.coeffs().setZero();
  } else {
    // q_dot = 1/2 q (x) (0, omega) (seed 001 eq. 7).
    dx.attitude = quaternion_derivative(x.attitude, omega);
    dx.euler.setZero();
  }
}

Simulator::Simulator(Airframe airframe, SimulatorOptions options)
    : model_(std::move(airframe), options.model), options_(options) {
  ground_ = ground_active();
  model_.set_ground_plane(ground_);
  reset(rest_state(Eigen::Vector3d(0.0, 0.0, model_.airframe().ground_height)));
}

bool Simulator::ground_active() const {
  return options_.ground && model_.airframe().ground_enabled && !options_.model.attitude_only;
}

State Simulator::rest_state(const Eigen::Vector3d& position, double psi) const {
  State x;
  x.position = position;
  x.attitude = quaternion_from_heading(psi);
  x.euler = Eigen::Vector3d(0.0, 0.0, psi);
  x.rotor_speeds = RotorVector::Zero(model_.airframe().rotor_count());
  return x;
}

void Simulator::reset(const State& state, double t) {
  set_state(state);
  t0_ = t;
  steps_ = 0;
}

void Simulator::set_state(const State& state) {
  const int n = model_.airframe().rotor_count();
  state_ = state;
  if (state_.rotor_speeds.size() == 0) state_.rotor_speeds = RotorVector::Zero(n);
  assert(state_.rotor_speeds.size() == n && "one rotor speed per rotor");
  state_.rotor_speeds = model_.clamp_speeds(state_.rotor_speeds);
  if (options_.model.attitude_model == AttitudeModel::kEuler) {
    state_.attitude = quaternion_from_euler({state_.euler.x(), state_.euler.y(), state_.euler.z()});
  } else {
    state_.attitude.normalize();
    const Euler e = euler_from_quaternion(state_.attitude);
    state_.euler = Eigen::Vector3d(e.phi, e.theta, e.psi);
  }
  on_ground_ = ground_ && state_.position.z() <= model_.airframe().ground_height;
  if (on_ground_) apply_ground_contact(state_);
  last_error_.clear();
}

template <typename Rotors>
void Simulator::apply_ground_contact(BasicState<Rotors>& x) const {
  // The ground holds the body: no penetration, no bounce, no sliding, no
  // tipping. It settles level at its current heading; it leaves the ground
  // as soon as a free step ends above it (thrust beyond weight).
  const double psi = heading_from_quaternion(x.attitude.normalized());
  x.position.z() = model_.airframe().ground_height;
  x.velocity.setZero();
  x.body_rates.setZero();
  x.attitude = quaternion_from_heading(psi);
  x.euler = Eigen::Vector3d(0.0, 0.0, psi);
}

Eigen::Vector3d Simulator::specific_force(const Input& input) const {
  if (on_ground_) {
    // At rest the ground carries the weight: f = -R^T g_world.
    return state_.attitude.conjugate() * Eigen::Vector3d(0.0, 0.0, model_.airframe().gravity);
  }
  return model_.specific_force(state_, input);
}

StepStatus Simulator::step(const Input& input, double h) {
  // The RK4 stages with the rotor count known at compile time for the
  // common airframes (no loop over a run-time count, no resizing).
  switch (model_.airframe().rotor_count()) {
    case 4:
      return step_as<Eigen::Matrix<double, 4, 1>>(input, h);
    case 6:
      return step_as<Eigen::Matrix<double, 6, 1>>(input, h);
    case 8:
      return step_as<Eigen::Matrix<double, 8, 1>>(input, h);
    default:
      return step_as<RotorVector>(input, h);
  }
}

template <typename Rotors, bool Extended>
StepStatus Simulator::step_as(const Input& input, double h) {
  assert(h > 0.0 && "the step must be positive");
  assert(input.rotor_speed_commands.size() == model_.airframe().rotor_count() &&
         "one command per rotor");
  using X = BasicState<Rotors>;
  const Airframe& a = model_.airframe();
  // Constant over the step: the commands, limited once, and which inputs act.
  const Rotors Omega_cmd = clamped<Rotors>(input.rotor_speed_commands, a.min_speed, a.max_speed);
  const StageInput<Rotors> u(input, Omega_cmd);
  const X x_n(state_);

  // The quaternion model integrates the quaternion alone; its Euler angles
  // stay those of x_n (their derivative is zero).
  const bool euler = model_.options().attitude_model == AttitudeModel::kEuler;
  // The stages' sums and the final one, inlined into the step.
  struct Sum {
    bool euler;
    [[gnu::always_inline]] void operator()(const X& x, const X& k, double step, X& y) const {
      scaled_sum(x, k, step, y, euler);
    }
    [[gnu::always_inline]] void operator()(const X& x, const X& k1, const X& k2, const X& k3, const X& k4,
                                           double step, X& y) const {
      rk4_sum(x, k1, k2, k3, k4, step, y, euler);
    }
  };
  static_assert(std::is_invocable_v<Sum&, const X&, const X&, const X&, const X&, const X&, double, X&>,
                "rk4_step takes the one-pass final sum");
  X next = rk4_storage(x_n);
  try {
    next = rk4_step(
        x_n, time(), h,
        [&](const X& x, double /*t*/) {
          X dx = rk4_storage(x);  // derivative_as writes every member
          model_.derivative_as<Rotors, Extended>(x, u, dx);
          return dx;
        },
        Sum{euler});
  } catch (const SingularAttitudeError& e) {
    last_error_ = std::string(e.what()) + " at t=" + std::to_string(time()) +
                  "; last good state: " + describe(state_);
    return StepStatus::kSingularAttitude;
  }

  if (euler) {
    next.attitude = quaternion_from_euler({next.euler.x(), next.euler.y(), next.euler.z()});
  } else {
    next.attitude.normalize();  // renormalise after each step
    next.euler = x_n.euler;
  }
  // The lag cannot leave [min, max] analytically; keep RK4 round-off inside
  // too. A rotor that has run down to nothing has stopped.
  next.rotor_speeds = stopped_at_zero<Rotors>(clamped<Rotors>(next.rotor_speeds, a.min_speed, a.max_speed));

  if (!next.all_finite()) {
    last_error_ = "non-finite state after the step at t=" + std::to_string(time()) +
                  "; last good state: " + describe(state_);
    return StepStatus::kNonFinite;
  }

  on_ground_ = ground_ && next.position.z() < a.ground_height;
  if (on_ground_) apply_ground_contact(next);

  state_ = State(next);
  if (h != h_) {
    t0_ = time();
    steps_ = 0;
    h_ = h;
  }
  ++steps_;
  return StepStatus::kOk;
}

// The rotor storages Simulator::step uses (and RotorVector for any count),
// each with and without the extended terms.
using Rotors4 = Eigen::Matrix<double, 4, 1>;
using Rotors6 = Eigen::Matrix<double, 6, 1>;
using Rotors8 = Eigen::Matrix<double, 8, 1>;
template void Model::derivative_as<RotorVector, false>(const BasicState<RotorVector>&, const StageInput<RotorVector>&,
                                                     BasicState<RotorVector>&) const;
template void Model::derivative_as<RotorVector, true>(const BasicState<RotorVector>&, const StageInput<RotorVector>&,
                                                    BasicState<RotorVector>&) const;
template void Model::derivative_as<Rotors4, false>(const BasicState<Rotors4>&, const StageInput<Rotors4>&,
                                                 BasicState<Rotors4>&) const;
template void Model::derivative_as<Rotors4, true>(const BasicState<Rotors4>&, const StageInput<Rotors4>&,
                                                BasicState<Rotors4>&) const;
template void Model::derivative_as<Rotors6, false>(const BasicState<Rotors6>&, const StageInput<Rotors6>&,
                                                 BasicState<Rotors6>&) const;
template void Model::derivative_as<Rotors6, true>(const BasicState<Rotors6>&, const StageInput<Rotors6>&,
                                                BasicState<Rotors6>&) const;
template void Model::derivative_as<Rotors8, false>(const BasicState<Rotors8>&, const StageInput<Rotors8>&,
                                                 BasicState<Rotors8>&) const;
template void Model::derivative_as<Rotors8, true>(const BasicState<Rotors8>&, const StageInput<Rotors8>&,
                                                BasicState<Rotors8>&) const;

std::string describe(const State& x) {
  std::ostringstream s;
  const Eigen::IOFormat f(Eigen::StreamPrecision, Eigen::DontAlignCols, ", ", ", ", "", "", "[", "]");
  s << "position " << x.position.format(f) << " velocity " << x.velocity.format(f)
    << " attitude(wxyz) [" << x.attitude.w() << ", " << x.attitude.x() << ", " << x.attitude.y()
    << ", " << x.attitude.z() << "] rates " << x.body_rates.format(f) << " rotors "
    << x.rotor_speeds.transpose().format(f);
  return s.str();
}

}  // namespace quadrotor_sim
