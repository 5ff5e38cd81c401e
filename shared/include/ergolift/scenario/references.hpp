#pragma once
// The references file: the reference postures that trajectory advancement moves between.
// `ergolift plan` writes them whole (box, both agents' bases, joints and torques, the
// contacts' wrenches); the simulator and the robot computer write the robot's joints only,
// which is all the controller reads. One type, one reader, one writer.
// Format: models/scenarios/README.md, "References file".
#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ergolift::scenario {

inline constexpr std::string_view kReferencesFormat = "ergolift-references-1";

struct AgentReference {
  Eigen::Vector3d p_IB = Eigen::Vector3d::Zero();      // the base's pose (when poses are held)
  Eigen::Matrix3d R_IB = Eigen::Matrix3d::Identity();
  Eigen::VectorXd joints;   // in the order of References::robot_joints / human_joints
  Eigen::VectorXd torques;  // empty: none written (the reader does not read them back)
};

struct ContactReference {  // written for the reader of the file; not read back
  std::string name;
  Eigen::Vector3d p_IC = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_IC = Eigen::Matrix3d::Identity();
  Eigen::Matrix<double, 6, 1> wrench = Eigen::Matrix<double, 6, 1>::Zero();  // force, torque
};

struct ReferencePosture {
  double height = 0.0;  // the box height this posture holds (m); 0 when the file has none
  Eigen::Vector3d p_box = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_box = Eigen::Matrix3d::Identity();
  AgentReference robot, human;
  std::optional<double> cost, residual;  // the planner's, written only
  std::vector<ContactReference> contacts;
};

struct References {
  std::string scenario;       // the scenario's name; empty: not written
  std::string scenario_file;  // empty: not written
  std::optional<std::array<double, 2>> torque_weights;  // {robot, human}, the planner's
  bool poses = false;         // heights, the box's and the bases' poses are held
  std::vector<std::string> robot_joints;
  std::vector<std::string> human_joints;  // empty: the person is not held
  std::vector<ReferencePosture> postures;
};

// What a reader of the file needs; everything it asks for is required.
struct ReferencesRequest {
  std::vector<std::string_view> robot_joints;
  std::vector<std::string_view> human_joints;  // empty: the person is not read
  bool poses = false;           // heights, the box's pose and the bases' poses
  std::size_t min_postures = 1;
  bool even_heights = false;    // the heights rise evenly (a path of evenly spaced nodes)
  // The scenario the reader's kernels were generated from: a file's `scenario:` key, when
  // present, must name it (postures of another robot's joints must not pass by name alone).
  // Empty: not checked.
  std::string_view scenario;
};

// Throws ergolift::InputError with one line naming the file, the line, the field and the
// value. A `format:` key, when present, must be kReferencesFormat; a `scenario:` key must
// be ReferencesRequest::scenario when that is set.
References read_references(const std::string& path, const ReferencesRequest& request);

// What the controller reads: the robot's joint positions of every posture, by name.
std::vector<Eigen::VectorXd> read_robot_postures(const std::string& path,
                                                 const std::vector<std::string_view>& robot_joints,
                                                 std::string_view scenario = {});

// What the controller's side writes: the robot's joints only.
References robot_references(const std::vector<std::string>& robot_joints,
                            const std::vector<Eigen::VectorXd>& postures);

// The file's text: the poses, the person, torques, contacts and the planner's figures only
// where `references` holds them; numbers to the last digit (%.17g) so that a posture read
// back is the posture written.
std::string format_references(const References& references);

// Written atomically (write_file_atomically); throws ergolift::InputError naming the file.
void write_references(const std::string& path, const References& references);

}  // namespace ergolift::scenario
