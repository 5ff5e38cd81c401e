#pragma once
// What the inertial suit and the force shoes measure on a simulated person: one
// RecordingFrame (recording.hpp) from the person's configuration q, mixed velocity nu and
// its derivative nu_dot, and the contact wrench of each foot.
//
// The rates and the specific forces are exact, from the kinematics (not finite differences):
//     omega_S = R_IS^T J_w nu,    acc_S = R_IS^T (J_v nu_dot + Jdot_v nu - g),
// so a still sensor reads -g in its own axes (+9.81 along its up). The simulator calls
// measure() at the suit's sample times only (e.g. every 10th 1 ms step); nothing but the
// noise's generator and the gyro biases is kept between calls.
//
// Foot wrenches are [f; tau] at the sole frame's origin (l_sole, r_sole) in inertial axes,
// what the ground applies to the person. Each shoe reports it as two wrenches at its front
// and rear FT sensor origins, in the FT sensors' own axes (the recording format). The shares
// follow the centre of pressure along the line from the rear to the front sensor (a real
// shoe's sensor under the load carries it), clamped to [0, 1], half each without a pressing
// force; either way the two transported back to the sole give the input wrench exactly:
//     w_F = a [R_IF^T f; R_IF^T (tau + (p_C - p_F) x f)],  a_front + a_rear = 1.
//
// Noise, with SyntheticNoise's meaning (synthetic.hpp): orientation multiplied by exp(n),
// gyro + a constant bias per sensor + white noise, accelerometer and wrench white noise.
#include <algorithm>
#include <array>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ergolift/contract/model_lookup.hpp"
#include "ergolift/input_error.hpp"
#include "ergolift/perception/recording.hpp"
#include "ergolift/perception/synthetic.hpp"
#include "ergolift/rbd/forward_kinematics.hpp"
#include "ergolift/rbd/jacobian.hpp"
#include "ergolift/rbd/jdot_nu.hpp"
#include "ergolift/rbd/types.hpp"

namespace ergolift::perception {

template <class Model>
class SuitMeasurement {
  static_assert(Model::floating_base, "the person's suit needs a floating-base model");

 public:
  using Configuration = rbd::Configuration<Model>;
  using Velocity = rbd::Velocity<Model>;

  // The sensors' model frames and the shoes (channel 0 the left foot, 1 the right one);
  // throws InputError naming the first frame the model does not have.
  SuitMeasurement(std::vector<std::string> sensor_frames, std::vector<ShoeChannels> shoes,
                  const SyntheticNoise& noise = {}, const std::string& left_sole = "l_sole",
                  const std::string& right_sole = "r_sole")
      : noise_(noise), rng_(noise.seed) {
    header_.sensor_frames = std::move(sensor_frames);
    header_.shoes = std::move(shoes);
    if (header_.shoes.size() > 2)
      throw InputError("suit measurement: " + std::to_string(header_.shoes.size()) +
                       " shoes, at most two (left, right)");
    for (const auto& name : header_.sensor_frames) sensors_.push_back(frame(name, "sensor"));
    for (const auto& s : header_.shoes) shoe_ft_.push_back({frame(s.front_frame, "shoe"), frame(s.rear_frame, "shoe")});
    soles_ = {frame(left_sole, "sole"), frame(right_sole, "sole")};
    for (std::size_t k = 0; k < sensors_.size(); ++k) bias_.push_back(gauss3(noise_.gyro_bias_sigma));
  }

  // The recording's header (sensor frames and shoes, no frames): what the estimator and the
  // DDS publisher are built from.
  [[nodiscard]] const Recording& header() const noexcept { return header_; }

