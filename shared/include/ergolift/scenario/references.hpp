#pragma once
// The references file: the reference postures that trajectory advancement moves between,
// as `ergolift plan` writes them. Format: models/scenarios/README.md, "References file".
#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

namespace ergolift::scenario {

struct ReferencePosture {
  double height = 0.0;             // the box height this posture holds (m)
  Eigen::VectorXd robot_joints;    // in the order of the names passed to the reader
};

// Reads every posture's robot joint positions, by name; throws ergolift::InputError with
// one line naming the file, the line and the field.
std::vector<ReferencePosture> read_references(const std::string& path,
                                              const std::vector<std::string_view>& robot_joints);

}  // namespace ergolift::scenario
