#pragma once
// The postures of a references file written by `ergolift plan` (format:
// models/scenarios/README.md, "References file"), whole: for a lift from the planner's
// postures, the sim needs the box's pose and both agents' base poses and joints at each
// height, not only the robot's joints that the controller reads (config/references.hpp).
#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

namespace ergolift::sim {

struct PlannedAgent {
  Eigen::Vector3d p_IB = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_IB = Eigen::Matrix3d::Identity();
  Eigen::VectorXd s;  // in the order of the names passed to the reader
};

struct PlannedPosture {
  double height = 0.0;  // m
  Eigen::Vector3d p_box = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_box = Eigen::Matrix3d::Identity();
  PlannedAgent robot, human;
};

// Every posture, by joint name. The heights must rise evenly (the built-in motions travel the
// postures as evenly spaced nodes of one path), with at least two of them. Throws
// ergolift::InputError with one line naming the file, the line, the field and the value.
std::vector<PlannedPosture> read_planned_postures(const std::string& path,
                                                  const std::vector<std::string_view>& robot_joints,
                                                  const std::vector<std::string_view>& human_joints);

}  // namespace ergolift::sim
