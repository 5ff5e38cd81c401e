// rbd/forward_kinematics.hpp with nothing else but a generated model: it must compile and link alone.
#include "ergolift/gen/arm/human/model.hpp"
#include "ergolift/gen/paper/object/model.hpp"
#include "ergolift/gen/paper/robot/model.hpp"
#include "ergolift/rbd/forward_kinematics.hpp"

namespace ergolift::test {
namespace {

template <class M>
double use() {
  // As forward_kinematics() at a zero configuration with every joint about z would leave it
  // (that header is not included here).
  rbd::Workspace<M> ws;
  for (int b = 0; b < M::n_bodies; ++b) {
    ws.R_IB[b].setIdentity();
    ws.p_IB[b].setZero();
    ws.p_BBb[b].setZero();
    ws.S_omega[b] = Eigen::Vector3d::UnitZ();
    ws.S_v[b].setZero();
  }
  rbd::Configuration<M> q;
  rbd::Velocity<M> nu = rbd::Velocity<M>::Constant(0.1);
  (void)q;
  (void)nu;
  rbd::forward_kinematics<M>(q, ws);
  return rbd::frame_pose<M>(ws, 0).matrix().sum() + rbd::frame_position<M>(ws, 0).sum();
}

}  // namespace

double use_forward_kinematics() { 
  // A floating base with joints, a free body, and a fixed agent with no joints at all (nv = 0).
  return use<gen::paper::robot::Model>() + use<gen::paper::object::Model>() + use<gen::arm::human::Model>();
}

}  // namespace ergolift::test
