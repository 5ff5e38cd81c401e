#include "ergolift/sim/world.hpp"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace ergolift::sim {
namespace {

const codegen::ModelIR& find_ir(const std::vector<codegen::ModelIR>& irs, const std::string& name) {
  for (const auto& ir : irs)
    if (ir.name == name) return ir;
  throw std::invalid_argument("world: the scenario has no agent '" + name + "'");
}

std::string numbers(std::initializer_list<double> v) {
  std::ostringstream o;
  o << std::setprecision(17);
  bool first = true;
  for (double x : v) {
    o << (first ? "" : " ") << x;
    first = false;
  }
  return o.str();
}

std::string pose_attributes(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.rotation());
  const Eigen::Vector3d p = X.translation();
  return "pos=\"" + numbers({p.x(), p.y(), p.z()}) + "\" quat=\"" +
         numbers({q.w(), q.x(), q.y(), q.z()}) + "\"";
}

Eigen::Isometry3d body_world_pose(const mjData* d, int body) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * body);
  X.translation() = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * body);
  return X;
}

// Inserts `text` right after the opening tag of the body named `name`.
void insert_in_body(std::string& xml, const std::string& name, const std::string& text) {
  const std::string key = "<body name=\"" + name + "\"";
  const auto at = xml.find(key);
  if (at == std::string::npos) throw std::runtime_error("world: no MuJoCo body '" + name + "'");
  const auto end = xml.find('>', at);
  xml.insert(end + 1, "\n" + text);
}

// The ground and the mocap bodies of the person's grips, at the initial hand poses.
std::string ground_and_grips(const scenario::Scenario& scenario, const WorldInitialState& init) {
  // Ground plane: its friction is below every foot's, so the foot's (MuJoCo takes the
  // larger of the two geoms') is the one used.
  std::ostringstream ground;
  ground << "<geom name=\"ground\" type=\"plane\" size=\"0 0 1\" contype=\"0\" conaffinity=\"1\""
         << " friction=\"1e-3 1e-5 1e-5\" condim=\"4\"/>\n";
  std::vector<int> human_grasps;
  for (int i = 0; i < static_cast<int>(scenario.contacts.size()); ++i) {
    const auto& c = scenario.contacts[i];
    if (c.kind == control::ContactKind::grasp && c.agent == "human") human_grasps.push_back(i);
  }
  if (init.X_I_human_hand.size() != human_grasps.size())
    throw std::invalid_argument("world: initial state has " +
                                std::to_string(init.X_I_human_hand.size()) +
                                " human hand poses, the scenario " +
                                std::to_string(human_grasps.size()) + " human grasps");
  for (std::size_t k = 0; k < human_grasps.size(); ++k)
    ground << "<body name=\"mocap/" << scenario.contacts[human_grasps[k]].name << "\" mocap=\"true\" "
           << pose_attributes(init.X_I_human_hand[k]) << "/>\n";
  return ground.str();
}

// Foot geoms on the robot's foot bodies.
void add_robot_feet(const scenario::Scenario& scenario, const codegen::ModelIR& robot, const MjcfAgentLayout& lr,
                    const WorldOptions& opt, std::string& xml, std::vector<FootContact>& feet,
                    std::vector<std::array<double, 4>>& soles) {
  for (int i = 0; i < static_cast<int>(scenario.contacts.size()); ++i) {
    const auto& c = scenario.contacts[i];
    if (c.kind != control::ContactKind::foot) continue;
    if (c.agent != "robot") continue;  // the person's feet are not simulated
    const int f = robot.find_frame(c.frame);
    if (f < 0) throw std::invalid_argument("world: contacts." + c.name + ": no robot frame " + c.frame);
    const int b = robot.frames[f].body;
    // Sole frame in the MuJoCo body's frame (the tail's frame of b's group).
    const Eigen::Isometry3d X_TF = lr.X_BT[b].inverse() * robot.frames[f].X_BF;
    Eigen::Isometry3d X_FG = Eigen::Isometry3d::Identity();
    const double hx = 0.5 * (c.sole_x[1] - c.sole_x[0]), hy = 0.5 * (c.sole_y[1] - c.sole_y[0]);
    const double hz = 0.5 * opt.foot_thickness;
    X_FG.translation() = Eigen::Vector3d(0.5 * (c.sole_x[0] + c.sole_x[1]),
                                         0.5 * (c.sole_y[0] + c.sole_y[1]), hz);
    std::ostringstream g;
    g << "<geom name=\"foot/" << c.name << "\" type=\"box\" size=\"" << numbers({hx, hy, hz})
      << "\" " << pose_attributes(X_TF * X_FG) << " contype=\"1\" conaffinity=\"0\" condim=\"4\""
      << " friction=\"" << numbers({c.friction, c.torsional_friction, 1e-5}) << "\""
      << " solref=\"" << numbers({opt.foot_solref[0], opt.foot_solref[1]}) << "\""
      << " solimp=\"" << numbers({opt.foot_solimp[0], opt.foot_solimp[1], opt.foot_solimp[2],
                                  opt.foot_solimp[3], opt.foot_solimp[4]})
      << "\" mass=\"0\"/>";
    insert_in_body(xml, lr.mj_body[b], g.str());
    FootContact fc;
    fc.contact = c.name;
    fc.contact_index = i;
    feet.push_back(fc);
    soles.push_back({hx, hy, hz, 0.0});
  }
  if (feet.empty()) throw std::invalid_argument("world: the scenario gives the robot no foot contact");
}

