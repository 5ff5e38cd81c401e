// rbd/tree_cholesky.hpp with nothing else but a generated model: it must compile and link alone.
#include "ergolift/gen/arm/human/model.hpp"
#include "ergolift/gen/paper/object/model.hpp"
#include "ergolift/gen/paper/robot/model.hpp"
#include "ergolift/rbd/tree_cholesky.hpp"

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
  rbd::MassMatrix<M> Mq = rbd::MassMatrix<M>::Identity(); rbd::TreeCholesky<M> L; const bool ok = L.compute(Mq); rbd::Velocity<M> x = nu; L.solve_in_place(x);
  return (ok ? 1.0 : 0.0) + x.sum();
}

}  // namespace

double use_tree_cholesky() { 
  // A floating base with joints, a free body, and a fixed agent with no joints at all (nv = 0).
  return use<gen::paper::robot::Model>() + use<gen::paper::object::Model>() + use<gen::arm::human::Model>();
}

}  // namespace ergolift::test
