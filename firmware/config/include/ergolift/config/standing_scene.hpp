#pragma once
// A standing robot and a standing person facing each other across the object, with both
// agents' hands on its handles as closely as their postures allow, and the controller's
// parameters for that scene: the synthetic input of `ergolift-rt bench` and of the tests.
// The postures come from a small search over shoulder and elbow flexion, so the same scene
// serves the project's and the reference models.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "ergolift/scenario/scenario.hpp"
#include "ergolift/config/controller_config.hpp"
#include "ergolift/contract/model_lookup.hpp"
#include "ergolift/control/controller.hpp"

namespace ergolift::config {

// The arm joints the search moves: shoulder flexion and elbow flexion, per side.
struct ArmJoints {
  std::array<std::string_view, 2> shoulder;
  std::array<std::string_view, 2> elbow;
  // Optional: a joint per side set to `forward_angle` before the search, for a model whose
  // zero posture holds the arms out sideways (the shoulder's vertical axis turns them ahead).
  std::array<std::string_view, 2> forward{};
  std::array<double, 2> forward_angle{};
};

// Finds them on the kinematic tree, not by name: the arm of a hand is the chain of joints
// from its grasp frame up to where it meets the other hand's chain; shoulder flexion is the
// first joint of that arm, from the trunk out, whose axis at the zero posture is lateral
// (within 45 degrees of the base's y axis), and elbow flexion the next such joint. Side 0 is
// the agent's first grasp contact in the scenario, side 1 its second.
template <class S, class Model>
ArmJoints find_arm_joints(control::Agent agent) {
  std::array<int, 2> hand_body{-1, -1};
  int hands = 0;
  for (const auto& c : S::contacts)
    if (c.agent == agent && c.kind == control::ContactKind::grasp && hands < 2)
      hand_body[static_cast<std::size_t>(hands++)] = Model::frame_body[static_cast<std::size_t>(c.frame)];
  auto on_chain = [](int body, int b) {  // b is body or one of its ancestors
    for (; body > 0; body = Model::parent[static_cast<std::size_t>(body)])
      if (body == b) return true;
    return false;
  };
  // Each body's joint axis at the zero posture, in the base frame.
  std::array<Eigen::Matrix3d, Model::n_bodies> R_0B;
  std::array<Eigen::Vector3d, Model::n_bodies> axis_0;
  R_0B[0].setIdentity();
  axis_0[0].setZero();
  for (int b = 1; b < Model::n_bodies; ++b) {
    const auto ub = static_cast<std::size_t>(b);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_PB(Model::R_PB0[ub].data());
    R_0B[ub] = R_0B[static_cast<std::size_t>(Model::parent[ub])] * R_PB;
    axis_0[ub] = R_0B[ub] * Eigen::Map<const Eigen::Vector3d>(Model::joint_axis[ub].data());
  }
  ArmJoints arms{};
  for (int side = 0; side < hands; ++side) {
    const int hand = hand_body[static_cast<std::size_t>(side)];
    const int other = hand_body[static_cast<std::size_t>(1 - side)];
    // The arm's bodies from the trunk out (topological order: parents before children).
    for (int b = 1; b < Model::n_bodies; ++b) {
      if (!on_chain(hand, b) || (other >= 0 && on_chain(other, b))) continue;
      if (std::abs(axis_0[static_cast<std::size_t>(b)].y()) < std::sqrt(0.5)) continue;
      const std::string_view joint = Model::joint_names[static_cast<std::size_t>(b - 1)];
      auto& slot = arms.shoulder[static_cast<std::size_t>(side)].empty() ? arms.shoulder[static_cast<std::size_t>(side)]
                                                                         : arms.elbow[static_cast<std::size_t>(side)];
      if (slot.empty()) slot = joint;
    }
  }
  return arms;
}

template <class S>
struct StandingScene {
  using Sizes = control::CoupledSizes<S>;
  using Robot = typename S::Robot;
  using Human = typename S::Human;
  using Object = typename S::Object;
  control::ControllerInputs<S> inputs;
  control::ControllerParameters<S> parameters;

  // Places an agent with heading `yaw` so that its feet (the sole frames of its foot
  // contacts) stand on z = 0 and the midpoint of its hand contacts is at (x, y) = target.
  template <class Model>
  static rbd::Configuration<Model> place(rbd::Configuration<Model> q, double yaw,
                                         control::Agent agent, const Eigen::Vector2d& target) {
    rbd::Workspace<Model> ws;
    q.p_IB.setZero();
    q.R_IB = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    rbd::forward_kinematics<Model>(q, ws);
    double z_sole = 0.0;
    Eigen::Vector3d hands = Eigen::Vector3d::Zero();
    int n_feet = 0, n_hands = 0;
    for (const auto& c : S::contacts) {
      if (c.agent != agent) continue;
      const Eigen::Vector3d p = rbd::frame_pose<Model>(ws, c.frame).translation();
      if (c.kind == control::ContactKind::foot) {
        z_sole += p.z();
        ++n_feet;
      } else {
        hands += p;
        ++n_hands;
      }
    }
    hands /= n_hands;
    q.p_IB = Eigen::Vector3d(target.x() - hands.x(), target.y() - hands.y(), -z_sole / n_feet);
    return q;
  }

