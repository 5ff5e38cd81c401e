#pragma once
// The closed loop's setup (closed_loop.hpp): the scenario and its model IR, the standing
// scenes both agents start from, where the box starts and ends, the planner's postures when
// the run takes a references file, and where the robot starts. Everything after it (the
// references, the person's motion, the world) is built from what it holds.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "ergolift/codegen/ir_builder.hpp"
#include "ergolift/scenario/scenario.hpp"
#include "ergolift/config/standing_scene.hpp"
#include "ergolift/sim/planned_postures.hpp"
#include "ergolift/sim/posture_at_handles.hpp"
#include "ergolift/sim/refined_plan.hpp"
#include "ergolift/sim/simulation.hpp"

namespace ergolift::sim {

template <class S>
struct ClosedLoopSetup {
  using Robot = typename S::Robot;
  using Human = typename S::Human;
  using Scene = config::StandingScene<S>;

  SimOptions opt;
  config::ArmJoints robot_arms, human_arms;  // the arm joints the standing scenes move
  scenario::Scenario scenario;
  std::vector<codegen::ModelIR> irs;
  // Both agents stand at the box in a standing scene (config::StandingScene): at the low
  // height, their arms reaching for it, or, when the robot's whole body reaches, at the
  // height its arms reach standing, from which both agents bend down to the low box
  // (posture_at_handles.hpp). The box then goes in a straight line from the low height to
  // the high scene's hands.
  Scene low, high;
  Eigen::Vector3d p_box_low, p_box_high;
  Eigen::Matrix3d R_box_start;
  // The robot's whole-body solves: bending down to the low box, and along the box's path.
  PostureOptions robot_squat, robot_path;
  // A lift from the planner's postures (`references_in`, subdivided): empty otherwise.
  std::vector<PlannedPosture> planned;
  rbd::Configuration<Robot> q_robot_start;

  ClosedLoopSetup(const SimOptions& options, const config::ArmJoints& robot_arm_joints,
                  const config::ArmJoints& human_arm_joints)
      : opt(options), robot_arms(robot_arm_joints), human_arms(human_arm_joints) {
    scenario = scenario::load_scenario(opt.scenario);
    irs = codegen::build_scenario_ir(scenario);
    check_joint_counts();
    make_scenes();
    make_robot_posture_options();
    if (!opt.references_in.empty()) read_planned();
    R_box_start = planned.empty() ? low.inputs.q_object.R_IB : planned.front().R_box;
    q_robot_start = low.inputs.q_robot;
    if (!planned.empty()) {
      q_robot_start.p_IB = planned.front().robot.p_IB;
      q_robot_start.R_IB = planned.front().robot.R_IB;
      q_robot_start.s = planned.front().robot.joints;
    } else if (opt.robot_whole_body) {
      q_robot_start = continue_to(low.inputs.q_robot, low.inputs.q_object.p_IB, p_box_low, control::Agent::robot,
                                  robot_squat);
    }
  }

  // The standing scene at `box_height` (the person's scenes at their hand heights).
  Scene scene_at(double box_height) const { return Scene::make(scenario, robot_arms, human_arms, box_height); }

  // The agent's hand targets at the handles of the box at p_box, in its start orientation.
  std::vector<Eigen::Vector3d> handles(const Eigen::Vector3d& p_box, control::Agent agent) const {
    return handle_positions<S>(agent, p_box, low.inputs.q_object.R_IB);
  }

  // An agent's posture with the box at p_to, continued from q (the box at p_from) in steps
  // of at most 5 cm of the box, so that each solve starts near its answer.
  template <class Q>
  Q continue_to(Q q, const Eigen::Vector3d& p_from, const Eigen::Vector3d& p_to, control::Agent agent,
                const PostureOptions& robot_options) const {
    const int steps = std::max(1, static_cast<int>(std::ceil((p_to - p_from).norm() / 0.05)));
    for (int k = 1; k <= steps; ++k) {
      const Eigen::Vector3d p = p_from + (p_to - p_from) * (static_cast<double>(k) / steps);
      try {
        q = posture_at_handles<S>(agent, q, handles(p, agent),
                                  agent == control::Agent::robot ? robot_options : PostureOptions{});
      } catch (const std::runtime_error& e) {
        throw std::runtime_error(std::string(e.what()) + ", with the box at height " + std::to_string(p.z()) + " m");
      }
    }
    return q;
  }

