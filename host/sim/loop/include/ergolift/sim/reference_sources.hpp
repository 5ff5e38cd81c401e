#pragma once
// Where the closed loop's references come from (closed_loop.hpp): the person's path, which
// their motion travels (person_driver.hpp), and the robot's reference postures, which the
// controller interpolates. Each comes from one of three sources, from the setup
// (closed_loop_setup.hpp):
//   - planned: the postures of a references file of `ergolift plan` (refined_plan.hpp);
//   - on the box path: the person's hands at the box's handles as it rises, the robot's
//     postures along the box's path under that motion (robot_references.hpp);
//   - built-in scenes: the standing scenes at the person's hand heights, and the robot's
//     postures at the low and the high box.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ergolift/scenario/references.hpp"
#include "ergolift/sim/closed_loop_setup.hpp"
#include "ergolift/sim/human_motion.hpp"
#include "ergolift/sim/person_driver.hpp"
#include "ergolift/sim/robot_references.hpp"

namespace ergolift::sim {

// The person's path, from their low posture to their high one.
template <class S>
std::vector<HumanPose> person_path(const ClosedLoopSetup<S>& setup) {
  using Human = typename S::Human;
  const SimOptions& opt = setup.opt;
  std::vector<HumanPose> path;
  if (!setup.planned.empty()) {
    for (const PlannedPosture& pp : setup.planned) {
      HumanPose pose;
      pose.p_IB = pp.human.p_IB;
      pose.R_IB = pp.human.R_IB;
      pose.s = pp.human.joints;
      path.push_back(pose);
    }
  } else if (opt.human_at_handles) {
    // Squatting, balanced, the feet where the low scene put them (posture_at_handles.hpp).
    const auto& low = setup.low.inputs;
    rbd::Configuration<Human> q =
        setup.continue_to(low.q_human, low.q_object.p_IB, setup.p_box_low, control::Agent::human, {});
    for (int k = 0; k < opt.human_path_nodes; ++k) {
      const double w = static_cast<double>(k) / (opt.human_path_nodes - 1);
      q = human_posture_at<S>(q, setup.handles((1.0 - w) * setup.p_box_low + w * setup.p_box_high,
                                               control::Agent::human));
      path.push_back(human_pose<S>(q));
    }
  } else {
    // Standing scenes at human_heights: the hands that high wherever the box is.
    const auto human_low = setup.scene_at(opt.human_heights[0]);
    const auto human_high = setup.scene_at(opt.human_heights[1]);
    HumanPose high_pose = human_pose<S>(human_low.inputs.q_human);
    high_pose.p_IB.z() = human_high.inputs.q_human.p_IB.z();  // feet stay where they are
    high_pose.s = human_high.inputs.q_human.s;
    path = {human_pose<S>(human_low.inputs.q_human), high_pose};
  }
  return path;
}

// The robot's reference postures (joints): on the box's path only for the built-in motions,
// whose timing the path's parameter follows; for a motion file, its postures at the low and
// the high box.
template <class S>
std::vector<Eigen::VectorXd> robot_reference_postures(const ClosedLoopSetup<S>& setup,
                                                      const std::vector<HumanPose>& path) {
  using Robot = typename S::Robot;
  const SimOptions& opt = setup.opt;
  const bool built_in = opt.motion == "lift" || opt.motion == "updown" || opt.motion.rfind("cycles:", 0) == 0;
  std::vector<Eigen::VectorXd> postures;
  if (!setup.planned.empty()) {
    for (const PlannedPosture& pp : setup.planned) postures.push_back(pp.robot.joints);
  } else if (opt.references_on_the_box_path && built_in) {
    RobotReferenceOptions ro;
    ro.postures = opt.reference_postures;
    ro.whole_body = opt.robot_whole_body;
    ro.body = setup.robot_path;
    postures = robot_references_along_the_box<S>(
        setup.q_robot_start,
        [along = PathMotion::lift(path)](double w) { return human_configuration<S>(along.on_path(w)); }, ro);
  } else {
    const rbd::Configuration<Robot> q_robot_high =
        opt.robot_whole_body ? setup.continue_to(setup.q_robot_start, setup.p_box_low, setup.p_box_high,
                                                 control::Agent::robot, setup.robot_path)
                             : setup.high.inputs.q_robot;
    postures = {setup.q_robot_start.s, q_robot_high.s};
  }
  return postures;
}

// The references file that `ergolift-rt run --references` reads (SimOptions::references_out),
// written before the robot computer starts.
template <class S>
void write_robot_references(const std::string& path, const std::vector<Eigen::VectorXd>& postures) {
  if (path.empty()) return;
  const std::vector<std::string> names(S::Robot::joint_names.begin(), S::Robot::joint_names.end());
  scenario::write_references(path, scenario::robot_references(names, postures));
}

}  // namespace ergolift::sim
