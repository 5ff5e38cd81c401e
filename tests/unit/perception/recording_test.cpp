// Recording files: round trip, and each kind of bad input: truncated files, malformed
// lines, and the sample-level problems the estimator survives (non-unit and NaN
// quaternions, missing sensors, timestamps going backwards).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "ergolift/gen/paper/human/model.hpp"
#include "ergolift/perception/human_estimator.hpp"
#include "ergolift/input_error.hpp"
#include "ergolift/perception/recording.hpp"
#include "ergolift/perception/sample_checks.hpp"
#include "ergolift/perception/synthetic.hpp"
#include "ik_support.hpp"

namespace {

using namespace ergolift::perception;
using ergolift::InputError;
using Human = ergolift::gen::paper::human::Model;
namespace fs = std::filesystem;

fs::path temp_file(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "ergolift_perception_test";
  fs::create_directories(dir);
  return dir / (std::to_string(::getpid()) + "_" + name);
}

Recording small_recording(double duration = 0.2) {
  SyntheticSettings s;
  s.duration = duration;
  ergolift::rbd::Configuration<Human> q0;
  q0.p_IB = {0, 0, 1};
  SyntheticHuman<Human> human(SyntheticHuman<Human>::default_motion(2), q0, ergolift::rbd::frame_index<Human>("l_sole"));
  s.shoe_loaded = {true, false};
  return human.record(test::imu_frames<Human>(), test::shoe_channels(), s);
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_text(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// The message of the InputError thrown by reading `text` as a recording.
std::string error_of(const std::string& text) {
  const fs::path p = temp_file("bad.rec");
  write_text(p, text);
  try {
    read_recording(p.string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Recording, RoundTripIsExact) {
  const Recording rec = small_recording();
  const fs::path p = temp_file("round.rec");
  write_recording(p.string(), rec);
  EXPECT_FALSE(fs::exists(p.string() + ".tmp"));
  const Recording back = read_recording(p.string());
  ASSERT_EQ(back.sensor_frames, rec.sensor_frames);
  ASSERT_EQ(back.shoes.size(), 2u);
  EXPECT_EQ(back.shoes[1].rear_frame, "r_shoe_rear_ft");
  ASSERT_EQ(back.frames.size(), rec.frames.size());
  for (std::size_t i = 0; i < rec.frames.size(); ++i) {
    EXPECT_EQ(back.frames[i].t, rec.frames[i].t);
    for (std::size_t k = 0; k < rec.sensor_frames.size(); ++k) {
      EXPECT_EQ(back.frames[i].imus[k].q_IS.coeffs(), rec.frames[i].imus[k].q_IS.coeffs());
      EXPECT_EQ(back.frames[i].imus[k].omega_S, rec.frames[i].imus[k].omega_S);
      EXPECT_EQ(back.frames[i].imus[k].acc_S, rec.frames[i].imus[k].acc_S);
    }
    EXPECT_EQ(back.frames[i].shoes[0].wrench_front, rec.frames[i].shoes[0].wrench_front);
  }
}

TEST(Recording, TruncatedAndMalformedFilesNameTheLine) {
  const Recording rec = small_recording(0.05);
  const fs::path p = temp_file("ok.rec");
  write_recording(p.string(), rec);
  const std::string text = read_text(p);

  // Cut in the middle of the last data line: a field count error on that line.
  const std::size_t end = text.rfind("end\n");
  const std::string cut = text.substr(0, end - 40);
  const int last_line = static_cast<int>(std::count(cut.begin(), cut.end(), '\n')) + 1;
  const std::string e1 = error_of(cut);
  EXPECT_NE(e1.find(":" + std::to_string(last_line) + ": expected "), std::string::npos) << e1;
  // Cut at a line boundary: the missing end line is reported.
  const std::string e2 = error_of(text.substr(0, end));
  EXPECT_NE(e2.find("truncated"), std::string::npos) << e2;
  // A bad number names the field and the value.
  std::string bad = text;
  const std::size_t data = bad.find("data\n") + 5;
  const std::size_t second_field = bad.find(' ', data) + 1;
  bad.replace(second_field, 1, "x");
  const std::string e3 = error_of(bad);
  EXPECT_NE(e3.find(rec.sensor_frames[0] + ".valid"), std::string::npos) << e3;
  EXPECT_NE(e3.find("'x"), std::string::npos) << e3;
  EXPECT_NE(error_of("ergolift-recording 1\nsensor a\nbogus key\n").find(":3: unknown header key 'bogus'"),
            std::string::npos);
  EXPECT_NE(error_of("something else\n").find(":1: expected the first line"), std::string::npos);
  EXPECT_NE(error_of("ergolift-recording 1\nsensor a\n").find("truncated"), std::string::npos);
  EXPECT_NE(error_of("ergolift-recording 1\nsensor a\ndata\n0 1 1 0 0 0 0 0 0 0 0 0 nan nan abc\nend\n")
                .find(":4: field 'a.pz': 'abc' is not a number"),
            std::string::npos);
  EXPECT_THROW(read_recording(temp_file("missing.rec").string()), InputError);
}

TEST(SampleChecks, MarkBadSamplesAndDropFramesGoingBackInTime) {
  Recording rec = small_recording(0.1);
  SampleDiagnostics d;
  rec.frames[2].imus[0].q_IS.coeffs() *= 1.1;  // not unit
  rec.frames[3].imus[1].q_IS.w() = std::nan("");
  rec.frames[4].imus[2].valid = false;  // missing
  rec.frames[5].imus[3].omega_S.x() = INFINITY;
  rec.frames[6].shoes[0].wrench_rear[2] = std::nan("");
  rec.frames[7].t = rec.frames[5].t;  // backwards
  double last = -1.0;
  int kept = 0;
  for (auto& f : rec.frames) {
    if (check_frame(f, last, rec, "test:" + std::to_string(f.source_line), d)) {
      last = f.t;
      ++kept;
    }
  }
  EXPECT_FALSE(rec.frames[2].imus[0].valid);
  EXPECT_FALSE(rec.frames[3].imus[1].valid);
  EXPECT_FALSE(rec.frames[5].imus[3].valid);
  EXPECT_FALSE(rec.frames[6].shoes[0].valid);
  EXPECT_TRUE(rec.frames[2].imus[1].valid);
  const auto count = [&](SampleIssue i) { return d.counts[static_cast<int>(i)]; };
  EXPECT_EQ(count(SampleIssue::quaternion_not_unit), 1u);
  EXPECT_EQ(count(SampleIssue::quaternion_not_finite), 1u);
  EXPECT_EQ(count(SampleIssue::sensor_missing), 1u);
  EXPECT_EQ(count(SampleIssue::rate_not_finite), 1u);
  EXPECT_EQ(count(SampleIssue::wrench_not_finite), 1u);
  EXPECT_EQ(count(SampleIssue::time_not_increasing), 1u);
  EXPECT_EQ(d.frames_dropped, 1u);
  EXPECT_EQ(kept, static_cast<int>(rec.frames.size()) - 1);
  EXPECT_NE(d.summary().find("quaternion_not_unit: 1 (first: test:2 sensor " + rec.sensor_frames[0]), std::string::npos)
      << d.summary();
}

TEST(HumanEstimator, KeepsRunningOnWhatIsValid) {
  Recording rec = small_recording(1.0);
  for (std::size_t i = 20; i < 30; ++i) rec.frames[i].imus[5].q_IS.coeffs().setConstant(std::nan(""));
  rec.frames[40].t = rec.frames[39].t - 0.5;
  auto est = std::make_unique<HumanEstimator<Human>>(rec, HumanEstimatorSettings{}, "synthetic");
  ergolift::msg::HumanState state;
  int processed = 0;
  for (auto& f : rec.frames) {
    if (est->step(f, state)) ++processed;
    EXPECT_EQ(ergolift::msg::check(state), ergolift::msg::HumanStateCheck::ok);
  }
  EXPECT_EQ(processed, static_cast<int>(rec.frames.size()) - 1);
  EXPECT_EQ(est->diagnostics().counts[static_cast<int>(SampleIssue::quaternion_not_finite)], 10u);
  EXPECT_TRUE(state.flags & ergolift::msg::kLeftFootContact);
  EXPECT_FALSE(state.flags & ergolift::msg::kRightFootContact);
  // The shoes carry the weight: the vertical momentum rate is about zero.
  EXPECT_NEAR(state.momentum_rate_G[2], 0.0, 1e-6 * Human::total_mass);
}

TEST(HumanEstimator, UnknownFramesAreReportedByName) {
  Recording rec;
  rec.sensor_frames = {"pelvis_imu", "tail_imu"};
  try {
    HumanEstimator<Human> est(rec, HumanEstimatorSettings{}, "walk.rec");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("walk.rec: sensor frame 'tail_imu'"), std::string::npos) << e.what();
  }
}

}  // namespace
