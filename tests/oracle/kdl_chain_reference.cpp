#include "kdl_chain_reference.hpp"

#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <stdexcept>

namespace ergolift::oracle {
namespace {

KDL::Vector vec(const std::array<double, 3>& v) { return KDL::Vector(v[0], v[1], v[2]); }

KDL::Frame frame(const std::array<double, 16>& X) {
  return KDL::Frame(KDL::Rotation(X[0], X[1], X[2], X[4], X[5], X[6], X[8], X[9], X[10]),
                    KDL::Vector(X[3], X[7], X[11]));
}

}  // namespace

struct KdlChainReference::Impl {
  KDL::Chain chain;
  std::unique_ptr<KDL::ChainDynParam> dyn;
  std::unique_ptr<KDL::ChainJntToJacSolver> jac;
  std::unique_ptr<KDL::ChainFkSolverPos_recursive> fk;
};

KdlChainReference::KdlChainReference(const std::vector<KdlSegmentSpec>& segments,
                                     const std::array<double, 16>& X_tip_fixed,
                                     const std::array<double, 3>& gravity)
    : impl_(std::make_unique<Impl>()) {
  // A segment's pose is joint.pose(q) * f_tip; a KDL joint rotates about the line through
  // its origin along its axis (both in the parent's tip frame).
  for (const auto& s : segments) {
    const KDL::Joint joint(s.name, vec(s.joint_origin), vec(s.joint_axis),
                           s.revolute ? KDL::Joint::RotAxis : KDL::Joint::TransAxis);
    const KDL::RigidBodyInertia inertia(
        s.mass, vec(s.p_BC),
        KDL::RotationalInertia(s.I_C[0], s.I_C[1], s.I_C[2], s.I_C[3], s.I_C[4], s.I_C[5]));
    impl_->chain.addSegment(KDL::Segment(s.name, joint, frame(s.X_tip), inertia));
  }
  impl_->chain.addSegment(KDL::Segment("tip", KDL::Joint(KDL::Joint::None), frame(X_tip_fixed)));
  impl_->dyn = std::make_unique<KDL::ChainDynParam>(impl_->chain, vec(gravity));
  impl_->jac = std::make_unique<KDL::ChainJntToJacSolver>(impl_->chain);
  impl_->fk = std::make_unique<KDL::ChainFkSolverPos_recursive>(impl_->chain);
}

KdlChainReference::~KdlChainReference() = default;

KdlResults KdlChainReference::compute(const std::vector<double>& q,
                                      const std::vector<double>& qdot) const {
  const unsigned n = impl_->chain.getNrOfJoints();
  if (q.size() != n || qdot.size() != n) throw std::invalid_argument("KDL: wrong joint count");
  KDL::JntArray qk(n), qdk(n), Ck(n), gk(n);
  for (unsigned i = 0; i < n; ++i) {
    qk(i) = q[i];
    qdk(i) = qdot[i];
  }
  KDL::JntSpaceInertiaMatrix Mk(n);
  KDL::Jacobian Jk(n);
  KDL::Frame Xk;
  if (impl_->dyn->JntToMass(qk, Mk) < 0 || impl_->dyn->JntToCoriolis(qk, qdk, Ck) < 0 ||
      impl_->dyn->JntToGravity(qk, gk) < 0 || impl_->jac->JntToJac(qk, Jk) < 0 ||
      impl_->fk->JntToCart(qk, Xk) < 0) {
    throw std::runtime_error("KDL: a solver failed");
  }
  KdlResults r;
  r.M.resize(n * n);
  r.coriolis.resize(n);
  r.gravity.resize(n);
  r.J.resize(6 * n);
  for (unsigned i = 0; i < n; ++i) {
    for (unsigned j = 0; j < n; ++j) r.M[i * n + j] = Mk(i, j);
    r.coriolis[i] = Ck(i);
    r.gravity[i] = gk(i);
    for (unsigned k = 0; k < 6; ++k) r.J[k * n + i] = Jk(k, i);
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r.X_tip[4 * i + j] = Xk.M(i, j);
    r.X_tip[4 * i + 3] = Xk.p(i);
  }
  r.X_tip[12] = r.X_tip[13] = r.X_tip[14] = 0.0;
  r.X_tip[15] = 1.0;
  return r;
}

}  // namespace ergolift::oracle
