#pragma once
// The planner's postures (planned_postures.hpp) made denser for the closed loop
// (closed_loop_setup.hpp reads them, reference_sources.hpp turns them into the person's path
// and the robot's references): the controller's references and the person's motion go
// through every node, and the planner's sweeps are coarser than the hands may drift.
#include <vector>

#include <Eigen/Geometry>

#include "ergolift/sim/planned_postures.hpp"
#include "ergolift/sim/posture_at_handles.hpp"

namespace ergolift::sim {

namespace refined_plan_detail {

inline PlannedAgent blend(const PlannedAgent& a, const PlannedAgent& b, double f) {
  PlannedAgent c;
  c.p_IB = (1.0 - f) * a.p_IB + f * b.p_IB;
  c.R_IB = Eigen::Quaterniond(a.R_IB).slerp(f, Eigen::Quaterniond(b.R_IB)).toRotationMatrix();
  c.joints = (1.0 - f) * a.joints + f * b.joints;
  return c;
}

// The agent's blended posture moved the least that puts its soles where they are and its
// hands at the handles of the box of `at`.
template <class S, class Model>
PlannedAgent at_the_handles(const PlannedAgent& a, const PlannedPosture& at, control::Agent agent,
                            const PostureOptions& options) {
  rbd::Configuration<Model> q;
  q.p_IB = a.p_IB;
  q.R_IB = a.R_IB;
  q.s = a.joints;
  q = posture_at_handles<S>(agent, q, handle_positions<S>(agent, at.p_box, at.R_box), options);
  PlannedAgent out;
  out.p_IB = q.p_IB;
  out.R_IB = q.R_IB;
  out.joints = q.s;
  return out;
}

}  // namespace refined_plan_detail

// Between neighbouring planned postures, `subdivisions` − 1 more: each the blend of its
// neighbours (joints and base positions linearly, base orientations by slerp, the box on
// the line between) moved the least, in the weighted norm, that puts the soles where they
// are and the hands at the handles (posture_at_handles.hpp without its balance row: the
// planned postures balance with the box's load). A blend alone left the person's hands
// 21.6 mm off the robot's reference hands, and the lift failed at 1.8 s.
template <class S>
std::vector<PlannedPosture> refine_planned(const std::vector<PlannedPosture>& planned, int subdivisions) {
  using refined_plan_detail::at_the_handles;
  using refined_plan_detail::blend;
  PostureOptions free;
  free.balance = false;
  free.knee_start = 0.0;  // the planned knees as they are
  free.trunk_weight = 1.0;
  std::vector<PlannedPosture> out{planned.front()};
  for (std::size_t k = 0; k + 1 < planned.size(); ++k) {
    const PlannedPosture& a = planned[k];
    const PlannedPosture& b = planned[k + 1];
    for (int i = 1; i < subdivisions; ++i) {
      const double f = static_cast<double>(i) / subdivisions;
      PlannedPosture m;
      m.height = (1.0 - f) * a.height + f * b.height;
      m.p_box = (1.0 - f) * a.p_box + f * b.p_box;
      m.R_box = Eigen::Quaterniond(a.R_box).slerp(f, Eigen::Quaterniond(b.R_box)).toRotationMatrix();
      m.robot = at_the_handles<S, typename S::Robot>(blend(a.robot, b.robot, f), m, control::Agent::robot, free);
      m.human = at_the_handles<S, typename S::Human>(blend(a.human, b.human, f), m, control::Agent::human, free);
      out.push_back(m);
    }
    out.push_back(b);
  }
  return out;
}

}  // namespace ergolift::sim
