#pragma once
// Dynamical inverse kinematics of a human from inertial sensors (after Rapetti, Tirupachuri,
// Darvish, Dafarra, Nava, Latella, Pucci, "Model-Based Real-Time Motion Tracking Using
// Dynamical Inverse Kinematics", Algorithms 2020, and the authors' human-dynamics-estimation).
//
// Every update, each link with a valid sensor gets a desired angular velocity: the measured
// one plus a correction of the orientation error,
//     omega*_F = R_IS omega_S + K_R log(R_IS R_IF^T),
// and, where the sensor also measures its position, a desired linear velocity
//     v*_F = K_p (p_IS - p_IF).
// Each foot in contact keeps its origin where the contact began,
//     v*_C = K_c (p_anchor - p_IC),
// which is how the pelvis position follows from the feet. The velocity nu_H = [v_IB; omega_IB;
// s_dot] (mixed representation) is the damped weighted least-squares solution of
//     min sum_k w_k |J_k nu - v*_k|^2 + lambda^2 |nu|^2
// subject to the joint bounds  max(-v_max, (s_min - s)/dt) <= s_dot <= min(v_max, (s_max - s)/dt),
// solved by a small primal active set over the bounds (each iteration one fixed-size
// Cholesky factorisation). nu_H is integrated to q_H (explicit Euler): an update first
// advances q_H by dt with the previous nu_H, so configuration() and velocity() both belong
// to the time of the sample just processed. The damping lambda keeps the
// solve bounded near singular postures (aligned axes of a 3-DoF joint) and gives the
// unobserved directions (e.g. links whose sensors dropped out) zero velocity.
//
// The sensor frames are model frames: the sensor's orientation is that frame's orientation
// (calibrate the mounting before, e.g. with the suit's N-pose, or add the site to the model).
//
// Storage is fixed (template sizes); update() does not allocate and does not throw.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <string_view>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ergolift/contract/model_lookup.hpp"
#include "ergolift/perception/recording.hpp"
#include "ergolift/rbd/forward_kinematics.hpp"
#include "ergolift/rbd/jacobian.hpp"
#include "ergolift/rbd/types.hpp"

namespace ergolift::perception {

struct DynamicalIkParameters {
  double orientation_gain = 10.0;   // K_R (1/s)
  double position_gain = 5.0;       // K_p (1/s), sensors that measure their position
  double contact_gain = 10.0;       // K_c (1/s), feet in contact
  double orientation_weight = 1.0;  // w of each orientation task (per sensor)
  double position_weight = 1.0;
  double contact_weight = 10.0;
  double damping = 1e-3;            // lambda (in units of the task rows; lambda^2 is added)
  bool velocity_limits = false;     // also bound |s_dot| by the model's velocity limits
  int max_active_set_iterations = 10;
};

enum class IkStatus : std::uint8_t {
  ok = 0,
  no_valid_sensor = 1,    // nothing measured: the state is held (zero velocity)
  bad_time_step = 2,      // dt not positive and finite: nothing done
  not_converged = 3,      // the active set did not settle; the bounded clamp was applied
};

struct IkResult {
  IkStatus status = IkStatus::ok;
  double residual = 0.0;        // sqrt(sum_k w_k |J_k nu - v*_k|^2) of the solution
  int sensors_used = 0;
  int contacts_used = 0;
  int active_bounds = 0;        // joints whose velocity bound is active
  int iterations = 0;           // active-set iterations (Cholesky factorisations)
};

template <class Model, int MaxSensors = 32, int MaxContacts = 4>
class DynamicalIk {
 public:
  static constexpr int nv = Model::nv;
  static constexpr int nj = Model::n_joints;
  static constexpr int kBase = Model::floating_base ? 6 : 0;
  using Configuration = rbd::Configuration<Model>;
  using Velocity = rbd::Velocity<Model>;
  using Workspace = rbd::Workspace<Model>;
  using Jacobian = rbd::FrameJacobian<Model>;
  using Matrix = Eigen::Matrix<double, nv, nv>;

  explicit DynamicalIk(const DynamicalIkParameters& parameters = {}) noexcept
      : parameters_(parameters) {
    reset(Configuration{});
  }

