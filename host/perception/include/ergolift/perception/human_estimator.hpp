#pragma once
// The person's state from a recording, frame by frame: sample checks, contact detection
// from the shoes, dynamical inverse kinematics, and the quantities the robot's loop reads
// (msg::HumanState): base pose and twist, joints, shoe wrenches in the inertial frame,
// centre of mass and the rate of centroidal momentum measured by the shoes,
//     d/dt h_G = sum_i [f_i; (p_i - p_G) x f_i + tau_i] + [m g; 0]
// (the paper's human momentum model uses this measured rate).
//
// Shoes: channel 0 is the left shoe and channel 1 the right one (as in the recording header);
// a foot is in contact while its shoe's vertical force exceeds contact_force_threshold. A
// recording without valid shoe data keeps the last contact state (both feet at start).
#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ergolift/msg/human_state.hpp"
#include "ergolift/perception/dynamical_ik.hpp"
#include "ergolift/input_error.hpp"
#include "ergolift/perception/recording.hpp"
#include "ergolift/perception/sample_checks.hpp"
#include "ergolift/rbd/center_of_mass.hpp"

namespace ergolift::perception {

struct HumanEstimatorSettings {
  DynamicalIkParameters ik;
  std::string left_contact_frame = "l_sole";
  std::string right_contact_frame = "r_sole";
  double contact_force_threshold = 50.0;  // N, vertical force of a shoe
  int settle_iterations = 200;            // static IK iterations on the first frame
  double settle_step = 0.02;              // s
  SampleCheckSettings checks;
};

template <class Model>
class HumanEstimator {
  static_assert(Model::n_joints <= msg::kMaxHumanJoints, "the human state holds at most 48 joints");

 public:
  using Ik = DynamicalIk<Model, 32, 2>;

  // Binds the recording's sensors and shoes to model frames; throws InputError naming the
  // first frame the model does not have.
  HumanEstimator(const Recording& header, const HumanEstimatorSettings& settings, const std::string& source)
      : settings_(settings), ik_(settings.ik), source_(source), recording_(header_only(header)) {
    if (header.sensor_frames.size() > 32) throw InputError(source + ": more than 32 sensors");
    for (const auto& name : header.sensor_frames) ik_.add_sensor(frame(name, "sensor"));
    ik_.add_contact(frame(settings.left_contact_frame, "contact"));
    ik_.add_contact(frame(settings.right_contact_frame, "contact"));
    if (header.shoes.size() > 2) throw InputError(source + ": more than two shoes (left, right)");
    for (std::size_t i = 0; i < header.shoes.size(); ++i) {
      shoe_front_[i] = frame(header.shoes[i].front_frame, "shoe");
      shoe_rear_[i] = frame(header.shoes[i].rear_frame, "shoe");
    }
    n_shoes_ = static_cast<int>(header.shoes.size());
  }

  // Processes one frame; returns false if it was skipped (its time does not advance), as
  // every frame before the first with all its sensors is.
  // `state` receives the estimate (sequence numbers and publish stamps are the caller's).
  bool step(RecordingFrame& f, msg::HumanState& state) {
    const std::string where = source_ + ":" + std::to_string(f.source_line);
    if (!check_frame(f, last_t_, recording_, where, diagnostics_, settings_.checks)) return false;
    bool degraded = false;
    for (const auto& s : f.imus) degraded |= !s.valid;
    // The start needs every sensor: a segment guessed at the standing start anchors its
    // contact where the guess put it (a live suit's first frames may lack the sensors whose
    // topics matched last).
    if (!initialized_ && degraded) return false;
    update_contacts(f);
    if (!initialized_) {
      initialize(f);
    } else {
      last_result_ = ik_.update(f.t - last_t_, f.imus, contact_mask_);
    }
    last_t_ = f.t;
    fill(f, state);
    if (degraded) state.flags |= msg::kEstimateDegraded;
    return true;
  }

  [[nodiscard]] const SampleDiagnostics& diagnostics() const noexcept { return diagnostics_; }
  [[nodiscard]] const IkResult& last_result() const noexcept { return last_result_; }
  [[nodiscard]] Ik& ik() noexcept { return ik_; }
  [[nodiscard]] std::uint32_t contact_mask() const noexcept { return contact_mask_; }

 private:
  static Recording header_only(const Recording& r) {
    Recording h;
    h.sensor_frames = r.sensor_frames;
    h.shoes = r.shoes;
    return h;
  }

  int frame(const std::string& name, const char* what) const {
    const int f = rbd::frame_index<Model>(name);
    if (f < 0)
      throw InputError(source_ + ": " + what + " frame '" + name + "' is not a frame of the model '" +
                       std::string(Model::name) + "'");
    return f;
  }

  Eigen::Vector3d gravity() const { return {Model::gravity[0], Model::gravity[1], Model::gravity[2]}; }

  // Shoe wrench in the inertial frame at the FT frame origin.
  Vector6d shoe_wrench_I(int frame_id, const Vector6d& w_F) {
    const Eigen::Matrix3d R = rbd::frame_pose<Model>(ik_.workspace(), frame_id).linear();
    Vector6d w;
    w.head<3>() = R * w_F.head<3>();
    w.tail<3>() = R * w_F.tail<3>();
    return w;
  }

