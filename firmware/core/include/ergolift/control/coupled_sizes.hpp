#pragma once
// Compile-time sizes and index maps of the coupled robot-human-object system of one
// generated scenario (the Scenario struct of ergolift/gen/<name>/scenario.hpp).
#include <array>

#include <Eigen/Core>

#include "ergolift/control/contact_cone.hpp"
#include "ergolift/contract/contacts.hpp"
#include "ergolift/contract/qp_sizes.hpp"

namespace ergolift::control {

template <class S>
struct CoupledSizes {
  using Robot = typename S::Robot;
  using Human = typename S::Human;
  using Object = typename S::Object;
  static_assert(Robot::floating_base && Human::floating_base && Object::floating_base,
                "the coupled controller needs floating-base agents");
  static_assert(Object::n_joints == 0, "the object is one rigid body");

  static constexpr int nv_robot = Robot::nv;
  static constexpr int nv_human = Human::nv;
  static constexpr int nv_object = Object::nv;
  static constexpr int nv = nv_robot + nv_human + nv_object;
  static constexpr int nj_robot = Robot::n_joints;
  static constexpr int nj_human = Human::n_joints;
  static constexpr int n_torques = nj_robot + nj_human;
  static constexpr int n_contacts = S::n_contacts;
  // The QP's sizes as the generator emitted them (contract/qp_sizes.hpp).
  static constexpr int n_wrench = S::qp_variables;
  static constexpr int n_equalities = S::qp_equalities;  // robot momentum, human momentum, object pose
  static constexpr int n_inequalities = S::qp_inequalities;
  static_assert(n_wrench == qp_sizes(n_contacts).variables &&
                    n_equalities == qp_sizes(n_contacts).equalities &&
                    n_inequalities == qp_sizes(n_contacts).inequalities,
                "the generated scenario's QP sizes are not the controller's: regenerate it");

  static constexpr int count(Agent a) {
    int n = 0;
    for (const auto& c : S::contacts) n += c.agent == a ? 1 : 0;
    return n;
  }
  static constexpr int n_contacts_robot = count(Agent::robot);
  static constexpr int n_contacts_human = count(Agent::human);
  static_assert(n_contacts_robot + n_contacts_human == n_contacts,
                "every contact belongs to the robot or the human");
  static_assert(n_contacts_robot > 0 && n_contacts_human > 0, "both agents need contacts");

  // Global contact index of the k-th contact of agent a.
  template <int N>
  static constexpr std::array<int, N> indices(Agent a) {
    std::array<int, N> idx{};
    int k = 0;
    for (int i = 0; i < n_contacts; ++i)
      if (S::contacts[i].agent == a) idx[k++] = i;
    return idx;
  }
  static constexpr std::array<int, n_contacts_robot> robot_contacts =
      indices<n_contacts_robot>(Agent::robot);
  static constexpr std::array<int, n_contacts_human> human_contacts =
      indices<n_contacts_human>(Agent::human);

  // The contacts whose wrenches reach agent a's torques: its own, and every grasp (the
  // grasps move the object, which moves the agent's own grasps). The other agent's feet
  // do not: those columns of τ_a = T f + t are zero.
  static constexpr bool reaches(int i, Agent a) {
    return S::contacts[i].agent == a || S::contacts[i].kind == ContactKind::grasp;
  }
  static constexpr int count_reaching(Agent a) {
    int n = 0;
    for (int i = 0; i < n_contacts; ++i) n += reaches(i, a) ? 1 : 0;
    return n;
  }
  template <int N>
  static constexpr std::array<int, N> reaching(Agent a) {
    std::array<int, N> idx{};
    int k = 0;
    for (int i = 0; i < n_contacts; ++i)
      if (reaches(i, a)) idx[k++] = i;
    return idx;
  }
  static constexpr int n_reaching_robot = count_reaching(Agent::robot);
  static constexpr int n_reaching_human = count_reaching(Agent::human);
  static constexpr std::array<int, n_reaching_robot> reaching_robot =
      reaching<n_reaching_robot>(Agent::robot);
  static constexpr std::array<int, n_reaching_human> reaching_human =
      reaching<n_reaching_human>(Agent::human);
};

using Vector6d = Eigen::Matrix<double, 6, 1>;

}  // namespace ergolift::control
