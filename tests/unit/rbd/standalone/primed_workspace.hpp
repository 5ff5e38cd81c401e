#pragma once
// What the standalone files share: the generated models and a workspace as forward
// kinematics at a zero configuration with every joint about z would leave it, built from
// rbd/types.hpp alone (which every rbd header includes), so that each file includes exactly
// one algorithm's header.
#include "ergolift/gen/arm/human/model.hpp"
#include "ergolift/gen/paper/object/model.hpp"
#include "ergolift/gen/paper/robot/model.hpp"
#include "ergolift/rbd/types.hpp"

namespace ergolift::test {

template <class M>
rbd::Workspace<M> primed_workspace() {
  rbd::Workspace<M> ws;
  for (int b = 0; b < M::n_bodies; ++b) {
    ws.R_IB[b].setIdentity();
    ws.p_IB[b].setZero();
    ws.p_BBb[b].setZero();
    ws.S_omega[b] = Eigen::Vector3d::UnitZ();
    ws.S_v[b].setZero();
  }
  return ws;
}

// The state every call below starts from.
template <class M>
struct Scene {
  rbd::Workspace<M> ws = primed_workspace<M>();
  rbd::Configuration<M> q;
  rbd::Velocity<M> nu = rbd::Velocity<M>::Constant(0.1);
};

// A floating base with joints, a free body, and a fixed agent with no joints (nv = 0).
template <template <class> class Use>
double on_every_kind_of_model() {
  return Use<gen::paper::robot::Model>::run() + Use<gen::paper::object::Model>::run() +
         Use<gen::arm::human::Model>::run();
}

}  // namespace ergolift::test
