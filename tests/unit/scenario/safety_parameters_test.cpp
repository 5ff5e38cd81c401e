// The robot computer's safety parameters from a parameters file (the keys of a scenario's
// `parameters:`): the file's values over the compiled-in defaults, and every bad value one
// error line naming the file, the key and the value.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "ergolift/config/controller_config.hpp"
#include "ergolift/config/safety_config.hpp"
#include "ergolift/gen/paper/scenario.hpp"
#include "ergolift/scenario/parameters.hpp"

namespace {

namespace fs = std::filesystem;
using Paper = ergolift::gen::paper::Scenario;

ergolift::safety::SafetyParameters read(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("ergolift_safety_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  const auto set = ergolift::scenario::read_parameters_file(p.string(), ergolift::config::generated_parameters<Paper>());
  return ergolift::config::safety_parameters(set, p.string() + ": ");
}

std::string error_of(const std::string& name, const std::string& text) {
  try {
    read(name, text);
  } catch (const ergolift::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SafetyParameters, TheDefaultsAreTheSupervisorsAndAFileSetsThem) {
  const ergolift::safety::SafetyParameters compiled = read("empty.yaml", "{}\n");
  const ergolift::safety::SafetyParameters defaults;
  EXPECT_EQ(compiled.supervisor.hold_ticks, defaults.supervisor.hold_ticks);
  EXPECT_EQ(compiled.supervisor.hold_ticks, 500);
  EXPECT_EQ(compiled.supervisor.references_ticks, 5);
  EXPECT_EQ(compiled.person.max_shoe_force, 3000.0);
  EXPECT_LT(compiled.person.release_load_fraction, 0.0);  // the release watch off
  EXPECT_EQ(compiled.encoder_tolerance, defaults.encoder_tolerance);
  EXPECT_EQ(compiled.torque_rate_limit, defaults.torque_rate_limit);
  const auto set = read("set.yaml",
                        "supervisor_clamp_ticks: 7\nperson_release_load_fraction: 0.25\ntorque_rate_limit: 40\n"
                        "reference_tolerance: 0.1\n");
  EXPECT_EQ(set.supervisor.clamp_ticks, 7);
  EXPECT_EQ(set.person.release_load_fraction, 0.25);
  EXPECT_EQ(set.torque_rate_limit, 40.0);
  EXPECT_EQ(set.reference_tolerance, 0.1);
  EXPECT_EQ(set.supervisor.recover_ticks, compiled.supervisor.recover_ticks);
}

TEST(SafetyParameters, BadValuesGiveOneLineNamingTheFileTheKeyAndTheValue) {
  const struct {
    const char* text;
    const char* expected;
  } cases[] = {
      {"supervisor_hold_ticks: 0\n", "supervisor_hold_ticks: expected a whole number of ticks from 1 to 1000000, got 0"},
      {"supervisor_clamp_ticks: 2.5\n", "supervisor_clamp_ticks: expected a whole number of ticks from 1 to 1000000, got 2.5"},
      {"supervisor_recover_ticks: 1e9\n", "supervisor_recover_ticks: expected a whole number of ticks from 1 to 1000000, got 1e+09"},
      {"supervisor_overrun_ticks: -3\n", "supervisor_overrun_ticks: expected a whole number of ticks"},
      {"encoder_tolerance: 0\n", "encoder_tolerance: must be positive, got 0"},
      {"reference_tolerance: -0.1\n", "reference_tolerance: must be positive, got -0.1"},
      {"box_tilt_tolerance: 0\n", "box_tilt_tolerance: must be positive, got 0"},
      {"supervisor_box_tilt_ticks: 0.5\n", "supervisor_box_tilt_ticks: expected a whole number of ticks"},
      {"person_max_shoe_force: 0\n", "person_max_shoe_force: must be positive, got 0"},
      {"person_release_load_fraction: 1.5\n", "person_release_load_fraction: must be below 1 (negative: off), got 1.5"},
      {"torque_rate_limit: -1\n", "torque_rate_limit: must be zero (no limit) or positive, got -1"},
      {"torque_rate_limit: nan\n", "torque_rate_limit"},
      {"supervisor_hold_tick: 5\n", "unknown key 'supervisor_hold_tick'"},
  };
  int i = 0;
  for (const auto& c : cases) {
    const std::string name = "bad" + std::to_string(i++) + ".yaml";
    const std::string e = error_of(name, c.text);
    EXPECT_NE(e.find(c.expected), std::string::npos) << c.text << " gave: " << e;
    EXPECT_NE(e.find(name), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

// The controller's ladder (its simpler problem and its hold) from the same file.
TEST(SafetyParameters, TheControllersLadderComesFromTheFileAndBadValuesAreOneLine) {
  const fs::path dir = fs::temp_directory_path() / ("ergolift_ladder_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  auto controller = [&](const std::string& name, const std::string& text) {
    const fs::path p = dir / name;
    std::ofstream(p) << text;
    const auto set = ergolift::scenario::read_parameters_file(p.string(), ergolift::config::generated_parameters<Paper>());
    return ergolift::config::controller_parameters<Paper>(set, p.string(), p.string() + ": ");
  };
  const auto defaults = controller("defaults.yaml", "{}\n");
  EXPECT_EQ(defaults.relaxed_task_weight, 1e4);
  EXPECT_EQ(defaults.qp_failure_hold_ticks, 10);
  EXPECT_EQ(defaults.reference_speed_fraction, 0.5);
  const auto set = controller("set.yaml", "relaxed_task_weight: 0\nqp_failure_hold_ticks: 3\n");
  EXPECT_EQ(set.relaxed_task_weight, 0.0);
  EXPECT_EQ(set.qp_failure_hold_ticks, 3);
  const struct {
    const char* text;
    const char* expected;
  } cases[] = {
      {"relaxed_task_weight: -1\n", "relaxed_task_weight: must be non-negative"},
      {"relaxed_task_weight: inf\n", "relaxed_task_weight"},
      {"qp_failure_hold_ticks: 2.5\n", "qp_failure_hold_ticks: must be a whole number of ticks"},
      {"reference_speed_fraction: 0\n", "reference_speed_fraction: must be above 0 and at most 1"},
      {"reference_speed_fraction: 1.5\n", "reference_speed_fraction: must be above 0 and at most 1"},
      {"qp_failure_hold_ticks: -1\n", "qp_failure_hold_ticks: must be a whole number of ticks"},
  };
  int i = 0;
  for (const auto& c : cases) {
    const std::string name = "ladder" + std::to_string(i++) + ".yaml";
    std::string e;
    try {
      controller(name, c.text);
    } catch (const ergolift::InputError& x) {
      e = x.what();
    }
    EXPECT_NE(e.find(c.expected), std::string::npos) << c.text << " gave: " << e;
    EXPECT_NE(e.find(name), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
  fs::remove_all(dir);
}

}  // namespace