  // Setup. Sensor k of update()'s span is attached to the k-th frame added here; contact c
  // is bit c of update()'s contact mask. False if the frame is unknown or the list is full.
  bool add_sensor(int frame) noexcept {
    if (frame < 0 || frame >= Model::n_frames || n_sensors_ >= MaxSensors) return false;
    sensor_frame_[n_sensors_++] = frame;
    return true;
  }
  bool add_contact(int frame) noexcept {
    if (frame < 0 || frame >= Model::n_frames || n_contacts_ >= MaxContacts) return false;
    contact_frame_[n_contacts_++] = frame;
    return true;
  }
  [[nodiscard]] int n_sensors() const noexcept { return n_sensors_; }
  [[nodiscard]] int n_contacts() const noexcept { return n_contacts_; }
  [[nodiscard]] int sensor_frame(int k) const noexcept { return sensor_frame_[k]; }
  [[nodiscard]] int contact_frame(int c) const noexcept { return contact_frame_[c]; }
  [[nodiscard]] const DynamicalIkParameters& parameters() const noexcept { return parameters_; }
  void set_parameters(const DynamicalIkParameters& p) noexcept { parameters_ = p; }

  // Starts from q with zero velocity and no contact anchors.
  void reset(const Configuration& q) noexcept {
    q_ = q;
    for (int j = 0; j < nj; ++j)
      q_.s[j] = std::clamp(q_.s[j], Model::joint_limits[j].lower, Model::joint_limits[j].upper);
    nu_.setZero();
    anchored_.fill(false);
    rbd::forward_kinematics<Model>(q_, ws_);
  }

  // One estimator step over the time step dt (s). imus[k] belongs to the k-th sensor;
  // invalid samples are skipped. Bit c of contact_mask: contact c is in contact now.
  IkResult update(double dt, std::span<const ImuSample> imus, std::uint32_t contact_mask) noexcept {
    IkResult result;
    if (!(dt > 0.0) || !std::isfinite(dt)) {
      result.status = IkStatus::bad_time_step;
      return result;
    }
    const DynamicalIkParameters& p = parameters_;
    // The state reaches this sample's time with the velocity solved at the previous one
    // (explicit Euler); then this sample's velocity is solved at that state.
    integrate(dt);
    H_.setZero();
    g_.setZero();
    n_rows_ = 0;

    const int n = std::min<int>(n_sensors_, static_cast<int>(imus.size()));
    for (int k = 0; k < n; ++k) {
      const ImuSample& m = imus[k];
      if (!m.valid) continue;
      const int f = sensor_frame_[k];
      const Eigen::Isometry3d X_IF = rbd::frame_pose<Model>(ws_, f);
      const Eigen::Matrix3d R_IS = m.q_IS.toRotationMatrix();
      const Eigen::AngleAxisd error(R_IS * X_IF.linear().transpose());
      Jacobian& J = J_scratch_;
      rbd::frame_jacobian<Model>(ws_, f, J);
      add_rows(J.template bottomRows<3>(),
               R_IS * m.omega_S + p.orientation_gain * error.angle() * error.axis(), p.orientation_weight);
      if (m.has_position)
        add_rows(J.template topRows<3>(), p.position_gain * (m.p_IS - X_IF.translation()), p.position_weight);
      ++result.sensors_used;
    }
    for (int c = 0; c < n_contacts_; ++c) {
      if (!(contact_mask & (1u << c))) {
        anchored_[c] = false;
        continue;
      }
      const int f = contact_frame_[c];
      const Eigen::Vector3d p_IC = rbd::frame_position<Model>(ws_, f);
      if (!anchored_[c]) {
        anchor_[c] = p_IC;
        anchored_[c] = true;
      }
      Jacobian& J = J_scratch_;
      rbd::frame_jacobian<Model>(ws_, f, J);
      add_rows(J.template topRows<3>(), p.contact_gain * (anchor_[c] - p_IC), p.contact_weight);
      ++result.contacts_used;
    }
    if (result.sensors_used == 0) {
      nu_.setZero();
      result.status = IkStatus::no_valid_sensor;
      return result;
    }
    H_.diagonal().array() += p.damping * p.damping;

    // Velocity bounds of the joints.
    for (int j = 0; j < nj; ++j) {
      const rbd::JointLimits& L = Model::joint_limits[j];
      double lo = (L.lower - q_.s[j]) / dt, hi = (L.upper - q_.s[j]) / dt;
      if (p.velocity_limits && L.velocity > 0.0) {
        lo = std::max(lo, -L.velocity);
        hi = std::min(hi, L.velocity);
      }
      if (lo > hi) lo = hi = 0.5 * (lo + hi);
      lower_[j] = lo;
      upper_[j] = hi;
    }
    result.status = solve_bounded(result);

    // Residual of the tasks at the solution.
    double r2 = 0.0;
    for (int i = 0; i < n_rows_; ++i) {
      const Row& row = rows_[i];
      r2 += row.weight * (*row.J * nu_ - row.target).squaredNorm();
    }
    result.residual = std::sqrt(r2);
    return result;
  }

  [[nodiscard]] const Configuration& configuration() const noexcept { return q_; }
  [[nodiscard]] const Velocity& velocity() const noexcept { return nu_; }
  // Kinematics at configuration() (valid after update() or reset()).
  [[nodiscard]] Workspace& workspace() noexcept { return ws_; }

