#pragma once
// Synthetic recordings from a human model and a motion, for tests and for the simulator.
//
// The motion moves every joint along a sinusoid s_j(t) = c_j + a_j sin(2 pi f_j t + phi_j).
// The base follows from a foot kept still (the stance foot): its pose in the inertial frame
// stays what it was at t = 0, so the pelvis moves as the stance leg bends. Without an
// anchor the base stays at its initial pose.
//
// Each sensor reads its frame's orientation, its angular velocity (sensor frame) and its
// specific force a - g (sensor frame), by central differences of the exact kinematics
// (step 1e-4 s), so the data do not depend on the Jacobians the estimator uses. Shoes carry
// the weight m g, split evenly over the loaded shoes and their front and rear sensors
// (a static load model: [f; tau] applied to the person, in each FT frame).
//
// Noise model, per sample: orientation multiplied by exp(n), n ~ N(0, sigma_R^2 I); gyro
// omega + b + n, with a constant bias b drawn once per sensor (N(0, sigma_b^2 I)); accelerometer
// acc + n; wrench + n. Drop-outs mark samples missing (valid = false) over time intervals.
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ergolift/perception/recording.hpp"
#include "ergolift/rbd/forward_kinematics.hpp"
#include "ergolift/rbd/types.hpp"

namespace ergolift::perception {

struct JointSinusoid {
  double center = 0.0;     // rad
  double amplitude = 0.0;  // rad
  double frequency = 0.0;  // Hz
  double phase = 0.0;      // rad
};

struct SyntheticNoise {
  double orientation_sigma = 0.0;  // rad
  double gyro_sigma = 0.0;         // rad/s
  double gyro_bias_sigma = 0.0;    // rad/s, drawn once per sensor
  double acc_sigma = 0.0;          // m/s^2
  double wrench_sigma = 0.0;       // N and N m
  unsigned seed = 1;
};

struct DropOut {
  double t_start = 0.0;   // s
  double duration = 0.0;  // s
  int sensor = -1;        // index in the sensor list; -1: every sensor and shoe
};

struct SyntheticSettings {
  double rate = 100.0;     // Hz
  double duration = 5.0;   // s
  SyntheticNoise noise;
  std::vector<DropOut> dropouts;
  std::vector<bool> shoe_loaded;  // per shoe channel; empty: every shoe carries load
};

template <class Model>
class SyntheticHuman {
 public:
  using Configuration = rbd::Configuration<Model>;

  // Joint motion (one sinusoid per joint), the base pose at t = 0 and the frame kept still.
  SyntheticHuman(std::vector<JointSinusoid> motion, const Configuration& initial, int anchor_frame = -1)
      : motion_(std::move(motion)), initial_(initial), anchor_frame_(anchor_frame) {
    if (static_cast<int>(motion_.size()) != Model::n_joints)
      motion_.resize(Model::n_joints);
    if (anchor_frame_ >= 0) {
      Configuration q0 = initial_;
      q0.s = joints(0.0);
      rbd::forward_kinematics<Model>(q0, ws_);
      X_IA_ = rbd::frame_pose<Model>(ws_, anchor_frame_);
    }
  }

  // A motion inside the joint limits: centre in the inner half of the range near zero,
  // amplitude `scale` times a fifth of the range (at most 0.35 rad), 0.2-0.6 Hz.
  static std::vector<JointSinusoid> default_motion(unsigned seed, double scale = 1.0) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> freq(0.2, 0.6), phase(0.0, 2.0 * M_PI);
    std::vector<JointSinusoid> m(Model::n_joints);
    for (int j = 0; j < Model::n_joints; ++j) {
      const auto& L = Model::joint_limits[j];
      const double range = L.upper - L.lower;
      const double lo = L.lower + 0.25 * range, hi = L.upper - 0.25 * range;
      m[j].center = std::clamp(0.0, lo, hi);
      m[j].amplitude = scale * std::min(0.35, 0.2 * range);
      m[j].frequency = freq(rng);
      m[j].phase = phase(rng);
    }
    return m;
  }

  Eigen::Matrix<double, Model::n_joints, 1> joints(double t) const {
    Eigen::Matrix<double, Model::n_joints, 1> s;
    for (int j = 0; j < Model::n_joints; ++j) {
      const JointSinusoid& m = motion_[j];
      s[j] = m.center + m.amplitude * std::sin(2.0 * M_PI * m.frequency * t + m.phase);
    }
    return s;
  }

  // The true configuration at time t.
  Configuration configuration(double t) {
    Configuration q = initial_;
    q.s = joints(t);
    if (anchor_frame_ >= 0) {
      q.p_IB.setZero();
      q.R_IB.setIdentity();
      rbd::forward_kinematics<Model>(q, ws_);
      const Eigen::Isometry3d X_BA = rbd::frame_pose<Model>(ws_, anchor_frame_);
      const Eigen::Isometry3d X_IB = X_IA_ * X_BA.inverse();
      q.p_IB = X_IB.translation();
      q.R_IB = X_IB.linear();
    }
    return q;
  }

  // Pose of frame f at time t.
  Eigen::Isometry3d frame_pose(double t, int f) {
    rbd::forward_kinematics<Model>(configuration(t), ws_);
    return rbd::frame_pose<Model>(ws_, f);
  }