// Motors on every robot joint.
std::string robot_motors(const codegen::ModelIR& robot, const MjcfAgentLayout& lr, Eigen::VectorXd& effort) {
  std::ostringstream act;
  act << "<actuator>\n";
  effort.resize(robot.n_joints());
  for (int j = 0; j < robot.n_joints(); ++j) {
    const double e = robot.bodies[j + 1].limits.effort;
    effort(j) = e > 0.0 && std::isfinite(e) ? e : std::numeric_limits<double>::infinity();
    act << "  <motor name=\"motor/" << robot.bodies[j + 1].joint_name << "\" joint=\""
        << lr.mj_joint[j + 1] << "\" gear=\"1\"";
    if (std::isfinite(effort(j))) act << " ctrllimited=\"true\" ctrlrange=\"" << numbers({-e, e}) << "\"";
    act << "/>\n";
  }
  act << "</actuator>\n";
  return act.str();
}

// The grasps' welds, holding the relative poses of the initial state: the document `xml`
// with its `motors` is compiled once without them to find those poses.
std::string grasp_welds(const scenario::Scenario& scenario, const codegen::ModelIR& robot,
                        const codegen::ModelIR& object, const MjcfAgentLayout& lr, const MjcfAgentLayout& lo,
                        const WorldInitialState& init, const WorldOptions& opt, const std::string& xml,
                        const std::string& motors, std::vector<GraspWeld>& grasps) {
  const std::string box_body = lo.mj_body[0];
  std::string xml0 = xml;
  xml0.insert(xml0.rfind("</mujoco>"), motors);
  const MjModelPtr m0 = load_mjcf(xml0);
  const MjDataPtr d0(mj_makeData(m0.get()));
  const MujocoAgentIndex ar = index_agent(m0.get(), lr), ao = index_agent(m0.get(), lo);
  write_qpos(ar, init.p_robot, init.R_robot, init.s_robot, d0->qpos);
  write_qpos(ao, init.p_object, init.R_object, Eigen::VectorXd(0), d0->qpos);
  mj_kinematics(m0.get(), d0.get());
  const Eigen::Isometry3d X_IO = body_world_pose(d0.get(), ao.root_body);
  std::ostringstream eq;
  eq << "<equality>\n";
  int human_k = 0;
  for (int i = 0; i < static_cast<int>(scenario.contacts.size()); ++i) {
    const auto& c = scenario.contacts[i];
    if (c.kind != control::ContactKind::grasp) continue;
    const int fo = object.find_frame(c.other_frame);
    if (fo < 0)
      throw std::invalid_argument("world: contacts." + c.name + ": no object frame " + c.other_frame);
    const Eigen::Isometry3d X_OH = object.frames[fo].X_BF;  // handle in the box body
    std::string body1;
    Eigen::Isometry3d X_I1;
    Eigen::Vector3d p_I_hand = Eigen::Vector3d::Zero();  // the hand frame's origin
    GraspWeld gw;
    gw.contact = c.name;
    gw.contact_index = i;
    gw.robot = c.agent == "robot";
    gw.normal_O = Eigen::Vector3d(c.normal[0], c.normal[1], c.normal[2]).normalized();
    if (gw.robot) {
      const int f = robot.find_frame(c.frame);
      if (f < 0) throw std::invalid_argument("world: contacts." + c.name + ": no robot frame " + c.frame);
      const int b = robot.frames[f].body;
      body1 = lr.mj_body[b];
      X_I1 = body_world_pose(d0.get(), ar.body[b]);
      p_I_hand = X_I1 * (lr.X_BT[b].inverse() * robot.frames[f].X_BF).translation();
    } else if (c.agent == "human") {
      body1 = "mocap/" + c.name;
      X_I1 = init.X_I_human_hand[human_k++];
    } else {
      throw std::invalid_argument("world: contacts." + c.name + ": grasp by agent " + c.agent);
    }
    const Eigen::Isometry3d X_1O = X_I1.inverse() * X_IO;
    const Eigen::Quaterniond q(X_1O.rotation());
    // MuJoCo 2.2.2's weld: body2's anchor point (body2 frame) is held at relpose's position
    // in body1's frame, and body2's orientation at relpose's quaternion in body1's frame.
    // A point hold pivots about the hand frame's origin, the point whose acceleration the
    // controller constrains (the scene may leave it a little off the handle).
    const Eigen::Vector3d a = c.point_hold && gw.robot ? Eigen::Vector3d(X_IO.inverse() * p_I_hand)
                                                       : Eigen::Vector3d(X_OH.translation());
    const Eigen::Vector3d p = X_1O * a;
    eq << "  <weld name=\"grasp/" << c.name << "\" body1=\"" << body1 << "\" body2=\"" << box_body
       << "\" anchor=\"" << numbers({a.x(), a.y(), a.z()}) << "\" relpose=\""
       << numbers({p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()}) << "\" solref=\""
       << (gw.robot ? numbers({opt.weld_solref[0], opt.weld_solref[1]})
                    : numbers({opt.human_weld_solref[0], opt.human_weld_solref[1]}))
       << "\" solimp=\""
       << numbers({opt.weld_solimp[0], opt.weld_solimp[1], opt.weld_solimp[2],
                   opt.weld_solimp[3], opt.weld_solimp[4]})
       << "\"" << (c.point_hold ? " torquescale=\"" + numbers({opt.point_hold_torquescale}) + "\"" : std::string()) << "/>\n";
    grasps.push_back(gw);
  }
  eq << "</equality>\n";
  return eq.str();
}

}  // namespace

