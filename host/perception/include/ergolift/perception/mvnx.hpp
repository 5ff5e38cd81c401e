#pragma once
// Xsens MVNX files (MVN Analyze XML export): the subset the estimator uses.
//
// Read: the subject's frame rate, the segment and sensor labels, and every frame of type
// "normal" (calibration frames such as "identity", "tpose", "tpose-isb" are skipped) with
//   <orientation>             4 per segment, quaternion w x y z, segment in the global frame
//   <position>                3 per segment, m
//   <angularVelocity>         3 per segment, rad/s, global frame (optional)
//   <sensorFreeAcceleration>  3 per sensor, m/s^2 without gravity, global frame (optional)
//   <sensorOrientation>       4 per sensor, w x y z (optional)
// The global frame is Xsens' (z up, x forward at calibration), the frame time is the
// attribute time in milliseconds. Every count is checked; errors name the file, the line
// and the element.
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ergolift/perception/recording.hpp"

namespace ergolift::perception {

struct MvnxFrame {
  double t = 0.0;  // s
  int index = 0;
  int line = 0;    // line of the <frame> element
  std::vector<Eigen::Quaterniond> segment_orientation;
  std::vector<Eigen::Vector3d> segment_position;
  std::vector<Eigen::Vector3d> segment_angular_velocity;  // empty if the file has none
  std::vector<Eigen::Vector3d> sensor_free_acceleration;  // empty if the file has none
  std::vector<Eigen::Quaterniond> sensor_orientation;     // empty if the file has none
};

struct Mvnx {
  double frame_rate = 0.0;  // Hz
  std::vector<std::string> segments;
  std::vector<std::string> sensors;
  std::vector<MvnxFrame> frames;
};

Mvnx read_mvnx(const std::string& path);

// Writes the subset above (used to make test files; no partial file on error).
void write_mvnx(const std::string& path, const Mvnx& mvnx);

// A recording whose IMU k is segment mapping[k].first attached to model frame
// mapping[k].second: segment orientation, its angular velocity in the segment frame (from
// the file, else by differences of orientations), and the specific force of the sensor of
// the same label (free acceleration + 9.81 m/s^2 up, in the segment frame) where there is
// one. with_positions: also the segment positions (has_position). No shoes.
Recording to_recording(const Mvnx& mvnx, const std::vector<std::pair<std::string, std::string>>& mapping,
                       bool with_positions, const std::string& path_for_errors);

}  // namespace ergolift::perception