  void update_contacts(const RecordingFrame& f) {
    const Eigen::Vector3d up = -gravity().normalized();
    for (int i = 0; i < n_shoes_ && i < static_cast<int>(f.shoes.size()); ++i) {
      if (!f.shoes[i].valid) continue;
      const double fz = shoe_wrench_I(shoe_front_[i], f.shoes[i].wrench_front).template head<3>().dot(up) +
                        shoe_wrench_I(shoe_rear_[i], f.shoes[i].wrench_rear).template head<3>().dot(up);
      if (fz > settings_.contact_force_threshold) contact_mask_ |= 1u << i;
      else contact_mask_ &= ~(1u << i);
    }
  }

  // Standing start: joints at zero (inside the limits), the base oriented by its own sensor
  // if it has one, the lowest contact frame on the ground; then static IK iterations.
  void initialize(const RecordingFrame& f) {
    typename Ik::Configuration q;
    q.s.setZero();
    for (int k = 0; k < ik_.n_sensors() && k < static_cast<int>(f.imus.size()); ++k)
      if (f.imus[k].valid && Model::frame_body[ik_.sensor_frame(k)] == 0)
        q.R_IB = f.imus[k].q_IS.toRotationMatrix() * rbd::detail::to_eigen(Model::R_BF[ik_.sensor_frame(k)]).transpose();
    ik_.reset(q);
    double z = 0.0;
    for (int c = 0; c < ik_.n_contacts(); ++c)
      z = std::min(z, rbd::frame_position<Model>(ik_.workspace(), ik_.contact_frame(c)).z());
    q = ik_.configuration();
    q.p_IB.z() -= z;
    ik_.reset(q);
    std::vector<ImuSample> still(f.imus.begin(), f.imus.end());
    for (auto& s : still) s.omega_S.setZero();
    for (int i = 0; i < settings_.settle_iterations; ++i)
      last_result_ = ik_.update(settings_.settle_step, still, 0u);
    q = ik_.configuration();
    ik_.reset(q);  // zero velocity; anchors are set at the first update
    last_result_ = ik_.update(settings_.settle_step, still, contact_mask_);
    ik_.reset(ik_.configuration());
    initialized_ = true;
  }

  void fill(const RecordingFrame& f, msg::HumanState& x) {
    const auto& q = ik_.configuration();
    const auto& nu = ik_.velocity();
    auto& ws = ik_.workspace();
    x.source_stamp_ns = static_cast<std::int64_t>(f.t * 1e9);
    x.n_joints = Model::n_joints;
    for (int i = 0; i < 3; ++i) x.p_IB[i] = q.p_IB[i];
    const Eigen::Quaterniond quat(q.R_IB);
    x.quat_IB = {quat.w(), quat.x(), quat.y(), quat.z()};
    for (int i = 0; i < 3; ++i) {
      x.v_IB[i] = nu[i];
      x.omega_IB[i] = nu[3 + i];
    }
    x.s.fill(0.0);
    x.s_dot.fill(0.0);
    for (int j = 0; j < Model::n_joints; ++j) {
      x.s[j] = q.s[j];
      x.s_dot[j] = nu[6 + j];
    }
    const Eigen::Vector3d p_G = rbd::center_of_mass<Model>(ws);
    for (int i = 0; i < 3; ++i) x.p_IG[i] = p_G[i];
    Vector6d hdot = Vector6d::Zero();
    hdot.head<3>() = Model::total_mass * gravity();
    x.flags = contact_mask_ & 3u;
    bool shoes_valid = n_shoes_ > 0;
    for (auto& w : x.shoe_wrench) w.fill(0.0);
    for (int i = 0; i < n_shoes_ && i < static_cast<int>(f.shoes.size()); ++i) {
      if (!f.shoes[i].valid) {
        shoes_valid = false;
        continue;
      }
      const int frames[2] = {shoe_front_[i], shoe_rear_[i]};
      const Vector6d* measured[2] = {&f.shoes[i].wrench_front, &f.shoes[i].wrench_rear};
      for (int k = 0; k < 2; ++k) {
        const Vector6d w = shoe_wrench_I(frames[k], *measured[k]);
        const Eigen::Vector3d p = rbd::frame_position<Model>(ws, frames[k]);
        hdot.head<3>() += w.head<3>();
        hdot.tail<3>() += (p - p_G).cross(w.head<3>()) + w.tail<3>();
        for (int j = 0; j < 6; ++j) x.shoe_wrench[2 * i + k][j] = w[j];
      }
    }
    if (shoes_valid) {
      x.flags |= msg::kShoesValid;
      for (int j = 0; j < 6; ++j) x.momentum_rate_G[j] = hdot[j];
    } else {
      x.momentum_rate_G.fill(0.0);
    }
    x.ik_residual = last_result_.residual;
  }

  HumanEstimatorSettings settings_;
  Ik ik_;
  std::string source_;
  Recording recording_;
  SampleDiagnostics diagnostics_;
  IkResult last_result_;
  std::array<int, 2> shoe_front_{-1, -1}, shoe_rear_{-1, -1};
  int n_shoes_ = 0;
  std::uint32_t contact_mask_ = 3u;
  double last_t_ = -1e300;
  bool initialized_ = false;
};

}  // namespace ergolift::perception
