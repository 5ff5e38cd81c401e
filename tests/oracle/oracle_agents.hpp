#pragma once
// A generated agent and the rigid-body algorithms on it as one type, so that tests can be
// written once for every agent of every scenario: ERGOLIFT_ORACLE_AGENT(Tag, ns,
// scenario_file, "agent") defines struct Tag over the model ns::Model
// (ergolift::gen::<n>::<agent>), calling ergolift::rbd::<algorithm><Model> as production
// code does.
#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ergolift/codegen/ir_builder.hpp"
#include "ergolift/rbd/algorithms.hpp"
#include "ergolift/codegen/model_ir.hpp"
#include "ergolift/scenario/scenario.hpp"

#define ERGOLIFT_ORACLE_AGENT(TAG, NS, SCENARIO_FILE, AGENT)                                 \
  struct TAG {                                                                               \
    using Model = NS::Model;                                                                 \
    using Configuration = ergolift::rbd::Configuration<Model>;                               \
    using Velocity = ergolift::rbd::Velocity<Model>;                                         \
    using Workspace = ergolift::rbd::Workspace<Model>;                                       \
    using MassMatrix = ergolift::rbd::MassMatrix<Model>;                                     \
    using FrameJacobian = ergolift::rbd::FrameJacobian<Model>;                               \
    using CentroidalMatrix = ergolift::rbd::CentroidalMatrix<Model>;                         \
    using Vector6 = ergolift::rbd::Vector6;                                                  \
    static constexpr const char* scenario = SCENARIO_FILE;                                   \
    static constexpr const char* agent = AGENT;                                              \
    static void forward_kinematics(const Configuration& q, Workspace& ws) {                  \
      ergolift::rbd::forward_kinematics<Model>(q, ws);                                       \
    }                                                                                        \
    static Eigen::Isometry3d frame_pose(const Workspace& ws, int f) {                        \
      return ergolift::rbd::frame_pose<Model>(ws, f);                                        \
    }                                                                                        \
    static void frame_jacobian(const Workspace& ws, int f, FrameJacobian& J) {               \
      ergolift::rbd::frame_jacobian<Model>(ws, f, J);                                        \
    }                                                                                        \
    static Vector6 frame_jdot_nu(Workspace& ws, const Velocity& nu, int f) {                 \
      return ergolift::rbd::frame_jdot_nu<Model>(ws, nu, f);                                 \
    }                                                                                        \
    static void mass_matrix(Workspace& ws, MassMatrix& M) {                                  \
      ergolift::rbd::mass_matrix<Model>(ws, M);                                              \
    }                                                                                        \
    static void bias_forces(Workspace& ws, const Velocity& nu, Velocity& h) {                \
      ergolift::rbd::bias_forces<Model>(ws, nu, h);                                          \
    }                                                                                        \
    static void gravity_torques(Workspace& ws, Velocity& g) {                                \
      ergolift::rbd::gravity_torques<Model>(ws, g);                                          \
    }                                                                                        \
    static Eigen::Vector3d center_of_mass(const Workspace& ws) {                             \
      return ergolift::rbd::center_of_mass<Model>(ws);                                       \
    }                                                                                        \
    static void centroidal_momentum_matrix(Workspace& ws, CentroidalMatrix& A) {             \
      ergolift::rbd::centroidal_momentum_matrix<Model>(ws, A);                               \
    }                                                                                        \
    static Vector6 centroidal_momentum(Workspace& ws, const Velocity& nu) {                  \
      return ergolift::rbd::centroidal_momentum<Model>(ws, nu);                              \
    }                                                                                        \
  }

namespace ergolift::oracle {

// The model IRs of a scenario, built once per test program (the same IRs the generator
// emitted the kernels from).
inline const codegen::ModelIR& scenario_ir(const std::string& scenario, const std::string& agent) {
  static std::map<std::string, std::vector<codegen::ModelIR>> cache;
  auto it = cache.find(scenario);
  if (it == cache.end()) {
    it = cache.emplace(scenario, codegen::build_scenario_ir(scenario::load_scenario(scenario))).first;
  }
  for (const auto& ir : it->second) {
    if (ir.name == agent) return ir;
  }
  throw std::runtime_error(scenario + ": no agent " + agent);
}

}  // namespace ergolift::oracle
