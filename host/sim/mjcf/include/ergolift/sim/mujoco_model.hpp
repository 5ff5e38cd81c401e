#pragma once
// Loading an MJCF text into MuJoCo 2.2.2 (through its virtual file system, no temporary
// file), finding each agent's joints, bodies and sites, and converting between the
// project's mixed velocity representation and MuJoCo's generalized coordinates.
//
// MuJoCo's free joint: qpos = [p_IB (world); quaternion of R_IB, w first] and
// qvel = [ṗ_IB (world); ω_IB expressed in the BODY frame, i.e. R_IBᵀ ω_IB]. The project's
// ν = [ṗ_IB; ω_IB (inertial frame); ṡ]. So for one agent ν_mj = T ν with
//   T = blkdiag(I3, R_IBᵀ, I_n)        (placed at the agent's MuJoCo dof addresses).
// Kinetic energy ½ ν_mjᵀ M_mj ν_mj = ½ νᵀ (Tᵀ M_mj T) ν gives M = Tᵀ M_mj T, and power
// τ_mjᵀ ν_mj = (Tᵀ τ_mj)ᵀ ν gives generalized forces τ = Tᵀ τ_mj. For the bias forces,
// M_mj ν̇_mj + h_mj = τ_mj with ν̇_mj = T ν̇ + Ṫ ν, and the angular block of Ṫ ν is
// (d/dt R_IBᵀ) ω_IB = −[R_IBᵀ ω_IB]× R_IBᵀ ω_IB = 0, so h = Tᵀ h_mj exactly. A frame
// Jacobian maps ν as J = J_mj T (MuJoCo's jacp/jacr are already world-aligned).
#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "ergolift/sim/mjcf_builder.hpp"

namespace ergolift::sim {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

// Compiles MJCF text; throws std::runtime_error with MuJoCo's message on failure.
MjModelPtr load_mjcf(const std::string& xml);

// One agent's ids and addresses in a compiled model.
struct MujocoAgentIndex {
  bool floating_base = true;
  int free_qpos = -1;               // qpos address of the free joint (7 numbers)
  int free_dof = -1;                // dof address of the free joint (6 numbers)
  std::vector<int> joint_qpos;      // per IR joint j = b - 1
  std::vector<int> joint_dof;       // per IR joint j = b - 1
  std::vector<int> body;            // per IR body: MuJoCo body id
  std::vector<int> tail;            // per IR body: the IR body whose frame `body` has
  std::vector<int> site;            // per IR frame: MuJoCo site id (-1 without sites)
  int root_body = -1;               // MuJoCo id of the agent's base body
  int nv() const { return static_cast<int>(joint_dof.size()) + (floating_base ? 6 : 0); }
};

// Resolves a layout by name; throws std::runtime_error naming what is missing.
MujocoAgentIndex index_agent(const mjModel* m, const MjcfAgentLayout& layout);

// Writes one agent's configuration into qpos (s has one value per IR joint).
void write_qpos(const MujocoAgentIndex& a, const Eigen::Vector3d& p_IB,
                const Eigen::Matrix3d& R_IB, const Eigen::Ref<const Eigen::VectorXd>& s,
                double* qpos);

// Writes one agent's mixed velocity ν into qvel (ν_mj = T ν).
void write_qvel(const MujocoAgentIndex& a, const Eigen::Matrix3d& R_IB,
                const Eigen::Ref<const Eigen::VectorXd>& nu, double* qvel);

// T (m->nv × a.nv()): ν_mj = T ν for this agent's slice of MuJoCo's velocity.
Eigen::MatrixXd mixed_to_mujoco_velocity(const mjModel* m, const MujocoAgentIndex& a,
                                         const Eigen::Matrix3d& R_IB);

// The dense joint-space inertia matrix M_mj (m->nv × m->nv) from d->qM (after mj_crb or
// mj_fwdPosition).
Eigen::MatrixXd dense_mass_matrix(const mjModel* m, const mjData* d);

// World pose of an IR body of an agent, from MuJoCo's xpos/xmat (after mj_kinematics) and,
// for a merged massless body, the joint values in d->qpos of the bodies merged after it.
Eigen::Isometry3d body_pose(const codegen::ModelIR& ir, const mjData* d,
                            const MujocoAgentIndex& a, int ir_body);

// World pose of a site (after mj_kinematics).
Eigen::Isometry3d site_pose(const mjData* d, int site);

}  // namespace ergolift::sim
