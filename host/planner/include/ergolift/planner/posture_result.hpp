#pragma once
// What the posture planner returns for one box height (posture_planner.hpp): the variables,
// the cost and torque norms, the worst constraint residual as checked by residual_check.hpp,
// the stage that produced the posture, and the effort spent.
#include <Eigen/Core>
#include <string>

namespace ergolift::planner {

// Where the worst constraint is and by how much.
struct Residual {
  double value = 0.0;  // in the constraint's unit
  std::string constraint;
  std::string unit;
};

struct PostureResult {
  bool feasible = false;
  std::string message;      // what failed, when not feasible
  std::string stage;        // the stage that gave the posture
  double height = 0.0;
  Eigen::VectorXd x;        // the variables (feeds the next warm start)
  double cost = 0.0;        // 1/2 sum w |tau|^2
  double torque_norm_robot = 0.0, torque_norm_human = 0.0;  // |tau| (N m)
  Residual residual;        // the worst constraint residual
  Residual residual_geometric;  // the worst of the poses and joint limits (m, rad)
  int evaluations = 0;
  double seconds = 0.0;
};

}  // namespace ergolift::planner
