// The MVNX reader on small files written here: segment orientations and positions,
// angular velocities, sensor free accelerations; calibration frames skipped; malformed
// XML, wrong counts and bad numbers reported with the line and element.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "ergolift/input_error.hpp"
#include "ergolift/perception/mvnx.hpp"

namespace {

using namespace ergolift::perception;
using ergolift::InputError;
namespace fs = std::filesystem;

fs::path temp_file(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "ergolift_perception_test";
  fs::create_directories(dir);
  return dir / (std::to_string(::getpid()) + "_" + name);
}

Mvnx small_mvnx(int n_frames = 5) {
  Mvnx m;
  m.frame_rate = 60.0;
  m.segments = {"Pelvis", "T8", "RightUpperArm"};
  m.sensors = {"Pelvis", "RightUpperArm"};
  for (int i = 0; i < n_frames; ++i) {
    MvnxFrame f;
    f.t = i / 60.0;
    f.index = i;
    const double a = 0.1 * i;
    f.segment_orientation = {Eigen::Quaterniond(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ())),
                             Eigen::Quaterniond::Identity(),
                             Eigen::Quaterniond(Eigen::AngleAxisd(-a, Eigen::Vector3d::UnitY()))};
    f.segment_position = {{0, 0, 1.0 + 0.01 * i}, {0, 0, 1.3}, {0, -0.2, 1.4}};
    f.segment_angular_velocity = {{0, 0, 6.0}, {0, 0, 0}, {0, -6.0, 0}};
    f.sensor_free_acceleration = {{0.1, 0, 0}, {0, 0, -0.2}};
    m.frames.push_back(f);
  }
  return m;
}

std::string text_of(const Mvnx& m) {
  const fs::path p = temp_file("t.mvnx");
  write_mvnx(p.string(), m);
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string error_of(const std::string& text) {
  const fs::path p = temp_file("bad.mvnx");
  std::ofstream(p) << text;
  try {
    read_mvnx(p.string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

int line_of(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  return static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n')) + 1;
}

TEST(Mvnx, ReadsWhatItWrote) {
  const Mvnx m = small_mvnx();
  const fs::path p = temp_file("ok.mvnx");
  write_mvnx(p.string(), m);
  const Mvnx back = read_mvnx(p.string());
  EXPECT_EQ(back.frame_rate, 60.0);
  EXPECT_EQ(back.segments, m.segments);
  EXPECT_EQ(back.sensors, m.sensors);
  ASSERT_EQ(back.frames.size(), 5u);
  EXPECT_NEAR(back.frames[3].t, 0.05, 1e-9);
  EXPECT_TRUE(back.frames[3].segment_orientation[2].isApprox(m.frames[3].segment_orientation[2], 1e-8));
  EXPECT_TRUE(back.frames[4].segment_position[0].isApprox(m.frames[4].segment_position[0], 1e-8));
  EXPECT_EQ(back.frames[1].sensor_free_acceleration[1], Eigen::Vector3d(0, 0, -0.2));
}

TEST(Mvnx, SkipsCalibrationFrames) {
  std::string text = text_of(small_mvnx(2));
  const std::string calibration =
      "    <frame time=\"0\" index=\"-1\" type=\"identity\">\n"
      "      <orientation>1 0 0 0</orientation>\n    </frame>\n";
  text.insert(text.find("    <frame time"), calibration);
  const fs::path p = temp_file("calibration.mvnx");
  std::ofstream(p) << text;
  EXPECT_EQ(read_mvnx(p.string()).frames.size(), 2u);
}

TEST(Mvnx, ConvertsToARecordingInTheSegmentFrames) {
  const Mvnx m = small_mvnx();
  const Recording rec = to_recording(m, {{"Pelvis", "pelvis_imu"}, {"RightUpperArm", "r_upper_arm_imu"}}, true, "x");
  ASSERT_EQ(rec.frames.size(), 5u);
  const ImuSample& arm = rec.frames[2].imus[1];
  EXPECT_TRUE(arm.valid);
  EXPECT_TRUE(arm.has_position);
  // Rotation about -y at 6 rad/s, seen in the segment frame (also about -y).
  EXPECT_TRUE(arm.omega_S.isApprox(Eigen::Vector3d(0, -6.0, 0), 1e-9));
  // Specific force: free acceleration + g up, in the segment frame.
  const Eigen::Matrix3d R = m.frames[2].segment_orientation[2].toRotationMatrix();
  EXPECT_TRUE(arm.acc_S.isApprox(R.transpose() * Eigen::Vector3d(0, 0, 9.81 - 0.2), 1e-6));
  EXPECT_THROW(to_recording(m, {{"LeftFoot", "l_foot_imu"}}, false, "x"), InputError);
}

TEST(Mvnx, ErrorsNameTheLineAndElement) {
  const std::string text = text_of(small_mvnx(3));
  // Truncated file: malformed XML.
  const std::string e1 = error_of(text.substr(0, text.size() / 2));
  EXPECT_NE(e1.find("malformed XML"), std::string::npos) << e1;
  // Wrong count in the second frame's <position>.
  std::string bad = text;
  const std::size_t second = bad.find("<position>", bad.find("<position>") + 1);
  bad.insert(second + 10, "0 ");
  const std::string e2 = error_of(bad);
  const int line = line_of(bad, bad.substr(second, 20));
  EXPECT_NE(e2.find(":" + std::to_string(line) + ": <position> has 10 values, expected 9"), std::string::npos) << e2;
  // A bad number.
  std::string nan_text = text;
  const std::size_t o = nan_text.find("<orientation>") + 13;
  nan_text.replace(o, 1, "q");
  const std::string e3 = error_of(nan_text);
  EXPECT_NE(e3.find("<orientation>: 'q"), std::string::npos) << e3;
  // No subject frame rate.
  std::string rate = text;
  rate.replace(rate.find("frameRate"), 9, "frameRat_");
  EXPECT_NE(error_of(rate).find("positive frameRate"), std::string::npos);
  EXPECT_NE(error_of("<other/>").find("not <mvnx>"), std::string::npos);
  EXPECT_THROW(read_mvnx(temp_file("missing.mvnx").string()), InputError);
}

// tinyxml2's message quotes the file's text, line breaks included (found by the MVNX
// fuzzer): the error is still one line.
TEST(Mvnx, MalformedXmlIsOneLineWhateverTheParserQuotes) {
  std::string text = text_of(small_mvnx(2));
  text.insert(text.find("<orientation>") + 13, "1 0 0 0<?xml a\nb?>");
  const std::string e = error_of(text);
  EXPECT_NE(e.find("malformed XML"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

}  // namespace
