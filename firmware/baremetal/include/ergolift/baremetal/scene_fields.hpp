#pragma once
// The controller's parameters and inputs as one flat list of doubles in a fixed order: how
// the build machine hands the bare-metal image, which reads no file, the scene it set up
// with the project's own configuration code (firmware/config: strings, maps, exceptions,
// none of which the image has). The same list writes (tests/baremetal, the scene writer)
// and reads (firmware/baremetal, the image), so the two cannot disagree on the order; ints
// and bools travel as doubles, exactly. A field left out here keeps its default on the
// target: the scene writer ticks on a copy read back from its own list and refuses a scene
// whose copy computes anything else.
#include <array>
#include <cstddef>

#include <Eigen/Core>

#include "ergolift/contract/contacts.hpp"
#include "ergolift/control/io.hpp"
#include "ergolift/control/parameters.hpp"
#include "ergolift/rbd/types.hpp"

namespace ergolift::baremetal {

// V is called as v(double&) once for every scalar, in order.
template <class V>
void fields(double& x, V& v) {
  v(x);
}

template <class V>
void fields(int& x, V& v) {
  double d = x;
  v(d);
  x = static_cast<int>(d);
}

template <class V>
void fields(bool& x, V& v) {
  double d = x ? 1.0 : 0.0;
  v(d);
  x = d != 0.0;
}

template <class V, int R, int C, int O, int MR, int MC>
void fields(Eigen::Matrix<double, R, C, O, MR, MC>& m, V& v) {
  for (Eigen::Index i = 0; i < m.size(); ++i) v(m.data()[i]);
}

template <class V>
void fields(control::ConeParameters& c, V& v) {
  for (double* x : {&c.friction, &c.torsional_friction, &c.min_normal_force, &c.x_min, &c.x_max,
                    &c.y_min, &c.y_max})
    v(*x);
}

template <class V, class Model>
void fields(rbd::Configuration<Model>& q, V& v) {
  fields(q.p_IB, v);
  fields(q.R_IB, v);
  fields(q.s, v);
}

template <class V, class T, std::size_t N>
void fields(std::array<T, N>& a, V& v) {
  for (T& x : a) fields(x, v);
}

template <class V, class S>
void fields(control::ControllerParameters<S>& p, V& v) {
  fields(p.period, v);
  fields(p.robot_momentum_gain, v);
  fields(p.robot_com_gain, v);
  fields(p.robot_posture_momentum_gain, v);
  fields(p.object_kp, v);
  fields(p.object_kd, v);
  fields(p.postural_kp, v);
  fields(p.postural_kd, v);
  fields(p.torque_weight_robot, v);
  fields(p.torque_weight_human, v);
  fields(p.human_foot_wrench_weight, v);
  fields(p.wrench_regularization, v);
  fields(p.pinv_damping, v);
  fields(p.cones, v);
  fields(p.R_handle_cone, v);
  fields(p.point_grasp, v);
  fields(p.advancement_gain, v);
  fields(p.advancement_max_step, v);
  fields(p.advancement_catch_up_rate, v);
  fields(p.reference_speed_fraction, v);
  fields(p.lowering_time, v);
  fields(p.n_postures, v);
  fields(p.postures, v);
  fields(p.hand_pairs, v);
  fields(p.relaxed_task_weight, v);
  fields(p.qp_failure_hold_ticks, v);
  fields(p.released_grasp_weight, v);
}

template <class V, class S>
void fields(control::ControllerInputs<S>& in, V& v) {
  fields(in.time, v);
  fields(in.q_robot, v);
  fields(in.nu_robot, v);
  fields(in.q_human, v);
  fields(in.nu_human, v);
  fields(in.shoe_wrenches, v);
  fields(in.human_momentum_rate, v);
  fields(in.human_timestamp, v);
  fields(in.q_object, v);
  fields(in.nu_object, v);
}

// Reads a list into an object: false when the list is shorter or longer than its fields.
class ListReader {
 public:
  ListReader(const double* values, int size) noexcept : values_(values), size_(size) {}
  void operator()(double& x) noexcept {
    if (next_ < size_) x = values_[next_];
    ++next_;
  }
  [[nodiscard]] bool exact() const noexcept { return next_ == size_; }

 private:
  const double* values_;
  int size_;
  int next_ = 0;
};

template <class T>
bool read_fields(T& x, const double* values, int size) noexcept {
  ListReader reader(values, size);
  fields(x, reader);
  return reader.exact();
}

}  // namespace ergolift::baremetal