World::World(const scenario::Scenario& scenario, const std::vector<codegen::ModelIR>& irs,
             const WorldInitialState& initial, const WorldOptions& opt) {
  // The robot starts pressed a hair into the ground: a sole resting exactly on it can be
  // 1e-16 m above it in floating point, and then MuJoCo finds no contact in the first step.
  WorldInitialState init = initial;
  init.p_robot.z() -= opt.initial_penetration;
  const codegen::ModelIR& robot = find_ir(irs, "robot");
  const codegen::ModelIR& object = find_ir(irs, "object");
  if (init.s_robot.size() != robot.n_joints())
    throw std::invalid_argument("world: initial state has " + std::to_string(init.s_robot.size()) +
                                " robot joints, the model " + std::to_string(robot.n_joints()));
  MjcfOptions mo;
  mo.model_name = "ergolift_sim_" + scenario.name;
  mo.timestep = opt.timestep;
  Eigen::Isometry3d X_robot = Eigen::Isometry3d::Identity(), X_object = Eigen::Isometry3d::Identity();
  X_robot.linear() = init.R_robot;
  X_robot.translation() = init.p_robot;
  X_object.linear() = init.R_object;
  X_object.translation() = init.p_object;
  mo.base_poses = {X_robot, X_object};
  mo.joint_ranges = false;
  mo.worldbody_extra = ground_and_grips(scenario, init);

  MjcfDocument doc = build_mjcf({&robot, &object}, mo);
  const MjcfAgentLayout& lr = doc.agents[0];
  const MjcfAgentLayout& lo = doc.agents[1];
  std::string xml = doc.xml;
  add_robot_feet(scenario, robot, lr, opt, xml, feet_, sole_);
  const std::string motors = robot_motors(robot, lr, effort_);
  const std::string welds = grasp_welds(scenario, robot, object, lr, lo, init, opt, xml, motors, grasps_);
  const auto end = xml.rfind("</mujoco>");
  xml.insert(end, motors + welds);
  xml_ = xml;
  m_ = load_mjcf(xml_);
  m_->opt.cone = opt.elliptic_cones ? mjCONE_ELLIPTIC : mjCONE_PYRAMIDAL;
  m_->opt.impratio = opt.impratio;
  d_.reset(mj_makeData(m_.get()));
  robot_ = index_agent(m_.get(), lr);
  object_ = index_agent(m_.get(), lo);
  actuator_.resize(robot.n_joints());
  for (int j = 0; j < robot.n_joints(); ++j) {
    actuator_[j] = mj_name2id(m_.get(), mjOBJ_ACTUATOR, ("motor/" + robot.bodies[j + 1].joint_name).c_str());
    if (actuator_[j] < 0) throw std::runtime_error("world: no actuator for " + robot.bodies[j + 1].joint_name);
  }
  for (auto& g : grasps_) {
    const auto& c = scenario.contacts[g.contact_index];
    g.equality = mj_name2id(m_.get(), mjOBJ_EQUALITY, ("grasp/" + g.contact).c_str());
    g.hand_body = m_->eq_obj1id[g.equality];
    if (!g.robot) g.mocap = m_->body_mocapid[g.hand_body];
    g.handle_site = object_.site[object.find_frame(c.other_frame)];
    if (g.equality < 0 || g.hand_body < 0 || g.handle_site < 0 || (!g.robot && g.mocap < 0))
      throw std::runtime_error("world: grasp " + g.contact + " is incomplete in the MuJoCo model");
  }
  for (auto& f : feet_) {
    f.geom = mj_name2id(m_.get(), mjOBJ_GEOM, ("foot/" + f.contact).c_str());
    if (f.geom < 0) throw std::runtime_error("world: no foot geom for " + f.contact);
  }
  write_qpos(robot_, init.p_robot, init.R_robot, init.s_robot, d_->qpos);
  write_qpos(object_, init.p_object, init.R_object, Eigen::VectorXd(0), d_->qpos);
  mju_zero(d_->qvel, m_->nv);
  set_human_hands(init.X_I_human_hand);
  mj_forward(m_.get(), d_.get());
  // The welds hold the initial relative poses: check that they are met.
  for (int r = 0; r < d_->nefc; ++r)
    if (d_->efc_type[r] == mjCNSTR_EQUALITY && std::abs(d_->efc_pos[r]) > 1e-6)
      throw std::runtime_error("world: weld residual " + std::to_string(d_->efc_pos[r]) +
                               " at the initial state (relpose/anchor semantics)");
}

