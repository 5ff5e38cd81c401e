#pragma once
// The person's driver (closed_loop.hpp): the person is not simulated, their motion
// (human_motion.hpp) gives their configuration at every tick. The driver differentiates it
// for their velocity, acceleration and centroidal momentum rate, moves the world's grips to
// their hands, and solves their inverse dynamics with what the box did to their hands for
// the wrenches their shoes would measure (sensor_model.hpp) and their joint torques.
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ergolift/parse_number.hpp"
#include "ergolift/input_error.hpp"
#include "ergolift/sim/human_motion.hpp"
#include "ergolift/sim/measures.hpp"
#include "ergolift/sim/simulation.hpp"
#include "ergolift/sim/world.hpp"

namespace ergolift::sim {

template <class S>
rbd::Configuration<typename S::Human> human_configuration(const HumanPose& p) {
  rbd::Configuration<typename S::Human> q;
  q.p_IB = p.p_IB;
  q.R_IB = p.R_IB;
  q.s = p.s;
  return q;
}

template <class S>
HumanPose human_pose(const rbd::Configuration<typename S::Human>& q) {
  HumanPose p;
  p.p_IB = q.p_IB;
  p.R_IB = q.R_IB;
  p.s = q.s;
  return p;
}

// The motion `name` (lift, updown or a motion file) through the person's path.
template <class S>
std::unique_ptr<HumanMotion> make_human_motion(const std::string& name, const std::vector<HumanPose>& path) {
  if (name == "lift") return std::make_unique<PathMotion>(PathMotion::lift(path));
  if (name == "updown") return std::make_unique<PathMotion>(PathMotion::up_and_down(path));
  if (name.rfind("cycles:", 0) == 0) {
    const std::string spec = name.substr(7);
    const auto colon = spec.find(':');
    double n = 0.0, seed = 1.0;
    if (!ergolift::parse_finite_number(spec.substr(0, colon), n) || n < 1 || n > 1e5 || n != std::floor(n) ||
        (colon != std::string::npos &&
         (!ergolift::parse_finite_number(spec.substr(colon + 1), seed) || seed < 0 || seed > 4294967295.0 ||
          seed != std::floor(seed))))
      throw ergolift::InputError("--motion: '" + name + "': cycles:N[:SEED] takes a whole N from 1 to 100000 and a whole SEED");
    return std::make_unique<PathMotion>(PathMotion::varied_cycles(path, static_cast<int>(n), static_cast<unsigned>(seed)));
  }
  const std::vector<std::string> joints(S::Human::joint_names.begin(), S::Human::joint_names.end());
  return std::make_unique<RecordedMotion>(name, joints, path.front());
}

template <class S>
class PersonDriver {
 public:
  using Human = typename S::Human;
  using Sizes = control::CoupledSizes<S>;
  using Vector6d = Eigen::Matrix<double, 6, 1>;
  using JointTorques = Eigen::Matrix<double, Human::n_joints, 1>;

  struct State {
    rbd::Configuration<Human> q;
    rbd::Velocity<Human> nu = rbd::Velocity<Human>::Zero();
  };

  // What the driver found at one tick.
  struct Tick {
    State state;
    rbd::Velocity<Human> nu_dot = rbd::Velocity<Human>::Zero();
    std::vector<Eigen::Isometry3d> X_I_hands;  // the hand frames, in S::contacts order
    Eigen::VectorXd w_feet;                    // 6 per foot contact, in S::contacts order
    Vector6d momentum_rate;                    // of the centroidal momentum
    JointTorques tau;                          // with the robot holding its part of the box
    JointTorques tau_alone;                    // carrying the whole box
  };

  // The motion is differentiated with the step h_fd. The hand poses at t = 0 are where the
  // world starts the person's grips (tick().X_I_hands).
  PersonDriver(std::unique_ptr<HumanMotion> motion, double h_fd, bool keep_hand_orientation)
      : motion_(std::move(motion)), h_fd_(h_fd), keep_hand_orientation_(keep_hand_orientation) {
    for (int i = 0; i < Sizes::n_contacts; ++i) {
      if (S::contacts[i].agent != control::Agent::human) continue;
      (S::contacts[i].kind == control::ContactKind::foot ? feet_ : hands_).push_back(i);
    }
    tick_.state = state_at(0.0);
    update(tick_.state);
    tick_.X_I_hands = hand_poses();
    X_I_grips_start_ = tick_.X_I_hands;
    w_hands_.assign(hands_.size(), Vector6d::Zero());
    // Each hand holds its share of the box's weight, in the gravity of the person's dynamics.
    const Eigen::Vector3d g_I(Human::gravity[0], Human::gravity[1], Human::gravity[2]);
    w_alone_.assign(hands_.size(), Vector6d::Zero());
    for (auto& w : w_alone_) w.template head<3>() = S::Object::total_mass * g_I / static_cast<double>(hands_.size());
  }

  const HumanMotion& motion() const { return *motion_; }
  const Tick& tick() const { return tick_; }