 private:
  struct Row {
    const Eigen::Matrix<double, 3, nv>* J;
    Eigen::Vector3d target;
    double weight;
  };

  template <class Block>
  void add_rows(const Block& J3, const Eigen::Vector3d& target, double w) noexcept {
    Eigen::Matrix<double, 3, nv>& Jrow = row_jacobian_[n_rows_];
    Jrow = J3;
    H_.noalias() += w * Jrow.transpose() * Jrow;
    g_.noalias() += w * Jrow.transpose() * target;
    rows_[n_rows_] = {&Jrow, target, w};
    ++n_rows_;
  }

  // min 1/2 x^T H x - g^T x subject to the bounds on the joint part of x.
  IkStatus solve_bounded(IkResult& result) noexcept {
    std::array<std::int8_t, nj> fixed{};  // 0 free, -1 at the lower bound, +1 at the upper
    bool settled = false;
    int it = 0;
    for (; it < parameters_.max_active_set_iterations && !settled; ++it) {
      Hm_ = H_;
      rhs_ = g_;
      for (int j = 0; j < nj; ++j) {
        if (!fixed[j]) continue;
        const int c = kBase + j;
        const double v = fixed[j] < 0 ? lower_[j] : upper_[j];
        rhs_.noalias() -= H_.col(c) * v;
      }
      for (int j = 0; j < nj; ++j) {
        if (!fixed[j]) continue;
        const int c = kBase + j;
        Hm_.row(c).setZero();
        Hm_.col(c).setZero();
        Hm_(c, c) = 1.0;
        rhs_[c] = fixed[j] < 0 ? lower_[j] : upper_[j];
      }
      llt_.compute(Hm_);
      nu_ = llt_.solve(rhs_);
      settled = true;
      // Release bounds whose multiplier has the wrong sign, then fix violated ones.
      grad_.noalias() = H_ * nu_ - g_;
      for (int j = 0; j < nj; ++j) {
        const int c = kBase + j;
        if ((fixed[j] < 0 && grad_[c] < 0.0) || (fixed[j] > 0 && grad_[c] > 0.0)) {
          fixed[j] = 0;
          settled = false;
        }
      }
      constexpr double eps = 1e-12;
      for (int j = 0; j < nj; ++j) {
        const int c = kBase + j;
        if (fixed[j]) continue;
        if (nu_[c] < lower_[j] - eps) { fixed[j] = -1; settled = false; }
        else if (nu_[c] > upper_[j] + eps) { fixed[j] = 1; settled = false; }
      }
    }
    result.iterations = it;
    for (int j = 0; j < nj; ++j) {
      const int c = kBase + j;
      nu_[c] = std::clamp(nu_[c], lower_[j], upper_[j]);
      if (nu_[c] <= lower_[j] || nu_[c] >= upper_[j]) ++result.active_bounds;
    }
    return settled ? IkStatus::ok : IkStatus::not_converged;
  }

  void integrate(double dt) noexcept {
    for (int j = 0; j < nj; ++j)
      q_.s[j] = std::clamp(q_.s[j] + dt * nu_[kBase + j], Model::joint_limits[j].lower,
                           Model::joint_limits[j].upper);
    if constexpr (Model::floating_base) {
      q_.p_IB += dt * nu_.template head<3>();
      const Eigen::Vector3d w = dt * nu_.template segment<3>(3);
      const double angle = w.norm();
      if (angle > 0.0) {
        Eigen::Quaterniond q(Eigen::AngleAxisd(angle, w / angle) * q_.R_IB);
        q.normalize();
        q_.R_IB = q.toRotationMatrix();
      }
    }
    rbd::forward_kinematics<Model>(q_, ws_);
  }

  DynamicalIkParameters parameters_;
  std::array<int, MaxSensors> sensor_frame_{};
  std::array<int, MaxContacts> contact_frame_{};
  int n_sensors_ = 0;
  int n_contacts_ = 0;
  std::array<bool, MaxContacts> anchored_{};
  std::array<Eigen::Vector3d, MaxContacts> anchor_{};

  Configuration q_;
  Velocity nu_;
  Workspace ws_;
  Jacobian J_scratch_;
  static constexpr int kMaxRows = 2 * MaxSensors + MaxContacts;
  std::array<Eigen::Matrix<double, 3, nv>, kMaxRows> row_jacobian_;
  std::array<Row, kMaxRows> rows_{};
  int n_rows_ = 0;
  Matrix H_, Hm_;
  Velocity g_, rhs_, grad_;
  std::array<double, nj> lower_{}, upper_{};
  Eigen::LLT<Matrix> llt_;
};

}  // namespace ergolift::perception
