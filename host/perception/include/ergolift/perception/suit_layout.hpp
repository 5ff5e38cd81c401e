#pragma once
// Where the suit's sensors and the shoes sit on a human model: an IMU on every model frame
// whose name ends in "_imu", and two shoes (left first, as the estimator expects) with a
// front and a rear FT sensor each. The stream, the simulator's suit and the tests use the
// same list, so that a recording, a simulated suit and a DDS subscriber agree on the order.
#include <string>
#include <vector>

#include "ergolift/perception/recording.hpp"

namespace ergolift::perception {

template <class Model>
std::vector<std::string> imu_frames() {
  std::vector<std::string> out;
  for (const auto& name : Model::frame_names)
    if (name.size() > 4 && name.substr(name.size() - 4) == "_imu") out.emplace_back(name);
  return out;
}

inline std::vector<ShoeChannels> default_shoe_channels() {
  return {{"l_shoe", "l_shoe_front_ft", "l_shoe_rear_ft"}, {"r_shoe", "r_shoe_front_ft", "r_shoe_rear_ft"}};
}

}  // namespace ergolift::perception
