#include "ergolift/sim/mjcf_builder.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace ergolift::sim {
namespace {

using codegen::Body;
using codegen::ModelIR;

// Shortest text that reads back as the same double.
std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string vec(const Eigen::Vector3d& v) {
  return num(v.x()) + " " + num(v.y()) + " " + num(v.z());
}

std::string quat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return num(q.w()) + " " + num(q.x()) + " " + num(q.y()) + " " + num(q.z());
}

std::string escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// Exactly zero mass and inertia: the body contributes nothing to the dynamics.
bool massless(const Body& b) {
  return b.inertia.mass == 0.0 && b.inertia.I_C.isZero(0.0);
}

// One agent: how IR bodies group into MuJoCo bodies, and the text of its tree.
class AgentWriter {
 public:
  AgentWriter(const ModelIR& ir, const Eigen::Isometry3d& X_WB, const MjcfOptions& options)
      : ir_(ir), X_WB_(X_WB), options_(options) {
    const int nb = static_cast<int>(ir.bodies.size());
    if (nb == 0) fail("has no bodies");
    children_.resize(nb);
    for (int b = 1; b < nb; ++b) {
      const int p = ir.bodies[b].parent;
      if (p < 0 || p >= b) fail("body " + ir.bodies[b].name + " is not in topological order");
      children_[p].push_back(b);
    }
    head_.resize(nb);
    layout_.agent = ir.name;
    layout_.floating_base = ir.floating_base;
    layout_.mj_body.resize(nb);
    layout_.tail.resize(nb);
    layout_.X_BT.assign(nb, Eigen::Isometry3d::Identity());
    layout_.mj_joint.resize(nb);
    for (int b = 0; b < nb; ++b) {
      const int p = ir.bodies[b].parent;
      // A moving massless parent with one child shares its MuJoCo body with that child.
      head_[b] = (b > 0 && p > 0 && massless(ir.bodies[p]) && children_[p].size() == 1)
                     ? head_[p]
                     : b;
      if (b > 0) layout_.mj_joint[b] = prefixed(ir.bodies[b].joint_name);
    }
    for (int b = 1; b < nb; ++b) {
      if (massless(ir.bodies[b]) && children_[b].size() != 1) {
        fail("moving body " + ir.bodies[b].name + " is massless and has " +
             std::to_string(children_[b].size()) +
             " children; MuJoCo needs mass on moving bodies and the joint cannot be merged "
             "exactly into a child");
      }
    }
    if (ir.floating_base && massless(ir.bodies[0])) {
      fail("floating base " + ir.bodies[0].name + " is massless");
    }
    // Tails and X_BT, from the tail up the chain.
    for (int b = nb - 1; b >= 0; --b) {
      const bool is_tail = children_[b].size() != 1 || head_[children_[b][0]] != head_[b];
      if (is_tail) {
        layout_.tail[b] = b;
      } else {
        const int c = children_[b][0];
        layout_.tail[b] = layout_.tail[c];
        layout_.X_BT[b] = ir.bodies[c].X_PB0 * layout_.X_BT[c];
      }
    }
    for (int b = 0; b < nb; ++b) {
      layout_.mj_body[b] = prefixed(ir.bodies[layout_.tail[b]].name);
    }
    frames_of_.resize(nb);
    layout_.site.assign(ir.frames.size(), std::string());
    for (std::size_t f = 0; f < ir.frames.size(); ++f) {
      const int b = ir.frames[f].body;
      if (b < 0 || b >= nb) fail("frame " + ir.frames[f].name + " names no body");
      frames_of_[b].push_back(static_cast<int>(f));
      // A frame on a merged massless body moves with the joints after it: no site.
      if (options.frame_sites && layout_.tail[b] == b) layout_.site[f] = prefixed(ir.frames[f].name);
    }
    if (ir.floating_base) layout_.free_joint = prefixed("floating_base");
  }

  void write(std::ostringstream& out) { write_group(out, 0, X_WB_, 2); }

