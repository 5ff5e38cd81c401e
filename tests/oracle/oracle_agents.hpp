#pragma once
// A generated agent's kernels as one type, so that tests can be written once for every
// agent of every scenario: ERGOLIFT_ORACLE_AGENT(Tag, ns, scenario_file, "agent") defines
// struct Tag forwarding to the functions of namespace ns (ergolift::gen::<n>::<agent>).
#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ergolift/codegen/ir_builder.hpp"
#include "ergolift/codegen/model_ir.hpp"
#include "ergolift/codegen/scenario.hpp"

#define ERGOLIFT_ORACLE_AGENT(TAG, NS, SCENARIO_FILE, AGENT)                                 \
  struct TAG {                                                                               \
    using Model = NS::Model;                                                                 \
    using Configuration = NS::Configuration;                                                 \
    using Velocity = NS::Velocity;                                                           \
    using Workspace = NS::Workspace;                                                         \
    using MassMatrix = NS::MassMatrix;                                                       \
    using FrameJacobian = NS::FrameJacobian;                                                 \
    using CentroidalMatrix = NS::CentroidalMatrix;                                           \
    using Vector6 = NS::Vector6;                                                             \
    static constexpr const char* scenario = SCENARIO_FILE;                                   \
    static constexpr const char* agent = AGENT;                                              \
    static void forward_kinematics(const Configuration& q, Workspace& ws) {                  \
      NS::forward_kinematics(q, ws);                                                         \
    }                                                                                        \
    static Eigen::Isometry3d frame_pose(const Workspace& ws, int f) {                        \
      return NS::frame_pose(ws, static_cast<Model::Frame>(f));                               \
    }                                                                                        \
    static void frame_jacobian(const Workspace& ws, int f, FrameJacobian& J) {               \
      NS::frame_jacobian(ws, static_cast<Model::Frame>(f), J);                               \
    }                                                                                        \
    static Vector6 frame_jdot_nu(Workspace& ws, const Velocity& nu, int f) {                 \
      return NS::frame_jdot_nu(ws, nu, static_cast<Model::Frame>(f));                        \
    }                                                                                        \
    static void mass_matrix(Workspace& ws, MassMatrix& M) { NS::mass_matrix(ws, M); }        \
    static void bias_forces(Workspace& ws, const Velocity& nu, Velocity& h) {                \
      NS::bias_forces(ws, nu, h);                                                            \
    }                                                                                        \
    static void gravity_torques(Workspace& ws, Velocity& g) { NS::gravity_torques(ws, g); }  \
    static Eigen::Vector3d center_of_mass(const Workspace& ws) {                             \
      return NS::center_of_mass(ws);                                                         \
    }                                                                                        \
    static void centroidal_momentum_matrix(Workspace& ws, CentroidalMatrix& A) {             \
      NS::centroidal_momentum_matrix(ws, A);                                                 \
    }                                                                                        \
    static Vector6 centroidal_momentum(Workspace& ws, const Velocity& nu) {                  \
      return NS::centroidal_momentum(ws, nu);                                                \
    }                                                                                        \
  }

namespace ergolift::oracle {

// The model IRs of a scenario, built once per test program (the same IRs the generator
// emitted the kernels from).
inline const codegen::ModelIR& scenario_ir(const std::string& scenario, const std::string& agent) {
  static std::map<std::string, std::vector<codegen::ModelIR>> cache;
  auto it = cache.find(scenario);
  if (it == cache.end()) {
    it = cache.emplace(scenario, codegen::build_scenario_ir(codegen::load_scenario(scenario))).first;
  }
  for (const auto& ir : it->second) {
    if (ir.name == agent) return ir;
  }
  throw std::runtime_error(scenario + ": no agent " + agent);
}

}  // namespace ergolift::oracle
