#include "ergolift/codegen/ir_builder.hpp"

#include "ergolift/codegen/urdf_text_check.hpp"
#include "ergolift/printable.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace ergolift::codegen {
namespace {

// urdfdom reports through console_bridge; keep its first error so that the one line we
// print says what urdfdom found, and keep it off the terminal.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*,
           int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error.empty())
      first_error = text;
  }
  std::string first_error;
};

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  Eigen::Quaterniond q(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  X.linear() = q.normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

Eigen::Matrix3d rpy_matrix(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// Adds inertia `b` (expressed in the same frame as `a`) to `a`.
void accumulate(SpatialInertia& a, const SpatialInertia& b) {
  const double m = a.mass + b.mass;
  if (m <= 0.0) {
    a.I_C += b.I_C;
    return;
  }
  const Eigen::Vector3d c = (a.mass * a.p_BC + b.mass * b.p_BC) / m;
  auto shift = [&c](const SpatialInertia& s) {
    const Eigen::Vector3d d = s.p_BC - c;
    return Eigen::Matrix3d(s.I_C + s.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() -
                                             d * d.transpose()));
  };
  a.I_C = shift(a) + shift(b);
  a.mass = m;
  a.p_BC = c;
}

// The inertia of one URDF link in its own link frame.
SpatialInertia link_inertia(const ModelIR& ir, const urdf::Link& link) {
  SpatialInertia s;
  if (!link.inertial) return s;  // massless helper link
  const urdf::Inertial& in = *link.inertial;
  const Eigen::Isometry3d X_LC = to_isometry(in.origin);
  Eigen::Matrix3d I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  auto fail = [&](const std::string& what) {
    std::ostringstream out;
    out << ir.urdf_path << ": link '" << link.name << "': inertial: " << what;
    throw InputError(out.str());
  };
  if (!std::isfinite(in.mass) || in.mass < 0.0)
    fail("mass must be finite and non-negative (" + std::to_string(in.mass) + ")");
  if (!I.allFinite()) fail("inertia is not finite");
  if (in.mass == 0.0) {
    if (I.norm() > 0.0) fail("zero mass with a non-zero inertia tensor");
    return s;
  }
  // Physical consistency: no negative principal moment, and each principal moment at most
  // the sum of the other two (triangle inequality). A zero tensor with a positive mass is
  // a point mass, which real models use for sensor and marker links.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
  const Eigen::Vector3d d = eig.eigenvalues();
  const double tol = 1e-9 * std::max(1e-12, d.cwiseAbs().maxCoeff());
  if (d.minCoeff() < -tol) {
    std::ostringstream out;
    out << "inertia is not positive definite (principal moments " << d.transpose() << ")";
    fail(out.str());
  }
  if (d(0) + d(1) < d(2) - tol || d(0) + d(2) < d(1) - tol || d(1) + d(2) < d(0) - tol) {
    std::ostringstream out;
    out << "inertia breaks the triangle inequality (principal moments " << d.transpose()
        << ")";
    fail(out.str());
  }
  s.mass = in.mass;
  s.p_BC = X_LC.translation();
  s.I_C = X_LC.linear() * I * X_LC.linear().transpose();
  return s;
}

class TreeBuilder {
 public:
  TreeBuilder(const scenario::AgentSpec& agent, const urdf::ModelInterface& urdf, ModelIR& ir)
      : agent_(agent), urdf_(urdf), ir_(ir) {
    for (std::size_t i = 0; i < agent.driven_joints.size(); ++i)
      driven_rank_[agent.driven_joints[i]] = static_cast<int>(i);
    for (const auto& [name, value] : agent.held_joints) held_[name] = value;
  }

  void build(const urdf::Link& base) {
    Body b;
    b.name = base.name;
    b.joint_type = rbd::JointType::base;
    ir_.bodies.push_back(b);
    add_link(base, 0, Eigen::Isometry3d::Identity());
  }

 private:
  [[noreturn]] void fail(const std::string& element, const std::string& what) const {
    throw InputError(ir_.urdf_path + ": " + element + ": " + what);
  }

  // The rank of a subtree: the first position in driven_joints of any joint below, so
  // that bodies come out in the order the scenario lists its driven joints.
  int rank(const urdf::Link& link) {
    int best = std::numeric_limits<int>::max();
    for (const auto& j : link.child_joints) {
      const auto it = driven_rank_.find(j->name);
      if (it != driven_rank_.end()) best = std::min(best, it->second);
      if (auto child = urdf_.getLink(j->child_link_name)) best = std::min(best, rank(*child));
    }
    return best;
  }

  // Places `link`, whose frame is X_BL in body `body`, and descends into its children.
  void add_link(const urdf::Link& link, int body, const Eigen::Isometry3d& X_BL) {
    SpatialInertia in = link_inertia(ir_, link);
    in.p_BC = X_BL * in.p_BC;
    in.I_C = X_BL.linear() * in.I_C * X_BL.linear().transpose();
    accumulate(ir_.bodies[body].inertia, in);
    if (ir_.bodies[body].name != link.name) ir_.bodies[body].merged_links.push_back(link.name);
    ir_.frames.push_back(Frame{link.name, body, X_BL});

    std::vector<std::pair<int, urdf::JointSharedPtr>> children;
    for (const auto& j : link.child_joints) {
      const auto it = driven_rank_.find(j->name);
      int r = it != driven_rank_.end() ? it->second : std::numeric_limits<int>::max();
      if (auto child = urdf_.getLink(j->child_link_name)) r = std::min(r, rank(*child));
      children.emplace_back(r, j);
    }
    std::stable_sort(children.begin(), children.end(), [](const auto& a, const auto& b) {
      return a.first != b.first ? a.first < b.first : a.second->name < b.second->name;
    });
    for (const auto& [r, joint] : children) add_joint(*joint, body, X_BL);
  }

  void add_joint(const urdf::Joint& joint, int body, const Eigen::Isometry3d& X_BP) {
    const std::string element = "joint '" + joint.name + "'";
    const urdf::LinkConstSharedPtr child = urdf_.getLink(joint.child_link_name);
    if (!child) fail(element, "child link '" + joint.child_link_name + "' not found");
    const Eigen::Isometry3d X_PJ = to_isometry(joint.parent_to_joint_origin_transform);
    const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);

    rbd::JointType type = rbd::JointType::base;
    switch (joint.type) {
      case urdf::Joint::FIXED:
        add_link(*child, body, X_BP * X_PJ);
        return;
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
        type = rbd::JointType::revolute;
        break;
      case urdf::Joint::PRISMATIC:
        type = rbd::JointType::prismatic;
        break;
      default:
        fail(element, "joint type not supported (floating or planar)");
    }
    if (!(axis.norm() > 1e-9) || !axis.allFinite()) fail(element, "axis is zero");
    const Eigen::Vector3d unit_axis = axis.normalized();

    const auto held = held_.find(joint.name);
    const bool driven = driven_rank_.count(joint.name) > 0;
    if (held != held_.end()) {
      // Frozen at its value: the joint becomes part of a rigid transform.
      Eigen::Isometry3d X_JC = Eigen::Isometry3d::Identity();
      if (type == rbd::JointType::revolute)
        X_JC.linear() = Eigen::AngleAxisd(held->second, unit_axis).toRotationMatrix();
      else
        X_JC.translation() = held->second * unit_axis;
      ir_.held_joints.push_back(HeldJoint{joint.name, held->second});
      add_link(*child, body, X_BP * X_PJ * X_JC);
      return;
    }
    if (!driven)
      fail(element, "movable joint is neither in driven_joints nor in held_joints of agent '" +
                        agent_.name + "'");
    Body b;
    b.name = child->name;
    b.parent = body;
    b.joint_type = type;
    b.joint_name = joint.name;
    b.axis = unit_axis;
    b.X_PB0 = X_BP * X_PJ;
    const double inf = std::numeric_limits<double>::infinity();
    if (joint.type == urdf::Joint::CONTINUOUS) {
      b.limits = {-inf, inf, inf, inf};
      if (joint.limits) {
        b.limits.velocity = joint.limits->velocity;
        b.limits.effort = joint.limits->effort;
      }
    } else {
      if (!joint.limits) fail(element, "missing <limit>");
      b.limits = {joint.limits->lower, joint.limits->upper, joint.limits->velocity,
                  joint.limits->effort};
      if (b.limits.lower > b.limits.upper)
        fail(element, "limit lower " + std::to_string(b.limits.lower) + " is above upper " +
                          std::to_string(b.limits.upper));
    }
    ir_.bodies.push_back(b);
    add_link(*child, static_cast<int>(ir_.bodies.size()) - 1, Eigen::Isometry3d::Identity());
  }

  const scenario::AgentSpec& agent_;
  const urdf::ModelInterface& urdf_;
  ModelIR& ir_;
  std::map<std::string, int> driven_rank_;
  std::map<std::string, double> held_;
};