  // The arm posture (same shoulder and elbow angle on both sides) that brings the hands
  // closest to `reach` ahead of the base at height `height` above the soles, with the
  // elbows at least `elbow_margin` (rad) inside their limits: a straight arm is a
  // singularity of the hand's position, about which a hand held at a point can buckle
  // either way.
  template <class Model>
  static rbd::Configuration<Model> reach(const ArmJoints& arms, control::Agent agent, double ahead,
                                         double height, double elbow_margin = 0.0) {
    rbd::Workspace<Model> ws;
    rbd::Configuration<Model> q0;
    // Every joint at zero, or at the limit nearest to zero where zero is outside.
    for (int j = 0; j < Model::n_joints; ++j)
      q0.s(j) = std::clamp(0.0, Model::joint_limits[j].lower, Model::joint_limits[j].upper);
    for (int side = 0; side < 2; ++side)
      if (!arms.forward[side].empty()) q0.s(rbd::joint_index<Model>(arms.forward[side])) = arms.forward_angle[side];
    auto posture = [&](double a, double e) {
      rbd::Configuration<Model> q = q0;
      for (int side = 0; side < 2; ++side) {
        q.s(rbd::joint_index<Model>(arms.shoulder[side])) = a;
        q.s(rbd::joint_index<Model>(arms.elbow[side])) = e;
      }
      return q;
    };
    auto admissible = [&](const rbd::Configuration<Model>& q) {
      bool within = true;
      for (int side = 0; side < 2; ++side) {
        const auto& lim = Model::joint_limits[rbd::joint_index<Model>(arms.elbow[side])];
        const double e = q.s(rbd::joint_index<Model>(arms.elbow[side]));
        within = within && e >= lim.lower + elbow_margin && e <= lim.upper - elbow_margin;
      }
      for (int j = 0; j < Model::n_joints; ++j)
        within = within && q.s(j) >= Model::joint_limits[j].lower && q.s(j) <= Model::joint_limits[j].upper;
      return within;
    };
    auto cost = [&](const rbd::Configuration<Model>& q) {
      rbd::forward_kinematics<Model>(q, ws);
      double z_sole = 0.0, c = 0.0;
      int n_feet = 0;
      for (const auto& ct : S::contacts)
        if (ct.agent == agent && ct.kind == control::ContactKind::foot) {
          z_sole += rbd::frame_pose<Model>(ws, ct.frame).translation().z();
          ++n_feet;
        }
      z_sole /= n_feet;
      for (const auto& ct : S::contacts)
        if (ct.agent == agent && ct.kind == control::ContactKind::grasp) {
          const Eigen::Vector3d p = rbd::frame_pose<Model>(ws, ct.frame).translation();
          c += std::pow(p.x() - ahead, 2) + std::pow(p.z() - z_sole - height, 2);
        }
      return c;
    };
    double best_a = 0.0, best_e = 0.0, best_cost = 1e9;
    for (double a = -2.0; a <= 2.0; a += 0.05)
      for (double e = -2.0; e <= 2.0; e += 0.1) {
        const rbd::Configuration<Model> q = posture(a, e);
        if (!admissible(q)) continue;
        const double c = cost(q);
        if (c < best_cost) {
          best_cost = c;
          best_a = a;
          best_e = e;
        }
      }
    // Then a pattern search below the grid's step, so that the hands reach the target as
    // exactly as the arms allow (the grid alone left centimetres).
    for (double step = 0.02; step > 1e-6; step *= 0.5) {
      bool moved = true;
      while (moved) {
        moved = false;
        for (const auto& d : {std::array<double, 2>{step, 0}, {-step, 0}, {0, step}, {0, -step}}) {
          const rbd::Configuration<Model> q = posture(best_a + d[0], best_e + d[1]);
          if (!admissible(q)) continue;
          const double c = cost(q);
          if (c < best_cost - 1e-14) {
            best_cost = c;
            best_a += d[0];
            best_e += d[1];
            moved = true;
          }
        }
      }
    }
    return posture(best_a, best_e);
  }

  // The scene: robot on the −x side facing +x, the person on the +x side facing −x.
  // `parameters` are the controller's, whose one reference posture becomes the robot's.
  static StandingScene make(const control::ControllerParameters<S>& parameters,
                            const ArmJoints& robot_arms, const ArmJoints& human_arms,
                            double box_height, double robot_elbow_margin = 0.0) {
    const rbd::Configuration<Robot> q_robot =
        reach<Robot>(robot_arms, control::Agent::robot, 0.25, box_height, robot_elbow_margin);
    StandingScene scene = around(parameters, q_robot, human_arms, box_height);
    set_postures(scene.parameters, {scene.inputs.q_robot.s}, "(standing scene)");
    return scene;
  }

