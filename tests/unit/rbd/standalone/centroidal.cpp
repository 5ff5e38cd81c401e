// rbd/centroidal.hpp with nothing else but a generated model: it must compile and link alone.
#include "ergolift/gen/arm/human/model.hpp"
#include "ergolift/gen/paper/object/model.hpp"
#include "ergolift/gen/paper/robot/model.hpp"
#include "ergolift/rbd/centroidal.hpp"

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
  rbd::CentroidalMatrix<M> A; rbd::centroidal_momentum_matrix<M>(ws, A); const auto hG = rbd::centroidal_momentum<M>(ws, nu);
  return A.sum() + hG.sum();
}

}  // namespace

double use_centroidal() { 
  // A floating base with joints, a free body, and a fixed agent with no joints at all (nv = 0).
  return use<gen::paper::robot::Model>() + use<gen::paper::object::Model>() + use<gen::arm::human::Model>();
}

}  // namespace ergolift::test