  // The suit's and the shoes' samples at time t; w_l_sole and w_r_sole as described above.
  RecordingFrame measure(double t, const Configuration& q, const Velocity& nu, const Velocity& nu_dot,
                         const Vector6d& w_l_sole, const Vector6d& w_r_sole) {
    rbd::forward_kinematics<Model>(q, ws_);
    const Eigen::Vector3d g(Model::gravity[0], Model::gravity[1], Model::gravity[2]);
    RecordingFrame f;
    f.t = t;
    f.source_line = frames_++;
    f.imus.reserve(sensors_.size());
    for (std::size_t k = 0; k < sensors_.size(); ++k) {
      const int id = sensors_[k];
      const Eigen::Matrix3d R_IS = rbd::frame_pose<Model>(ws_, id).linear();
      rbd::frame_jacobian<Model>(ws_, id, J_);
      const Vector6d a = J_ * nu_dot + rbd::frame_jdot_nu<Model>(ws_, nu, id);
      ImuSample s;
      s.valid = true;
      const Eigen::Vector3d n_R = gauss3(noise_.orientation_sigma);
      const Eigen::Matrix3d R_meas = n_R.norm() > 0.0 ? Eigen::Matrix3d(Eigen::AngleAxisd(n_R.norm(), n_R.normalized()) * R_IS) : R_IS;
      s.q_IS = Eigen::Quaterniond(R_meas);
      s.q_IS.normalize();
      s.omega_S = R_IS.transpose() * (J_.template bottomRows<3>() * nu) + bias_[k] + gauss3(noise_.gyro_sigma);
      s.acc_S = R_IS.transpose() * (a.template head<3>() - g) + gauss3(noise_.acc_sigma);
      f.imus.push_back(s);
    }
    const Vector6d* w_soles[2] = {&w_l_sole, &w_r_sole};
    for (std::size_t c = 0; c < shoe_ft_.size(); ++c) {
      ShoeSample s;
      s.valid = true;
      split(*w_soles[c], soles_[c], shoe_ft_[c].first, shoe_ft_[c].second, s.wrench_front, s.wrench_rear);
      for (int j = 0; j < 6; ++j) {
        s.wrench_front[j] += noise_.wrench_sigma * normal_(rng_);
        s.wrench_rear[j] += noise_.wrench_sigma * normal_(rng_);
      }
      f.shoes.push_back(s);
    }
    return f;
  }

  // The wrench w_IC at sole frame C (inertial axes) as the front and rear FT sensors report
  // it (each in its own axes), with the shares described above. Uses the workspace of the
  // last measure() (or of forward_kinematics on it).
  void split(const Vector6d& w_IC, int sole, int front, int rear, Vector6d& w_front, Vector6d& w_rear) const {
    const Eigen::Isometry3d X_IC = rbd::frame_pose<Model>(ws_, sole);
    const Eigen::Isometry3d X_IFront = rbd::frame_pose<Model>(ws_, front);
    const Eigen::Isometry3d X_IRear = rbd::frame_pose<Model>(ws_, rear);
    const Eigen::Vector3d f = w_IC.template head<3>(), tau = w_IC.template tail<3>();
    const Eigen::Vector3d n = X_IC.linear().col(2);
    double a_front = 0.5;
    const double f_n = n.dot(f);
    const Eigen::Vector3d d = X_IFront.translation() - X_IRear.translation();
    if (f_n > 1e-6 && d.squaredNorm() > 1e-12) {
      const Eigen::Vector3d p_ICoP = X_IC.translation() + n.cross(tau) / f_n;
      a_front = std::clamp((p_ICoP - X_IRear.translation()).dot(d) / d.squaredNorm(), 0.0, 1.0);
    }
    auto at = [&](const Eigen::Isometry3d& X_IF, double share) {
      const Eigen::Matrix3d R_FI = X_IF.linear().transpose();
      Vector6d w;
      w.template head<3>() = R_FI * (share * f);
      w.template tail<3>() = R_FI * (share * (tau + (X_IC.translation() - X_IF.translation()).cross(f)));
      return w;
    };
    w_front = at(X_IFront, a_front);
    w_rear = at(X_IRear, 1.0 - a_front);
  }

  [[nodiscard]] const rbd::Workspace<Model>& workspace() const noexcept { return ws_; }
  [[nodiscard]] int sole_frame(int foot) const noexcept { return soles_[foot]; }
  [[nodiscard]] std::pair<int, int> shoe_frames(int channel) const noexcept { return shoe_ft_[channel]; }

 private:
  int frame(const std::string& name, const char* what) const {
    const int f = rbd::frame_index<Model>(name);
    if (f < 0)
      throw InputError("suit measurement: " + std::string(what) + " frame '" + name +
                       "' is not a frame of the model '" + std::string(Model::name) + "'");
    return f;
  }

  Eigen::Vector3d gauss3(double sigma) {
    if (sigma == 0.0) return Eigen::Vector3d::Zero();
    const double x = normal_(rng_), y = normal_(rng_), z = normal_(rng_);
    return sigma * Eigen::Vector3d(x, y, z);
  }

  Recording header_;
  std::vector<int> sensors_;
  std::vector<std::pair<int, int>> shoe_ft_;
  std::array<int, 2> soles_{-1, -1};
  SyntheticNoise noise_;
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::vector<Eigen::Vector3d> bias_;
  rbd::Workspace<Model> ws_;
  rbd::FrameJacobian<Model> J_;
  int frames_ = 0;
};

}  // namespace ergolift::perception