  // The person at t, with what the box did to their hands in the world's last step; moves
  // the world's grips to their hands.
  const Tick& drive(World& world, double t) {
    Tick& k = tick_;
    k.state = state_at(t);
    const State prev = state_at(t - h_fd_);
    const State next = state_at(t + h_fd_);
    const rbd::Velocity<Human> nu_dot = (next.nu - prev.nu) / (2 * h_fd_);
    k.nu_dot = nu_dot;
    update(next);
    const Vector6d L_next = rbd::centroidal_momentum<Human>(ws_, next.nu);
    update(prev);
    const Vector6d L_prev = rbd::centroidal_momentum<Human>(ws_, prev.nu);
    update(k.state);
    k.X_I_hands = hand_poses();
    hand_wrenches_from(world, k.X_I_hands);
    k.tau = solve(nu_dot, w_hands_, k.w_feet);
    Eigen::VectorXd w_feet_alone;
    k.tau_alone = solve(nu_dot, w_alone_, w_feet_alone);
    if (keep_hand_orientation_) {
      // The person's wrists keep the box's orientation: the grips move with the hand frames'
      // positions and keep their initial orientations.
      std::vector<Eigen::Isometry3d> X_grips = k.X_I_hands;
      for (std::size_t i = 0; i < X_grips.size(); ++i) X_grips[i].linear() = X_I_grips_start_[i].linear();
      world.set_human_hands(X_grips);
    } else {
      world.set_human_hands(k.X_I_hands);
    }
    k.momentum_rate = (L_next - L_prev) / (2 * h_fd_);
    return k;
  }

 private:
  // q(t) and ν(t) by central differences of the motion.
  State state_at(double t) const {
    const double h = h_fd_;
    const HumanPose a = motion_->at(t - h), b = motion_->at(t + h);
    State st;
    st.q = human_configuration<S>(motion_->at(t));
    st.nu.template head<3>() = (b.p_IB - a.p_IB) / (2 * h);
    st.nu.template segment<3>(3) = measures::log_so3(b.R_IB * a.R_IB.transpose()) / (2 * h);
    st.nu.template tail<Human::n_joints>() = (b.s - a.s) / (2 * h);
    return st;
  }

  void update(const State& st) {
    rbd::forward_kinematics<Human>(st.q, ws_);
    rbd::mass_matrix<Human>(ws_, M_);
    rbd::bias_forces<Human>(ws_, st.nu, h_);
    for (int i : hands_) rbd::frame_jacobian<Human>(ws_, S::contacts[i].frame, J_[i]);
    for (int i : feet_) rbd::frame_jacobian<Human>(ws_, S::contacts[i].frame, J_[i]);
  }

  std::vector<Eigen::Isometry3d> hand_poses() const {
    std::vector<Eigen::Isometry3d> X;
    for (int i : hands_) X.push_back(rbd::frame_pose<Human>(ws_, S::contacts[i].frame));
    return X;
  }

  // What the box applies to each hand: the person's welds' wrenches on the box, negated and
  // moved from the handles to the hand frames.
  void hand_wrenches_from(const World& world, const std::vector<Eigen::Isometry3d>& X_I_hands) {
    int kh = 0;
    for (int g = 0; g < static_cast<int>(world.grasps().size()); ++g) {
      if (world.grasps()[g].robot) continue;
      const Vector6d w = world.grasp_wrench_on_object(g);
      const Eigen::Vector3d p_hand = X_I_hands[kh].translation();
      Vector6d on_hand;
      on_hand.template head<3>() = -w.template head<3>();
      on_hand.template tail<3>() =
          -(w.template tail<3>() + (world.handle_position(g) - p_hand).cross(w.template head<3>()));
      w_hands_[kh++] = on_hand;
    }
  }

  // Inverse dynamics of the person: from the hand wrenches (at the hand frames), the feet
  // wrenches (base rows, minimum norm: written to w_feet, 6 per foot) and the joint torques.
  JointTorques solve(const rbd::Velocity<Human>& nu_dot, const std::vector<Vector6d>& w_hands,
                     Eigen::VectorXd& w_feet) const {
    rbd::Velocity<Human> r = M_ * nu_dot + h_;
    for (std::size_t k = 0; k < hands_.size(); ++k) r -= J_[hands_[k]].transpose() * w_hands[k];
    Eigen::MatrixXd A(6, 6 * feet_.size());
    for (std::size_t k = 0; k < feet_.size(); ++k)
      A.middleCols(6 * k, 6) = J_[feet_[k]].template leftCols<6>().transpose();
    w_feet = A.transpose() * (A * A.transpose()).ldlt().solve(r.template head<6>());
    for (std::size_t k = 0; k < feet_.size(); ++k) r -= J_[feet_[k]].transpose() * w_feet.template segment<6>(6 * k);
    return r.template tail<Human::n_joints>();
  }

  std::unique_ptr<HumanMotion> motion_;
  double h_fd_;
  bool keep_hand_orientation_;
  std::vector<int> hands_, feet_;  // contact indices in S::contacts
  rbd::Workspace<Human> ws_;
  rbd::MassMatrix<Human> M_;
  rbd::Velocity<Human> h_;
  std::array<rbd::FrameJacobian<Human>, Sizes::n_contacts> J_;
  std::vector<Eigen::Isometry3d> X_I_grips_start_;
  std::vector<Vector6d> w_hands_, w_alone_;
  Tick tick_;
};

}  // namespace ergolift::sim