  // A recording of the given sensors (model frames) and shoes; truth (optional) receives
  // the configuration of every frame.
  Recording record(const std::vector<std::string>& sensor_frames, const std::vector<ShoeChannels>& shoes,
                   const SyntheticSettings& settings, std::vector<Configuration>* truth = nullptr) {
    Recording rec;
    rec.sensor_frames = sensor_frames;
    rec.shoes = shoes;
    std::vector<int> frames;
    for (const auto& name : sensor_frames) frames.push_back(index(name));
    std::vector<std::pair<int, int>> shoe_frames;
    for (const auto& s : shoes) shoe_frames.push_back({index(s.front_frame), index(s.rear_frame)});

    std::mt19937 rng(settings.noise.seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    auto gauss3 = [&](double sigma) {
      return Eigen::Vector3d(sigma * normal(rng), sigma * normal(rng), sigma * normal(rng));
    };
    std::vector<Eigen::Vector3d> bias;
    for (std::size_t k = 0; k < frames.size(); ++k) bias.push_back(gauss3(settings.noise.gyro_bias_sigma));

    int n_loaded = 0;
    for (std::size_t i = 0; i < shoes.size(); ++i) n_loaded += loaded(settings, i) ? 1 : 0;
    const Eigen::Vector3d g = detail_gravity();

    const int n = static_cast<int>(std::floor(settings.duration * settings.rate + 0.5));
    constexpr double h = 1e-4;
    for (int i = 0; i < n; ++i) {
      const double t = i / settings.rate;
      RecordingFrame frame;
      frame.t = t;
      frame.source_line = i;
      const Configuration q = configuration(t);
      if (truth) truth->push_back(q);
      std::vector<Eigen::Isometry3d> before(frames.size()), now(frames.size()), after(frames.size());
      poses(t - h, frames, before);
      poses(t, frames, now);
      poses(t + h, frames, after);
      for (std::size_t k = 0; k < frames.size(); ++k) {
        ImuSample s;
        s.valid = !dropped(settings, t, static_cast<int>(k));
        const Eigen::Matrix3d& R = now[k].linear();
        const Eigen::AngleAxisd d(after[k].linear() * before[k].linear().transpose());
        const Eigen::Vector3d omega_I = d.angle() * d.axis() / (2.0 * h);
        const Eigen::Vector3d a_I =
            (after[k].translation() - 2.0 * now[k].translation() + before[k].translation()) / (h * h);
        const Eigen::Vector3d n_R = gauss3(settings.noise.orientation_sigma);
        Eigen::Matrix3d R_meas = R;
        if (n_R.norm() > 0.0) R_meas = Eigen::AngleAxisd(n_R.norm(), n_R.normalized()) * R;
        s.q_IS = Eigen::Quaterniond(R_meas);
        s.q_IS.normalize();
        s.omega_S = R.transpose() * omega_I + bias[k] + gauss3(settings.noise.gyro_sigma);
        s.acc_S = R.transpose() * (a_I - g) + gauss3(settings.noise.acc_sigma);
        frame.imus.push_back(s);
      }
      rbd::forward_kinematics<Model>(q, ws_);
      for (std::size_t c = 0; c < shoes.size(); ++c) {
        ShoeSample s;
        s.valid = !dropped(settings, t, -2);
        if (loaded(settings, c) && n_loaded > 0) {
          const Eigen::Vector3d f_I = -Model::total_mass * g / (2.0 * n_loaded);
          const Eigen::Matrix3d R_front = rbd::frame_pose<Model>(ws_, shoe_frames[c].first).linear();
          const Eigen::Matrix3d R_rear = rbd::frame_pose<Model>(ws_, shoe_frames[c].second).linear();
          s.wrench_front.head<3>() = R_front.transpose() * f_I;
          s.wrench_rear.head<3>() = R_rear.transpose() * f_I;
        }
        for (int j = 0; j < 6; ++j) {
          s.wrench_front[j] += settings.noise.wrench_sigma * normal(rng);
          s.wrench_rear[j] += settings.noise.wrench_sigma * normal(rng);
        }
        frame.shoes.push_back(s);
      }
      rec.frames.push_back(std::move(frame));
    }
    return rec;
  }

  static int index(const std::string& name) {
    for (int f = 0; f < Model::n_frames; ++f)
      if (Model::frame_names[f] == name) return f;
    return -1;
  }

 private:
  static Eigen::Vector3d detail_gravity() {
    return {Model::gravity[0], Model::gravity[1], Model::gravity[2]};
  }
  static bool loaded(const SyntheticSettings& s, std::size_t c) {
    return s.shoe_loaded.empty() || (c < s.shoe_loaded.size() && s.shoe_loaded[c]);
  }
  // sensor >= 0: that sensor (or every sensor, for a drop-out of -1); sensor == -2: the shoes.
  static bool dropped(const SyntheticSettings& s, double t, int sensor) {
    for (const auto& d : s.dropouts)
      if (t >= d.t_start - 1e-12 && t < d.t_start + d.duration - 1e-12 &&
          (d.sensor == -1 || d.sensor == sensor))
        return true;
    return false;
  }
  void poses(double t, const std::vector<int>& frames, std::vector<Eigen::Isometry3d>& out) {
    rbd::forward_kinematics<Model>(configuration(t), ws_);
    for (std::size_t k = 0; k < frames.size(); ++k) out[k] = rbd::frame_pose<Model>(ws_, frames[k]);
  }

  std::vector<JointSinusoid> motion_;
  Configuration initial_;
  int anchor_frame_ = -1;
  Eigen::Isometry3d X_IA_ = Eigen::Isometry3d::Identity();
  rbd::Workspace<Model> ws_;
};

}  // namespace ergolift::perception