  // The scene around a robot posture given whole (the first of a references file's): the
  // box at the robot's hands and the person reaching for it there. `parameters`, with their
  // reference postures, are kept as they are.
  static StandingScene at_posture(const control::ControllerParameters<S>& parameters,
                                  const Eigen::Matrix<double, Robot::n_joints, 1>& s_robot,
                                  const ArmJoints& human_arms) {
    rbd::Configuration<Robot> q_robot;
    q_robot.s = s_robot;
    const rbd::Configuration<Robot> placed = place<Robot>(q_robot, 0.0, control::Agent::robot, {-0.3, 0.0});
    rbd::Workspace<Robot> ws;
    rbd::forward_kinematics<Robot>(placed, ws);
    double hands_z = 0.0;
    int n = 0;
    for (const auto& c : S::contacts)
      if (c.agent == control::Agent::robot && c.kind == control::ContactKind::grasp) {
        hands_z += rbd::frame_pose<Robot>(ws, c.frame).translation().z();
        ++n;
      }
    return around(parameters, q_robot, human_arms, hands_z / n);
  }

 private:
  // The robot in posture `q_robot` (its base placed here), the box at its hands, the person
  // with their hands at `human_hands_height` above their soles, all at rest.
  static StandingScene around(const control::ControllerParameters<S>& parameters,
                              rbd::Configuration<Robot> q_robot, const ArmJoints& human_arms,
                              double human_hands_height) {
    StandingScene scene;
    auto& in = scene.inputs;
    in.q_robot = q_robot;
    in.q_human = reach<Human>(human_arms, control::Agent::human, 0.35, human_hands_height);
    // The box sits at the robot's hands: its robot handles' midpoint there.
    in.q_robot = place<Robot>(in.q_robot, 0.0, control::Agent::robot, {-0.3, 0.0});
    rbd::Workspace<Robot> ws_r;
    rbd::forward_kinematics<Robot>(in.q_robot, ws_r);
    Eigen::Vector3d robot_hands = Eigen::Vector3d::Zero(), robot_handles = Eigen::Vector3d::Zero();
    Eigen::Vector3d human_handles = Eigen::Vector3d::Zero();
    int n = 0, m = 0;
    for (const auto& c : S::contacts) {
      if (c.kind != control::ContactKind::grasp) continue;
      const Eigen::Map<const Eigen::Vector3d> p_BH(Object::p_BF[c.object_frame].data());
      if (c.agent == control::Agent::robot) {
        robot_hands += rbd::frame_pose<Robot>(ws_r, c.frame).translation();
        robot_handles += p_BH;
        ++n;
      } else {
        human_handles += p_BH;
        ++m;
      }
    }
    in.q_object.p_IB = robot_hands / n - robot_handles / n;
    const Eigen::Vector3d human_target = in.q_object.p_IB + human_handles / m;
    in.q_human = place<Human>(in.q_human, M_PI, control::Agent::human, human_target.head<2>());
    in.nu_robot.setZero();
    in.nu_human.setZero();
    in.nu_object.setZero();
    // The shoes measure the person's weight, shared by the feet.
    int feet = 0;
    for (const auto& c : S::contacts)
      feet += c.agent == control::Agent::human && c.kind == control::ContactKind::foot;
    int shoe = 0;
    for (const auto& c : S::contacts)
      if (c.agent == control::Agent::human && c.kind == control::ContactKind::foot)
        in.shoe_wrenches(6 * shoe++ + 2) = Human::total_mass * -Human::gravity[2] / feet;
    scene.parameters = parameters;
    scene.rest = in;
    return scene;
  }

 public:
  static StandingScene make(const scenario::Scenario& scenario, const ArmJoints& robot_arms,
                            const ArmJoints& human_arms, double box_height,
                            double robot_elbow_margin = 0.0) {
    return make(controller_parameters<S>(scenario), robot_arms, human_arms, box_height,
                robot_elbow_margin);
  }

  static StandingScene make(const scenario::Scenario& scenario, double box_height = 0.55,
                           double robot_elbow_margin = 0.0) {
    return make(scenario, find_arm_joints<S, Robot>(control::Agent::robot),
                find_arm_joints<S, Human>(control::Agent::human), box_height, robot_elbow_margin);
  }

  // The person sways, the box moves with them a little and the robot's joints wobble: the
  // inputs at time t, so that every matrix of the tick changes from tick to tick.
  void sway(double t, control::ControllerInputs<S>& in) const {
    in = rest;
    in.time = t;
    in.q_human.s.array() += 0.02 * std::sin(2.0 * t);
    in.nu_human.template tail<Human::n_joints>().setConstant(0.04 * std::cos(2.0 * t));
    in.q_object.p_IB.z() += 0.01 * std::sin(2.0 * t);
    in.q_robot.s.array() += 0.005 * std::sin(3.0 * t);
  }

  control::ControllerInputs<S> rest;  // the scene at rest
};

}  // namespace ergolift::config