// urdfdom accepts a link that is the child of two joints (a closed loop) and then links it
// into two child lists; a tree needs exactly one parent per link.
void reject_loops(const std::string& path, const urdf::ModelInterface& model) {
  std::map<std::string, std::string> parent_joint;
  for (const auto& [name, joint] : model.joints_) {
    const auto [it, fresh] = parent_joint.emplace(joint->child_link_name, name);
    if (!fresh)
      throw InputError(path + ": link '" + joint->child_link_name + "' is the child of joints '" +
                       it->second + "' and '" + name + "': closed kinematic loops are not supported");
  }
}

urdf::ModelInterfaceSharedPtr parse_urdf(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw InputError(path + ": cannot open the URDF file");
  std::stringstream text;
  text << file.rdbuf();
  check_urdf_text(path, text.str());
  CapturingHandler handler;
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text.str());
  console_bridge::restorePreviousOutputHandler();
  if (!model)
    throw InputError(path + ": not a valid URDF: " +
                     (handler.first_error.empty() ? "parse failed" : printable(handler.first_error, 200)));
  reject_loops(path, *model);
  return model;
}

// True when the subtree of body b (b included) carries mass.
bool subtree_has_mass(const ModelIR& ir, int b) {
  if (ir.bodies[b].inertia.mass > 0.0) return true;
  for (std::size_t c = b + 1; c < ir.bodies.size(); ++c)
    if (ir.bodies[c].parent == b && subtree_has_mass(ir, static_cast<int>(c))) return true;
  return false;
}

}  // namespace

