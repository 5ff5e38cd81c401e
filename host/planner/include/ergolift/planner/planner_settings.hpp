#pragma once
// The posture planner's settings: the torque weights of the cost, the placement of the
// agents around the box, and the tolerances and budgets of the solver stages
// (posture_planner.hpp). The scenario's planner_torque_weight_* parameters override the
// weights (static_problem.hpp).
#include "ergolift/scenario/defaults.hpp"

namespace ergolift::planner {

struct PlannerSettings {
  double torque_weight_robot = scenario::defaults::planner_torque_weight_robot[0];
  double torque_weight_human = scenario::defaults::planner_torque_weight_human[0];
  // Layout (the scenario has no placement): the box at x = y = 0 with the box frame's axes;
  // each agent's feet centred this far behind the midpoint of its handles, facing them.
  double robot_standoff = 0.30;  // m
  double human_standoff = 0.35;  // m
  double tolerance = 1e-6;       // accepted constraint residual (m, rad, N, N m)
  int max_evaluations = 3000;    // per NLopt stage
  // Constraint tolerance given to SLSQP and AUGLAG (scaled rows: m, rad, 100 N, 100 N m).
  // NLopt returns the best point it saw *within* this tolerance; SLSQP's iterates approach
  // the constraints only to about 1e-8, so with a tighter one it hands back its feasible
  // start however far it got (the cold posture at 0.35 m: cost 368 075 returned against
  // 16 969 reached). The projection afterwards brings the answer to `tolerance`.
  double nlopt_constraint_tolerance = 1e-7;
  // SLSQP over the postures alone first, the wrenches from the static wrench QP at each
  // posture (the reduced problem); the full problem only when that does not end feasible.
  bool reduced = true;
};

}  // namespace ergolift::planner
