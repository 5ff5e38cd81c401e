#pragma once
// Shared by the IK tests and the IK benchmark: sensor lists of the two human models and a
// synthetic run of the estimator against the true motion.
#include <cmath>
#include <string>
#include <vector>

#include "ergolift/perception/human_estimator.hpp"
#include "ergolift/perception/suit_layout.hpp"
#include "ergolift/perception/synthetic.hpp"

namespace ergolift::perception::test {

// Every model frame whose name ends in "_imu".
template <class Model>
std::vector<std::string> imu_frames() {
  return perception::imu_frames<Model>();
}

inline std::vector<ShoeChannels> shoe_channels() { return perception::default_shoe_channels(); }

struct RunErrors {
  double joint_rms = 0.0;        // rad, over joints and frames after the settling time
  double joint_max = 0.0;        // rad
  double base_position_max = 0.0;  // m, relative to the start (the estimate starts standing)
  double base_orientation_max = 0.0;  // rad
  bool limits_respected = true;
  double residual_max = 0.0;
  int frames = 0;
};

// Records a motion (left foot still, its shoe loaded), runs the estimator on it and compares
// with the truth over [from, to).
template <class Model>
RunErrors run_synthetic(const std::vector<JointSinusoid>& motion, const SyntheticSettings& settings,
                        double from, double to = 1e9, const HumanEstimatorSettings& est_settings = {}) {
  using Configuration = rbd::Configuration<Model>;
  Configuration q0;
  q0.p_IB = {0.0, 0.0, 1.0};
  SyntheticHuman<Model> human(motion, q0, ergolift::rbd::frame_index<Model>("l_sole"));
  SyntheticSettings s = settings;
  if (s.shoe_loaded.empty()) s.shoe_loaded = {true, false};
  std::vector<Configuration> truth;
  Recording rec = human.record(imu_frames<Model>(), shoe_channels(), s, &truth);
  auto est = std::make_unique<HumanEstimator<Model>>(rec, est_settings, "synthetic");
  RunErrors e;
  double sum2 = 0.0;
  long n = 0;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  msg::HumanState state;
  for (std::size_t i = 0; i < rec.frames.size(); ++i) {
    est->step(rec.frames[i], state);
    const auto& q = est->ik().configuration();
    if (i == 0) offset = q.p_IB - truth[i].p_IB;
    for (int j = 0; j < Model::n_joints; ++j)
      if (q.s[j] < Model::joint_limits[j].lower - 1e-12 || q.s[j] > Model::joint_limits[j].upper + 1e-12)
        e.limits_respected = false;
    const double t = rec.frames[i].t;
    if (t < from || t >= to) continue;
    for (int j = 0; j < Model::n_joints; ++j) {
      const double d = q.s[j] - truth[i].s[j];
      sum2 += d * d;
      e.joint_max = std::max(e.joint_max, std::abs(d));
      ++n;
    }
    e.base_position_max = std::max(e.base_position_max, (q.p_IB - truth[i].p_IB - offset).norm());
    e.base_orientation_max =
        std::max(e.base_orientation_max, Eigen::AngleAxisd(q.R_IB * truth[i].R_IB.transpose()).angle());
    e.residual_max = std::max(e.residual_max, est->last_result().residual);
    ++e.frames;
  }
  e.joint_rms = n > 0 ? std::sqrt(sum2 / n) : 0.0;
  return e;
}

}  // namespace ergolift::perception::test