 private:
  void check_joint_counts() const {
    for (const auto& ir : irs)
      if ((ir.name == "robot" && ir.n_joints() != Robot::n_joints) ||
          (ir.name == "human" && ir.n_joints() != Human::n_joints))
        throw ergolift::InputError(opt.scenario + ": agents." + ir.name + ": " +
                                  std::to_string(ir.n_joints()) +
                                  " joints, the kernels were generated for another count");
  }

  void make_scenes() {
    const bool whole_body = opt.robot_whole_body;
    low = Scene::make(scenario, robot_arms, human_arms, whole_body ? opt.robot_stand_height : opt.robot_heights[0],
                      opt.robot_elbow_margin);
    high = Scene::make(scenario, robot_arms, human_arms, opt.robot_heights[1], opt.robot_elbow_margin);
    p_box_low = low.inputs.q_object.p_IB;
    p_box_high = high.inputs.q_object.p_IB;
    if (!whole_body) return;
    p_box_low.z() = opt.robot_heights[0];
    // The box ends where the robot's arms reach it standing at the high height: as far
    // ahead of the robot's feet as in the high scene. Straight up from the low box, the
    // high box came so close that the elbows reached their bound and the robot leaned
    // back to hold it (CoP margin 14.9 mm against 32.2 mm).
    p_box_high = p_box_low;
    p_box_high.z() = opt.robot_heights[1];
    p_box_high.x() += (high.inputs.q_object.p_IB.x() - high.inputs.q_robot.p_IB.x()) -
                      (low.inputs.q_object.p_IB.x() - low.inputs.q_robot.p_IB.x());
  }

  // The robot's joints stay `robot_joint_margin` inside their limits, its elbows
  // `robot_elbow_margin` as in its scenes (a range narrower than twice the margin keeps
  // its middle).
  void make_robot_posture_options() {
    PostureOptions robot_body;
    std::vector<double> margin(Robot::n_joints, opt.robot_joint_margin);
    for (const auto& name : robot_arms.elbow) {
      const int j = rbd::joint_index<Robot>(name);
      if (j >= 0) margin[j] = std::max(margin[j], opt.robot_elbow_margin);
    }
    for (int j = 0; j < Robot::n_joints; ++j) {
      const double lo = Robot::joint_limits[j].lower, hi = Robot::joint_limits[j].upper;
      const double m = std::min(margin[j], 0.5 * (hi - lo));
      robot_body.lower.push_back(lo + m);
      robot_body.upper.push_back(hi - m);
    }
    robot_squat = robot_path = robot_body;
    robot_squat.trunk_weight = opt.robot_squat_trunk_weight;
    robot_path.trunk_weight = opt.robot_path_trunk_weight;
  }

  // The world starts from the first planned posture, and the box goes to the last one's.
  void read_planned() {
    planned = read_planned_postures(opt.references_in,
                                    std::vector<std::string_view>(Robot::joint_names.begin(), Robot::joint_names.end()),
                                    std::vector<std::string_view>(Human::joint_names.begin(), Human::joint_names.end()),
                                    S::name);
    p_box_low = planned.front().p_box;
    p_box_high = planned.back().p_box;
    planned = refine_planned<S>(planned, opt.planned_subdivisions);
    if (planned.size() > static_cast<std::size_t>(control::kMaxPostures))
      throw ergolift::InputError(opt.references_in + ": postures: " + std::to_string(planned.size()) +
                                " postures with their subdivisions, the controller takes at most " +
                                std::to_string(control::kMaxPostures));
  }
};

}  // namespace ergolift::sim
