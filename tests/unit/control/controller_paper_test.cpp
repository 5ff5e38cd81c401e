// The controller's tests on the paper's models (models/scenarios/paper.yaml).
#include "ergolift/gen/paper/controller.hpp"
// (first: the controller is compiled once, in its own library)
#include "controller_tests.hpp"

namespace {

struct PaperSetup {
  using S = ergolift::gen::paper::Scenario;
  static std::string scenario() {
    return std::string(ERGOLIFT_SOURCE_DIR) + "/models/scenarios/paper.yaml";
  }
  static ergolift::config::ArmJoints robot_arms() {
    return {{"l_shoulder_pitch", "r_shoulder_pitch"}, {"l_elbow", "r_elbow"}};
  }
  static ergolift::config::ArmJoints human_arms() {
    return {{"l_shoulder_pitch", "r_shoulder_pitch"}, {"l_elbow", "r_elbow"}};
  }
};

}  // namespace

namespace ergolift::test {
INSTANTIATE_TYPED_TEST_SUITE_P(Paper, ControllerTest, PaperSetup);
}
