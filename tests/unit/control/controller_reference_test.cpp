// The controller's tests on the reference models: iCub 3 (22 driven joints), the 48-DoF
// human (31 driven joints) and the authors' box, read from ../shared/reference.
#include "ergolift/gen/control_reference/controller.hpp"
// (first: the controller is compiled once, in its own library)
#include "controller_tests.hpp"

namespace {

struct ReferenceSetup {
  using S = ergolift::gen::control_reference::Scenario;
  static std::string scenario() { return ERGOLIFT_CONTROL_REFERENCE_SCENARIO; }
  static ergolift::config::ArmJoints robot_arms() {
    return {{"l_shoulder_pitch", "r_shoulder_pitch"}, {"l_elbow", "r_elbow"}};
  }
  static ergolift::config::ArmJoints human_arms() {
    return {{"jLeftShoulder_roty", "jRightShoulder_roty"}, {"jLeftElbow_roty", "jRightElbow_roty"}};
  }
};

}  // namespace

namespace ergolift::test {
INSTANTIATE_TYPED_TEST_SUITE_P(Reference, ControllerTest, ReferenceSetup);
}
