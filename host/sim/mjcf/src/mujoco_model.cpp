#include "ergolift/sim/mujoco_model.hpp"

#include <cstring>
#include <stdexcept>

namespace ergolift::sim {

MjModelPtr load_mjcf(const std::string& xml) {
  // mjVFS holds fixed arrays of file names (about 2 MB): keep it off the stack.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* file = "ergolift_model.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), file, static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error("MuJoCo: cannot create the in-memory model file");
  }
  const int i = mj_findFileVFS(vfs.get(), file);
  std::memcpy(vfs->filedata[i], xml.data(), xml.size());
  char error[1024] = "";
  mjModel* m = mj_loadXML(file, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (m == nullptr) throw std::runtime_error(std::string("MuJoCo: ") + error);
  return MjModelPtr(m);
}

MujocoAgentIndex index_agent(const mjModel* m, const MjcfAgentLayout& layout) {
  auto id = [m](int type, const std::string& name, const char* what) {
    const int i = mj_name2id(m, type, name.c_str());
    if (i < 0) throw std::runtime_error("MuJoCo model has no " + std::string(what) + " " + name);
    return i;
  };
  MujocoAgentIndex a;
  a.floating_base = layout.floating_base;
  if (layout.floating_base) {
    const int j = id(mjOBJ_JOINT, layout.free_joint, "joint");
    a.free_qpos = m->jnt_qposadr[j];
    a.free_dof = m->jnt_dofadr[j];
  }
  for (std::size_t b = 0; b < layout.mj_body.size(); ++b) {
    a.body.push_back(id(mjOBJ_BODY, layout.mj_body[b], "body"));
    if (b > 0) {
      const int j = id(mjOBJ_JOINT, layout.mj_joint[b], "joint");
      a.joint_qpos.push_back(m->jnt_qposadr[j]);
      a.joint_dof.push_back(m->jnt_dofadr[j]);
    }
  }
  a.tail = layout.tail;
  for (const auto& s : layout.site) a.site.push_back(s.empty() ? -1 : id(mjOBJ_SITE, s, "site"));
  a.root_body = a.body.front();
  return a;
}

void write_qpos(const MujocoAgentIndex& a, const Eigen::Vector3d& p_IB,
                const Eigen::Matrix3d& R_IB, const Eigen::Ref<const Eigen::VectorXd>& s,
                double* qpos) {
  if (a.floating_base) {
    const Eigen::Quaterniond q(R_IB);
    double* x = qpos + a.free_qpos;
    x[0] = p_IB.x(); x[1] = p_IB.y(); x[2] = p_IB.z();
    x[3] = q.w(); x[4] = q.x(); x[5] = q.y(); x[6] = q.z();
  }
  for (std::size_t j = 0; j < a.joint_qpos.size(); ++j) qpos[a.joint_qpos[j]] = s[j];
}

void write_qvel(const MujocoAgentIndex& a, const Eigen::Matrix3d& R_IB,
                const Eigen::Ref<const Eigen::VectorXd>& nu, double* qvel) {
  int k = 0;
  if (a.floating_base) {
    const Eigen::Vector3d omega_B = R_IB.transpose() * nu.segment<3>(3);
    double* v = qvel + a.free_dof;
    for (int i = 0; i < 3; ++i) v[i] = nu[i];
    for (int i = 0; i < 3; ++i) v[3 + i] = omega_B[i];
    k = 6;
  }
  for (std::size_t j = 0; j < a.joint_dof.size(); ++j) qvel[a.joint_dof[j]] = nu[k + j];
}

Eigen::MatrixXd mixed_to_mujoco_velocity(const mjModel* m, const MujocoAgentIndex& a,
                                         const Eigen::Matrix3d& R_IB) {
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(m->nv, a.nv());
  int k = 0;
  if (a.floating_base) {
    T.block<3, 3>(a.free_dof, 0).setIdentity();
    T.block<3, 3>(a.free_dof + 3, 3) = R_IB.transpose();
    k = 6;
  }
  for (std::size_t j = 0; j < a.joint_dof.size(); ++j) T(a.joint_dof[j], k + j) = 1.0;
  return T;
}

Eigen::MatrixXd dense_mass_matrix(const mjModel* m, const mjData* d) {
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> M(m->nv, m->nv);
  mj_fullM(m, M.data(), d->qM);
  return M;
}

namespace {
Eigen::Isometry3d pose(const double* p, const double* R_rowmajor) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  X.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(R_rowmajor);
  return X;
}
}  // namespace

Eigen::Isometry3d body_pose(const codegen::ModelIR& ir, const mjData* d,
                            const MujocoAgentIndex& a, int ir_body) {
  const int tail = a.tail[ir_body];
  const int b = a.body[ir_body];
  Eigen::Isometry3d X = pose(d->xpos + 3 * b, d->xmat + 9 * b);  // the tail's frame
  // Undo the joints of the merged bodies after ir_body, from the tail up.
  for (int k = tail; k != ir_body; k = ir.bodies[k].parent) {
    const codegen::Body& body = ir.bodies[k];
    const double s = d->qpos[a.joint_qpos[k - 1]];
    Eigen::Isometry3d J = Eigen::Isometry3d::Identity();
    if (body.joint_type == rbd::JointType::revolute) {
      J.linear() = Eigen::AngleAxisd(s, body.axis).toRotationMatrix();
    } else {
      J.translation() = s * body.axis;
    }
    X = X * (body.X_PB0 * J).inverse();
  }
  return X;
}

Eigen::Isometry3d site_pose(const mjData* d, int site) {
  return pose(d->site_xpos + 3 * site, d->site_xmat + 9 * site);
}

}  // namespace ergolift::sim