void World::set_robot_torques(const Eigen::Ref<const Eigen::VectorXd>& tau) {
  for (int j = 0; j < static_cast<int>(actuator_.size()); ++j) d_->ctrl[actuator_[j]] = tau(j);
}

void World::set_human_hands(const std::vector<Eigen::Isometry3d>& X) {
  int k = 0;
  for (const auto& g : grasps_) {
    if (g.robot) continue;
    const Eigen::Isometry3d& Xk = X.at(k++);
    const Eigen::Quaterniond q(Xk.rotation());
    for (int i = 0; i < 3; ++i) d_->mocap_pos[3 * g.mocap + i] = Xk.translation()(i);
    d_->mocap_quat[4 * g.mocap + 0] = q.w();
    d_->mocap_quat[4 * g.mocap + 1] = q.x();
    d_->mocap_quat[4 * g.mocap + 2] = q.y();
    d_->mocap_quat[4 * g.mocap + 3] = q.z();
  }
}

void World::step() { mj_step(m_.get(), d_.get()); }

namespace {
void free_state(const mjData* d, const MujocoAgentIndex& a, Eigen::Vector3d& p, Eigen::Matrix3d& R,
                Eigen::Ref<Eigen::VectorXd> nu6) {
  const double* q = d->qpos + a.free_qpos;
  p = Eigen::Vector3d(q[0], q[1], q[2]);
  R = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
  const double* v = d->qvel + a.free_dof;
  nu6.head<3>() = Eigen::Vector3d(v[0], v[1], v[2]);
  nu6.tail<3>() = R * Eigen::Vector3d(v[3], v[4], v[5]);
}
}  // namespace

void World::robot_state(Eigen::Vector3d& p_IB, Eigen::Matrix3d& R_IB, Eigen::VectorXd& s,
                        Eigen::VectorXd& nu) const {
  const int n = static_cast<int>(robot_.joint_qpos.size());
  s.resize(n);
  nu.resize(6 + n);
  free_state(d_.get(), robot_, p_IB, R_IB, nu.head<6>());
  for (int j = 0; j < n; ++j) {
    s(j) = d_->qpos[robot_.joint_qpos[j]];
    nu(6 + j) = d_->qvel[robot_.joint_dof[j]];
  }
}

void World::object_state(Eigen::Vector3d& p_IB, Eigen::Matrix3d& R_IB, Eigen::VectorXd& nu) const {
  nu.resize(6);
  free_state(d_.get(), object_, p_IB, R_IB, nu.head<6>());
}

Eigen::Vector3d World::robot_com() const {
  return Eigen::Map<const Eigen::Vector3d>(d_->subtree_com + 3 * robot_.root_body);
}

double World::robot_root_height() const { return d_->qpos[robot_.free_qpos + 2]; }

