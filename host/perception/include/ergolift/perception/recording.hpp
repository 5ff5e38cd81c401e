#pragma once
// Inertial-suit and force-shoe recordings: the in-memory form and the text file format
// (documented in host/perception/README.md, "Recording format").
//
// Units and frames: time in s; the orientation q_IS of sensor S in the inertial frame I
// (z up), w first in files; angular velocity omega_S and specific force acc_S (what an
// accelerometer reads: a - g) in the sensor frame; optional position p_IS in I; shoe
// wrenches [f; tau] at the FT sensor frame's origin, in the FT sensor frame (as the
// iFeel shoes report them).
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ergolift::perception {

using Vector6d = Eigen::Matrix<double, 6, 1>;

struct ImuSample {
  bool valid = false;                 // false: the sensor is missing from this frame
  Eigen::Quaterniond q_IS = Eigen::Quaterniond::Identity();
  Eigen::Vector3d omega_S = Eigen::Vector3d::Zero();   // rad/s
  Eigen::Vector3d acc_S = Eigen::Vector3d::Zero();     // m/s^2, specific force
  bool has_position = false;          // true when p_IS is measured (e.g. MVNX segments)
  Eigen::Vector3d p_IS = Eigen::Vector3d::Zero();      // m
};

struct ShoeSample {
  bool valid = false;
  Vector6d wrench_front = Vector6d::Zero();  // [f; tau] in the front FT frame (N, N m)
  Vector6d wrench_rear = Vector6d::Zero();   // [f; tau] in the rear FT frame
};

struct ShoeChannels {
  std::string name;         // e.g. l_shoe
  std::string front_frame;  // model frame of the front FT sensor, e.g. l_shoe_front_ft
  std::string rear_frame;   // e.g. l_shoe_rear_ft
};

struct RecordingFrame {
  double t = 0.0;
  std::vector<ImuSample> imus;    // one per Recording::sensor_frames, same order
  std::vector<ShoeSample> shoes;  // one per Recording::shoes, same order
  int source_line = 0;            // line (text files) or frame index (MVNX) it came from
};

struct Recording {
  std::vector<std::string> sensor_frames;  // model frame each IMU is attached to
  std::vector<ShoeChannels> shoes;
  std::vector<RecordingFrame> frames;
};

// Reads a recording file; throws InputError naming the file and line on any syntax
// error (truncated line, bad number, unknown header key, count mismatch).
Recording read_recording(const std::string& path);

// Writes a recording (to path + ".tmp", renamed on success; no partial file on error).
void write_recording(const std::string& path, const Recording& recording);

}  // namespace ergolift::perception