  MjcfAgentLayout layout() const { return layout_; }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument("MJCF from model IR: agent " + ir_.name + ": " + what);
  }

  std::string prefixed(const std::string& name) const { return ir_.name + "/" + name; }

  // Writes the MuJoCo body of the group that starts at IR body `head`; X_PH is the pose
  // of `head` at s = 0 in the parent MuJoCo body (which has the frame of its IR tail).
  void write_group(std::ostringstream& out, int head, const Eigen::Isometry3d& X_PH,
                   int depth) {
    const std::string pad(depth * 2, ' ');
    const int tail = layout_.tail[head];
    const Eigen::Isometry3d X_PM = X_PH * layout_.X_BT[head];
    out << pad << "<body name=\"" << escaped(layout_.mj_body[head]) << "\" pos=\""
        << vec(X_PM.translation()) << "\" quat=\"" << quat(X_PM.linear()) << "\">\n";
    if (head == 0 && ir_.floating_base) {
      out << pad << "  <freejoint name=\"" << escaped(layout_.free_joint) << "\"/>\n";
    }
    // The members of the group in chain order: head, its only child, ..., tail.
    std::vector<int> members{head};
    while (members.back() != tail) members.push_back(children_[members.back()][0]);
    for (int b : members) {
      if (b == 0) continue;
      const Body& body = ir_.bodies[b];
      // Joint b acts at body b's frame, which sits at X_BT^-1 in the tail's frame.
      const Eigen::Isometry3d X_TB = layout_.X_BT[b].inverse();
      const bool revolute = body.joint_type == rbd::JointType::revolute;
      if (!revolute && body.joint_type != rbd::JointType::prismatic) {
        fail("body " + body.name + " has no revolute or prismatic joint");
      }
      out << pad << "  <joint name=\"" << escaped(layout_.mj_joint[b]) << "\" type=\""
          << (revolute ? "hinge" : "slide") << "\" pos=\"" << vec(X_TB.translation())
          << "\" axis=\"" << vec(X_TB.linear() * body.axis) << "\"";
      const auto& lim = body.limits;
      const bool ranged = options_.joint_ranges && std::isfinite(lim.lower) &&
                          std::isfinite(lim.upper) && lim.lower < lim.upper;
      if (ranged) {
        out << " limited=\"true\" range=\"" << num(body.limits.lower) << " "
            << num(body.limits.upper) << "\"";
      } else {
        out << " limited=\"false\"";
      }
      out << " damping=\"0\" stiffness=\"0\" armature=\"0\" frictionloss=\"0\"/>\n";
    }
    const Body& tb = ir_.bodies[tail];
    if (!massless(tb)) {
      // Principal moments and axes computed here (to rounding): MuJoCo's own
      // diagonalization of fullinertia stops at a relative error near 1e-8.
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(tb.inertia.I_C);
      Eigen::Matrix3d R = eig.eigenvectors();
      if (R.determinant() < 0) R.col(2) = -R.col(2);
      const Eigen::Vector3d& d = eig.eigenvalues();
      out << pad << "  <inertial pos=\"" << vec(tb.inertia.p_BC) << "\" quat=\"" << quat(R)
          << "\" mass=\"" << num(tb.inertia.mass) << "\" diaginertia=\"" << vec(d) << "\"/>\n";
    }
    if (options_.frame_sites) {
      for (int f : frames_of_[tail]) {
        const Eigen::Isometry3d& X_BF = ir_.frames[f].X_BF;
        out << pad << "  <site name=\"" << escaped(layout_.site[f]) << "\" pos=\""
            << vec(X_BF.translation()) << "\" quat=\"" << quat(X_BF.linear())
            << "\" size=\"0.005\"/>\n";
      }
    }
    for (int c : children_[tail]) write_group(out, c, ir_.bodies[c].X_PB0, depth + 1);
    out << pad << "</body>\n";
  }

  const ModelIR& ir_;
  Eigen::Isometry3d X_WB_;
  const MjcfOptions& options_;
  std::vector<std::vector<int>> children_;
  std::vector<int> head_;
  std::vector<std::vector<int>> frames_of_;
  MjcfAgentLayout layout_;
};

}  // namespace

MjcfDocument build_mjcf(const std::vector<const codegen::ModelIR*>& irs,
                        const MjcfOptions& options) {
  if (irs.empty()) throw std::invalid_argument("MJCF from model IR: no agents given");
  for (const auto* ir : irs) {
    if (ir == nullptr) throw std::invalid_argument("MJCF from model IR: null agent");
    if (ir->gravity != irs.front()->gravity) {
      throw std::invalid_argument("MJCF from model IR: agent " + ir->name +
                                  " has a gravity different from agent " +
                                  irs.front()->name);
    }
  }
  std::ostringstream out;
  out << "<mujoco model=\"" << escaped(options.model_name) << "\">\n"
      << "  <compiler angle=\"radian\" inertiafromgeom=\"false\" boundmass=\"0\" "
         "boundinertia=\"0\" balanceinertia=\"false\" settotalmass=\"-1\" "
         "fusestatic=\"false\"/>\n"
      << "  <option timestep=\"" << num(options.timestep) << "\" gravity=\""
      << vec(irs.front()->gravity) << "\"/>\n"
      << "  <worldbody>\n"
      << options.worldbody_extra;
  MjcfDocument doc;
  for (std::size_t i = 0; i < irs.size(); ++i) {
    const Eigen::Isometry3d X_WB =
        i < options.base_poses.size() ? options.base_poses[i] : Eigen::Isometry3d::Identity();
    AgentWriter writer(*irs[i], X_WB, options);
    writer.write(out);
    doc.agents.push_back(writer.layout());
  }
  out << "  </worldbody>\n" << options.model_extra << "</mujoco>\n";
  doc.xml = out.str();
  return doc;
}

std::string mjcf_from_ir(const std::vector<const codegen::ModelIR*>& irs,
                         const MjcfOptions& options) {
  return build_mjcf(irs, options).xml;
}

}  // namespace ergolift::sim