Eigen::Vector3d World::handle_position(int g) const {
  return Eigen::Map<const Eigen::Vector3d>(d_->site_xpos + 3 * grasps_[g].handle_site);
}

Eigen::Matrix3d World::handle_rotation(int g) const {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d_->site_xmat +
                                                                       9 * grasps_[g].handle_site);
}

Eigen::Matrix<double, 6, 1> World::grasp_wrench_on_object(int g) const {
  const mjModel* m = m_.get();
  const mjData* d = d_.get();
  std::vector<mjtNum> f(d->nefc, 0.0), qf(m->nv, 0.0);
  bool any = false;
  for (int r = 0; r < d->nefc; ++r)
    if (d->efc_type[r] == mjCNSTR_EQUALITY && d->efc_id[r] == grasps_[g].equality) {
      f[r] = d->efc_force[r];
      any = true;
    }
  Eigen::Matrix<double, 6, 1> w = Eigen::Matrix<double, 6, 1>::Zero();
  if (!any) return w;
  mj_mulJacTVec(m, const_cast<mjData*>(d), qf.data(), f.data());
  // The box's free-joint generalized force: [force (world); torque (body axes)] at its origin.
  const int a = object_.free_dof;
  const Eigen::Matrix3d R_IO = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(
      d->xmat + 9 * object_.root_body);
  const Eigen::Vector3d force(qf[a], qf[a + 1], qf[a + 2]);
  const Eigen::Vector3d n_O = R_IO * Eigen::Vector3d(qf[a + 3], qf[a + 4], qf[a + 5]);
  const Eigen::Vector3d p_O = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * object_.root_body);
  w.head<3>() = force;
  w.tail<3>() = n_O + (p_O - handle_position(g)).cross(force);
  return w;
}

std::vector<FootContact> World::robot_feet() const {
  const mjModel* m = m_.get();
  const mjData* d = d_.get();
  std::vector<FootContact> feet = feet_;
  std::vector<Eigen::Vector3d> moment(feet.size(), Eigen::Vector3d::Zero());
  for (std::size_t k = 0; k < feet.size(); ++k) {
    FootContact& fc = feet[k];
    const Eigen::Matrix3d R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->geom_xmat + 9 * fc.geom);
    const Eigen::Vector3d c = Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * fc.geom);
    const auto& s = sole_[k];
    int n = 0;
    for (double sx : {-1.0, 1.0})
      for (double sy : {-1.0, 1.0}) {
        const Eigen::Vector3d p = c + R * Eigen::Vector3d(sx * s[0], sx * sy * s[1], -s[2]);
        fc.corners[n++] = p.head<2>();
      }
  }
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& con = d->contact[i];
    for (std::size_t k = 0; k < feet.size(); ++k) {
      const int geom = feet[k].geom;
      if (con.geom1 != geom && con.geom2 != geom) continue;
      mjtNum f6[6];
      mj_contactForce(m, d, i, f6);
      const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> frame(con.frame);
      // Rows of the contact frame: normal (from geom1 to geom2), then the tangents; the
      // force acts on geom2 along these axes.
      Eigen::Vector3d fw = frame.transpose() * Eigen::Vector3d(f6[0], f6[1], f6[2]);
      if (con.geom1 == geom) fw = -fw;
      feet[k].force += fw;
      feet[k].normal_force += fw.z();
      moment[k] += Eigen::Vector3d(con.pos[0], con.pos[1], con.pos[2]) * fw.z();
    }
  }
  for (std::size_t k = 0; k < feet.size(); ++k)
    if (feet[k].normal_force > 0.0) feet[k].cop = moment[k] / feet[k].normal_force;
  return feet;
}

}  // namespace ergolift::sim

namespace ergolift::sim {

void World::release_grasp(int g) {
  if (g < 0 || g >= static_cast<int>(grasps_.size())) throw std::invalid_argument("release_grasp: no grasp " + std::to_string(g));
  m_->eq_active[grasps_[static_cast<std::size_t>(g)].equality] = 0;
}

double World::object_mass() const {
  double m = 0.0;
  for (int b : object_.body) m += m_->body_mass[b];
  return m;
}

void World::set_object_mass(double mass) {
  if (!(mass > 0.0)) throw std::invalid_argument("set_object_mass: " + std::to_string(mass) + " kg is not a mass");
  const double scale = mass / object_mass();
  for (int b : object_.body) {
    m_->body_mass[b] *= scale;
    for (int i = 0; i < 3; ++i) m_->body_inertia[3 * b + i] *= scale;
  }
  // The step reads body_mass and body_inertia directly (mj_setConst would reset the state).
}

}  // namespace ergolift::sim
