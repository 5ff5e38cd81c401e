// The parameters file the robot computer reads over its compiled-in parameters, and the
// controller's parameters built from it: the keys of a scenario's `parameters:`, each checked,
// every bad file one error line naming the file and the key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "ergolift/config/controller_config.hpp"
#include "ergolift/gen/paper/scenario.hpp"
#include "ergolift/scenario/defaults.hpp"
#include "ergolift/scenario/parameters.hpp"

namespace {

namespace fs = std::filesystem;
namespace scenario = ergolift::scenario;
using Paper = ergolift::gen::paper::Scenario;

fs::path write(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("ergolift_params_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

std::string error_of(const std::string& name, const std::string& text) {
  const fs::path p = write(name, text);
  try {
    const auto set = scenario::read_parameters_file(p.string(), ergolift::config::generated_parameters<Paper>());
    ergolift::config::controller_parameters<Paper>(set, p.string(), p.string() + ": ");
  } catch (const ergolift::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ParametersFile, SetsTheKeysItNamesAndKeepsTheCompiledInOthers) {
  const fs::path p = write("good.yaml", "advancement_gain: 1500\nrobot_momentum_gain: [1, 2, 3, 4, 5, 6]\n");
  const auto set = scenario::read_parameters_file(p.string(), ergolift::config::generated_parameters<Paper>());
  const auto params = ergolift::config::controller_parameters<Paper>(set, p.string(), p.string() + ": ");
  EXPECT_EQ(params.advancement_gain, 1500.0);
  EXPECT_EQ(params.robot_momentum_gain(5), 6.0);
  // The rest are the generated scenario's (paper.yaml sets the posture momentum gain to 16).
  EXPECT_EQ(params.robot_posture_momentum_gain, 16.0);
  EXPECT_EQ(params.period, scenario::defaults::control_period[0]);
}

TEST(ParametersFile, TheGraspsLeastCompressionIsThePapersTwentyNewtons) {
  const auto params = ergolift::config::controller_parameters<Paper>(
      ergolift::config::generated_parameters<Paper>(), "paper", "paper: ");
  int grasps = 0;
  for (int i = 0; i < Paper::n_contacts; ++i) {
    if (Paper::contacts[i].kind != ergolift::control::ContactKind::grasp) continue;
    ++grasps;
    EXPECT_GE(params.cones[i].min_normal_force, scenario::defaults::grasp_min_normal_force);
  }
  EXPECT_EQ(grasps, 4);
  EXPECT_EQ(scenario::defaults::grasp_min_normal_force, 20.0);
}

TEST(ParametersFile, BadFilesGiveOneLineNamingTheFileAndTheKey) {
  struct Case {
    const char* text;
    const char* expected;
  };
  const Case cases[] = {
      {"advancement_gainn: 1\n", "unknown key 'advancement_gainn'"},
      {"robot_momentum_gain: [1, 2, 3]\n", "robot_momentum_gain: expected 6 values, got 3"},
      {"advancement_gain: fast\n", "advancement_gain: expected a finite number, got 'fast'"},
      {"advancement_gain: .nan\n", "advancement_gain: expected a finite number"},
      {"wrench_regularization: 0\n", "wrench_regularization: must be positive"},
      {"robot_posture_momentum_gain: -1\n", "robot_posture_momentum_gain: must be non-negative"},
      {"- advancement_gain\n", "expected a map of parameter names"},
      {"advancement_gain: [1\n", "malformed YAML"},
  };
  int i = 0;
  for (const Case& c : cases) {
    const std::string name = "bad" + std::to_string(i++) + ".yaml";
    const std::string e = error_of(name, c.text);
    EXPECT_NE(e.find(name), std::string::npos) << c.text << " -> " << e;
    EXPECT_NE(e.find(c.expected), std::string::npos) << c.text << " -> " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
  EXPECT_NE(error_of("../missing-dir/none.yaml", "").find("cannot open"), std::string::npos);
}

}  // namespace