ModelIR build_model_ir(const scenario::AgentSpec& agent, const Eigen::Vector3d& gravity) {
  ModelIR ir;
  ir.name = agent.name;
  ir.urdf_path = agent.urdf;
  ir.base_link = agent.base;
  ir.floating_base = agent.floating_base;
  ir.gravity = gravity;
  const urdf::ModelInterfaceSharedPtr urdf = parse_urdf(agent.urdf);

  const urdf::LinkConstSharedPtr base = urdf->getLink(agent.base);
  if (!base) throw InputError(agent.urdf + ": base link '" + agent.base + "' not found");
  if (agent.floating_base && base != urdf->getRoot())
    throw InputError(agent.urdf + ": base link '" + agent.base +
                     "' must be the URDF root ('" + urdf->getRoot()->name +
                     "') for a floating base");

  for (const auto& name : agent.driven_joints)
    if (!urdf->getJoint(name))
      throw InputError(agent.urdf + ": driven joint '" + name + "' not found");
  for (const auto& [name, value] : agent.held_joints)
    if (!urdf->getJoint(name))
      throw InputError(agent.urdf + ": held joint '" + name + "' not found");

  TreeBuilder(agent, *urdf, ir).build(*base);

  // A fixed base may cut the tree: every driven joint must be below the base.
  for (const auto& name : agent.driven_joints)
    if (ir.find_joint(name) < 0)
      throw InputError(agent.urdf + ": driven joint '" + name + "' is not below base '" +
                       agent.base + "'");
  for (int b = 1; b < static_cast<int>(ir.bodies.size()); ++b)
    if (!subtree_has_mass(ir, b))
      throw InputError(agent.urdf + ": joint '" + ir.bodies[b].joint_name +
                       "' moves no mass (the mass matrix would be singular)");
  if (agent.floating_base && !(ir.total_mass() > 0.0))
    throw InputError(agent.urdf + ": the model has no mass");

  if (agent.mass) {
    const double scale = *agent.mass / ir.total_mass();
    for (auto& b : ir.bodies) {
      b.inertia.mass *= scale;
      b.inertia.I_C *= scale;
    }
  }

  for (const auto& extra : agent.frames) {
    const int parent = ir.find_frame(extra.link);
    if (parent < 0)
      throw InputError(agent.urdf + ": frame '" + extra.name + "': link '" + extra.link +
                       "' not found");
    if (ir.find_frame(extra.name) >= 0)
      throw InputError(agent.urdf + ": frame '" + extra.name + "' already exists");
    Eigen::Isometry3d X_LF = Eigen::Isometry3d::Identity();
    X_LF.linear() = rpy_matrix(extra.rpy);
    X_LF.translation() = extra.xyz;
    const Frame& link = ir.frames[parent];
    ir.frames.push_back(Frame{extra.name, link.body, link.X_BF * X_LF});
  }
  return ir;
}

std::vector<ModelIR> build_scenario_ir(const scenario::Scenario& scenario) {
  std::vector<ModelIR> irs;
  for (const auto& agent : scenario.agents) irs.push_back(build_model_ir(agent, scenario.gravity));
  // Contacts name frames that must exist.
  auto check = [&](const std::string& agent, const std::string& frame, const std::string& c) {
    for (const auto& ir : irs)
      if (ir.name == agent) {
        if (ir.find_frame(frame) < 0)
          throw InputError(scenario.path + ": contacts." + c + ": agent '" + agent +
                           "' has no frame '" + frame + "'");
        return;
      }
  };
  for (const auto& c : scenario.contacts) {
    check(c.agent, c.frame, c.name);
    if (c.kind == control::ContactKind::grasp) check(c.other_agent, c.other_frame, c.name);
  }
  return irs;
}

}  // namespace ergolift::codegen
