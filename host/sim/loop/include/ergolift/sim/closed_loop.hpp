#pragma once
// The closed loop of `ergolift sim` (simulation.hpp) for a generated scenario S: the world
// built from S's scenario file, the person driven by the motion, S's controller in the loop
// at its period. Include S's generated controller header before this one (the controller is
// compiled once, in its own library).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>

#include "ergolift/codegen/ir_builder.hpp"
#include "ergolift/scenario/scenario.hpp"
#include "ergolift/config/standing_scene.hpp"
#include "ergolift/platform/drives_config.hpp"
#include "ergolift/sim/human_motion.hpp"
#include "ergolift/sim/posture_at_handles.hpp"
#include "ergolift/sim/measures.hpp"
#include "ergolift/sim/planned_postures.hpp"
#include "ergolift/sim/robot_computer_link.hpp"
#include "ergolift/sim/robot_references.hpp"
#include "ergolift/sim/simulation.hpp"
#include "ergolift/sim/world.hpp"


namespace ergolift::sim {

template <class S>
struct ClosedLoop {
  using Robot = typename S::Robot;
  using Human = typename S::Human;
  using Object = typename S::Object;
  using Sizes = control::CoupledSizes<S>;
  using Vector6d = Eigen::Matrix<double, 6, 1>;

  struct HumanState {
    rbd::Configuration<Human> q;
    rbd::Velocity<Human> nu = rbd::Velocity<Human>::Zero();
  };

  static rbd::Configuration<Human> to_configuration(const HumanPose& p) {
    rbd::Configuration<Human> q;
    q.p_IB = p.p_IB;
    q.R_IB = p.R_IB;
    q.s = p.s;
    return q;
  }

  // q(t) and ν(t) by central differences of the motion (step h).
  static HumanState human_state(const HumanMotion& motion, double t, double h) {
    const HumanPose a = motion.at(t - h), b = motion.at(t + h);
    HumanState st;
    st.q = to_configuration(motion.at(t));
    st.nu.template head<3>() = (b.p_IB - a.p_IB) / (2 * h);
    st.nu.template segment<3>(3) = measures::log_so3(b.R_IB * a.R_IB.transpose()) / (2 * h);
    st.nu.template tail<Human::n_joints>() = (b.s - a.s) / (2 * h);
    return st;
  }

  // Inverse dynamics of the person: from the hand wrenches (what the box applies to each hand,
  // at the hand frames), the feet wrenches (base rows, minimum norm) and the joint torques.
  struct HumanDynamics {
    rbd::Workspace<Human> ws;
    rbd::MassMatrix<Human> M;
    rbd::Velocity<Human> h;
    std::array<rbd::FrameJacobian<Human>, Sizes::n_contacts> J;
    std::vector<int> hands, feet;  // contact indices in S::contacts

    HumanDynamics() {
      for (int i = 0; i < Sizes::n_contacts; ++i) {
        if (S::contacts[i].agent != control::Agent::human) continue;
        (S::contacts[i].kind == control::ContactKind::foot ? feet : hands).push_back(i);
      }
    }

    void update(const HumanState& st) {
      rbd::forward_kinematics<Human>(st.q, ws);
      rbd::mass_matrix<Human>(ws, M);
      rbd::bias_forces<Human>(ws, st.nu, h);
      for (int i : hands) rbd::frame_jacobian<Human>(ws, S::contacts[i].frame, J[i]);
      for (int i : feet) rbd::frame_jacobian<Human>(ws, S::contacts[i].frame, J[i]);
    }

    // Returns the joint torques; writes the feet wrenches (6 per foot contact, in order).
    Eigen::Matrix<double, Human::n_joints, 1> solve(const rbd::Velocity<Human>& nu_dot,
                                                    const std::vector<Vector6d>& w_hands,
                                                    Eigen::VectorXd& w_feet) const {
      rbd::Velocity<Human> r = M * nu_dot + h;
      for (std::size_t k = 0; k < hands.size(); ++k) r -= J[hands[k]].transpose() * w_hands[k];
      Eigen::MatrixXd A(6, 6 * feet.size());
      for (std::size_t k = 0; k < feet.size(); ++k)
        A.middleCols(6 * k, 6) = J[feet[k]].template leftCols<6>().transpose();
      w_feet = A.transpose() * (A * A.transpose()).ldlt().solve(r.template head<6>());
      for (std::size_t k = 0; k < feet.size(); ++k)
        r -= J[feet[k]].transpose() * w_feet.segment<6>(6 * k);
      return r.template tail<Human::n_joints>();
    }
  };

  // The robot's joints s with its base placed as the controller places its references: the
  // first robot foot where it is in q_start.
  static rbd::Configuration<Robot> on_the_start_feet(const rbd::Configuration<Robot>& q_start,
                                                     const Eigen::VectorXd& s) {
    int anchor = -1;
    for (const auto& c : S::contacts)
      if (anchor < 0 && c.agent == control::Agent::robot && c.kind == control::ContactKind::foot) anchor = c.frame;
    rbd::Workspace<Robot> ws;
    rbd::forward_kinematics<Robot>(q_start, ws);
    const Eigen::Isometry3d X_I_anchor = rbd::frame_pose<Robot>(ws, anchor);
    rbd::Configuration<Robot> q;
    q.s = s;
    rbd::forward_kinematics<Robot>(q, ws);
    const Eigen::Isometry3d X_IB = X_I_anchor * rbd::frame_pose<Robot>(ws, anchor).inverse();
    q.p_IB = X_IB.translation();
    q.R_IB = X_IB.linear();
    return q;
  }

  // Between neighbouring planned postures, `subdivisions` − 1 more: each the blend of its
  // neighbours (joints and base positions linearly, base orientations by slerp, the box on
  // the line between) moved the least, in the weighted norm, that puts the soles where they
  // are and the hands at the handles (posture_at_handles.hpp without its balance row: the
  // planned postures balance with the box's load). A blend alone left the person's hands
  // 21.6 mm off the robot's reference hands, and the lift failed at 1.8 s.
  static std::vector<PlannedPosture> refine_planned(const std::vector<PlannedPosture>& planned, int subdivisions) {
    PostureOptions free;
    free.balance = false;
    free.knee_start = 0.0;  // the planned knees as they are
    free.trunk_weight = 1.0;
    auto blend_agent = [](const PlannedAgent& a, const PlannedAgent& b, double f) {
      PlannedAgent c;
      c.p_IB = (1.0 - f) * a.p_IB + f * b.p_IB;
      c.R_IB = Eigen::Quaterniond(a.R_IB).slerp(f, Eigen::Quaterniond(b.R_IB)).toRotationMatrix();
      c.s = (1.0 - f) * a.s + f * b.s;
      return c;
    };
    auto corrected = [&](auto model_tag, const PlannedAgent& a, const PlannedPosture& at, control::Agent agent) {
      using M = decltype(model_tag);
      rbd::Configuration<M> q;
      q.p_IB = a.p_IB;
      q.R_IB = a.R_IB;
      q.s = a.s;
      q = posture_at_handles<S>(agent, q, handle_positions<S>(agent, at.p_box, at.R_box), free);
      PlannedAgent out;
      out.p_IB = q.p_IB;
      out.R_IB = q.R_IB;
      out.s = q.s;
      return out;
    };
    std::vector<PlannedPosture> out{planned.front()};
    for (std::size_t k = 0; k + 1 < planned.size(); ++k) {
      const PlannedPosture& a = planned[k];
      const PlannedPosture& b = planned[k + 1];
      for (int i = 1; i < subdivisions; ++i) {
        const double f = static_cast<double>(i) / subdivisions;
        PlannedPosture m;
        m.height = (1.0 - f) * a.height + f * b.height;
        m.p_box = (1.0 - f) * a.p_box + f * b.p_box;
        m.R_box = Eigen::Quaterniond(a.R_box).slerp(f, Eigen::Quaterniond(b.R_box)).toRotationMatrix();
        m.robot = corrected(Robot{}, blend_agent(a.robot, b.robot, f), m, control::Agent::robot);
        m.human = corrected(Human{}, blend_agent(a.human, b.human, f), m, control::Agent::human);
        out.push_back(m);
      }
      out.push_back(b);
    }
    return out;
  }

  // robot_arms, human_arms: the arm joints the standing scenes move (config::StandingScene).
  static SimReport run(const SimOptions& opt, std::vector<SimSample>* log,
                       const std::function<void(double, double, const SimSample&)>& progress,
                       const config::ArmJoints& robot_arms = config::find_arm_joints<Robot>(),
                       const config::ArmJoints& human_arms = config::find_arm_joints<Human>()) {
    const auto wall0 = std::chrono::steady_clock::now();
    const scenario::Scenario scenario = scenario::load_scenario(opt.scenario);
    const std::vector<codegen::ModelIR> irs = codegen::build_scenario_ir(scenario);
    for (const auto& ir : irs)
      if ((ir.name == "robot" && ir.n_joints() != Robot::n_joints) ||
          (ir.name == "human" && ir.n_joints() != Human::n_joints))
        throw ergolift::InputError(opt.scenario + ": agents." + ir.name + ": " +
                                  std::to_string(ir.n_joints()) +
                                  " joints, the kernels were generated for another count");
    // Both agents stand at the box in a standing scene (config::StandingScene): at the low
    // height, their arms reaching for it, or, when the robot's whole body reaches, at the
    // height its arms reach standing, from which both agents bend down to the low box
    // (posture_at_handles.hpp). The box then goes in a straight line from the low height to
    // the high scene's hands.
    using Scene = config::StandingScene<S>;
    const bool whole_body = opt.robot_whole_body;
    const Scene low = Scene::make(scenario, robot_arms, human_arms,
                                  whole_body ? opt.robot_stand_height : opt.robot_heights[0], opt.robot_elbow_margin);
    const Scene high =
        Scene::make(scenario, robot_arms, human_arms, opt.robot_heights[1], opt.robot_elbow_margin);
    Eigen::Vector3d p_box_low = low.inputs.q_object.p_IB, p_box_high = high.inputs.q_object.p_IB;
    if (whole_body) {
      p_box_low.z() = opt.robot_heights[0];
      // The box ends where the robot's arms reach it standing at the high height: as far
      // ahead of the robot's feet as in the high scene. Straight up from the low box, the
      // high box came so close that the elbows reached their bound and the robot leaned
      // back to hold it (CoP margin 14.9 mm against 32.2 mm).
      p_box_high = p_box_low;
      p_box_high.z() = opt.robot_heights[1];
      p_box_high.x() += (high.inputs.q_object.p_IB.x() - high.inputs.q_robot.p_IB.x()) -
                        (low.inputs.q_object.p_IB.x() - low.inputs.q_robot.p_IB.x());
    }
    auto handles = [&](const Eigen::Vector3d& p_box, control::Agent agent) {
      return handle_positions<S>(agent, p_box, low.inputs.q_object.R_IB);
    };
    // The robot's elbows stay `robot_elbow_margin` inside their limits, as in its scenes.
    PostureOptions robot_body;
    for (int j = 0; j < Robot::n_joints; ++j) {
      robot_body.lower.push_back(Robot::joint_limits[j].lower);
      robot_body.upper.push_back(Robot::joint_limits[j].upper);
    }
    for (const auto& name : robot_arms.elbow) {
      const int j = config::joint_index<Robot>(name);
      if (j < 0) continue;
      robot_body.lower[j] += opt.robot_elbow_margin;
      robot_body.upper[j] -= opt.robot_elbow_margin;
    }
    PostureOptions robot_squat = robot_body, robot_path = robot_body;
    robot_squat.trunk_weight = opt.robot_squat_trunk_weight;
    robot_path.trunk_weight = opt.robot_path_trunk_weight;
    // An agent's posture with the box at p_to, continued from q (the box at p_from) in steps
    // of at most 5 cm of the box, so that each solve starts near its answer.
    auto continue_to = [&](auto q, const Eigen::Vector3d& p_from, const Eigen::Vector3d& p_to, control::Agent agent,
                           const PostureOptions& robot_options) {
      const int steps = std::max(1, static_cast<int>(std::ceil((p_to - p_from).norm() / 0.05)));
      for (int k = 1; k <= steps; ++k) {
        const Eigen::Vector3d p = p_from + (p_to - p_from) * (static_cast<double>(k) / steps);
        try {
          q = posture_at_handles<S>(agent, q, handles(p, agent),
                                    agent == control::Agent::robot ? robot_options : PostureOptions{});
        } catch (const std::runtime_error& e) {
          throw std::runtime_error(std::string(e.what()) + ", with the box at height " + std::to_string(p.z()) + " m");
        }
      }
      return q;
    };
    // A lift from the planner's postures instead (`references_in`): the world starts from the
    // first, the person's path goes through their postures, the robot's references are its.
    std::vector<PlannedPosture> planned;
    if (!opt.references_in.empty()) {
      planned = read_planned_postures(opt.references_in,
                                      std::vector<std::string_view>(Robot::joint_names.begin(), Robot::joint_names.end()),
                                      std::vector<std::string_view>(Human::joint_names.begin(), Human::joint_names.end()));
      p_box_low = planned.front().p_box;
      p_box_high = planned.back().p_box;
      planned = refine_planned(planned, opt.planned_subdivisions);
      if (planned.size() > static_cast<std::size_t>(control::kMaxPostures))
        throw ergolift::InputError(opt.references_in + ": postures: " + std::to_string(planned.size()) +
                                  " postures with their subdivisions, the controller takes at most " +
                                  std::to_string(control::kMaxPostures));
    }
    Eigen::Matrix3d R_box_start = planned.empty() ? low.inputs.q_object.R_IB : planned.front().R_box;
    rbd::Configuration<Robot> q_robot_start = low.inputs.q_robot;
    if (!planned.empty()) {
      q_robot_start.p_IB = planned.front().robot.p_IB;
      q_robot_start.R_IB = planned.front().robot.R_IB;
      q_robot_start.s = planned.front().robot.s;
    } else if (whole_body) {
      q_robot_start = continue_to(low.inputs.q_robot, low.inputs.q_object.p_IB, p_box_low, control::Agent::robot, robot_squat);
    }
    // The person's path: with their hands at the box's handles as the box goes from the low
    // height to the high one (posture_at_handles.hpp: squatting, balanced, the feet where the
    // low scene put them), or between standing scenes at human_heights, the hands that high
    // wherever the box is.
    std::vector<HumanPose> path;
    auto to_pose = [](const rbd::Configuration<Human>& q) {
      HumanPose p;
      p.p_IB = q.p_IB;
      p.R_IB = q.R_IB;
      p.s = q.s;
      return p;
    };
    if (!planned.empty()) {
      for (const PlannedPosture& pp : planned) {
        HumanPose pose;
        pose.p_IB = pp.human.p_IB;
        pose.R_IB = pp.human.R_IB;
        pose.s = pp.human.s;
        path.push_back(pose);
      }
    } else if (opt.human_at_handles) {
      rbd::Configuration<Human> q =
          continue_to(low.inputs.q_human, low.inputs.q_object.p_IB, p_box_low, control::Agent::human, {});
      for (int k = 0; k < opt.human_path_nodes; ++k) {
        const double w = static_cast<double>(k) / (opt.human_path_nodes - 1);
        q = human_posture_at<S>(q, handles((1.0 - w) * p_box_low + w * p_box_high, control::Agent::human));
        path.push_back(to_pose(q));
      }
    } else {
      const Scene human_low = Scene::make(scenario, robot_arms, human_arms, opt.human_heights[0]);
      const Scene human_high = Scene::make(scenario, robot_arms, human_arms, opt.human_heights[1]);
      HumanPose high_pose = to_pose(human_low.inputs.q_human);
      high_pose.p_IB.z() = human_high.inputs.q_human.p_IB.z();  // feet stay where they are
      high_pose.s = human_high.inputs.q_human.s;
      path = {to_pose(human_low.inputs.q_human), high_pose};
    }
    const HumanPose& pose_low = path.front();
    const HumanPose& pose_high = path.back();
    std::unique_ptr<HumanMotion> motion;
    if (opt.motion == "lift") {
      motion = std::make_unique<PathMotion>(PathMotion::lift(path));
    } else if (opt.motion == "updown") {
      motion = std::make_unique<PathMotion>(PathMotion::up_and_down(path));
    } else {
      std::vector<std::string> names(Human::joint_names.begin(), Human::joint_names.end());
      motion = std::make_unique<RecordedMotion>(opt.motion, names, pose_low);
    }
    const double duration = opt.duration > 0.0 ? opt.duration : motion->duration();

    // The robot's references: for the built-in motions on the box's path
    // (robot_references.hpp), otherwise its postures at the low and the high box.
    const bool built_in = opt.motion == "lift" || opt.motion == "updown";
    std::vector<Eigen::VectorXd> postures;
    if (!planned.empty()) {
      for (const PlannedPosture& pp : planned) postures.push_back(pp.robot.s);
    } else if (opt.references_on_the_box_path && built_in) {
      RobotReferenceOptions ro;
      ro.postures = opt.reference_postures;
      ro.whole_body = whole_body;
      ro.body = robot_path;
      postures = robot_references_along_the_box<S>(
          q_robot_start,
          [&, along = PathMotion::lift(path)](double w) { return to_configuration(along.on_path(w)); }, ro);
    } else {
      const rbd::Configuration<Robot> q_robot_high =
          whole_body ? continue_to(q_robot_start, p_box_low, p_box_high, control::Agent::robot, robot_path) : high.inputs.q_robot;
      postures = {q_robot_start.s, q_robot_high.s};
    }
    control::ControllerParameters<S> params = config::controller_parameters<S>(scenario, postures);
    if (opt.advancement_gain >= 0.0) params.advancement_gain = opt.advancement_gain;
    const double dt = params.period;

    // The world, starting from the low scene.
    HumanDynamics hd;
    const double h_fd = dt;
    HumanState hs = human_state(*motion, 0.0, h_fd);
    hd.update(hs);
    auto hand_poses = [&] {
      std::vector<Eigen::Isometry3d> X;
      for (int i : hd.hands) X.push_back(rbd::frame_pose<Human>(hd.ws, S::contacts[i].frame));
      return X;
    };
    WorldInitialState init;
    init.p_robot = q_robot_start.p_IB;
    init.R_robot = q_robot_start.R_IB;
    init.s_robot = q_robot_start.s;
    init.p_object = p_box_low;
    init.R_object = R_box_start;
    init.X_I_human_hand = hand_poses();
    WorldOptions wopt;
    wopt.timestep = dt;
    wopt.human_weld_solref[0] = opt.human_weld_timeconst;
    World world(scenario, irs, init, wopt);
    const double root0 = world.robot_root_height();

    auto controller = std::make_unique<control::CollaborativeController<S>>();
    if (controller->configure(params) != control::ControllerStatus::ok)
      throw std::runtime_error(opt.scenario + ": the controller rejected the parameters");

    if (!opt.references_out.empty()) {
      std::string error;
      const std::vector<std::string> names(Robot::joint_names.begin(), Robot::joint_names.end());
      if (!ergolift::write_file_atomically(opt.references_out, rt::format_robot_references(names, postures), error))
        throw std::runtime_error(error);
    }

    // The robot's joints: read from and commanded to the world directly, or through the
    // robot computer's CAN stack (robot_computer_link.hpp) with the scenario's drives section.
    std::unique_ptr<RobotComputerLink<S>> link;
    const std::int64_t period_ns = std::llround(dt * 1e9);
    std::int64_t can_time0_ns = 0;
    if (opt.drives != "none") {
      if (opt.drives != "memory" && opt.drives.rfind("udp:", 0) != 0)
        throw ergolift::InputError("--drives: '" + opt.drives + "' is none, memory or udp:LOCAL:PEER");
      if (opt.drives != "memory" && opt.advancement_gain >= 0.0)
        throw ergolift::InputError("--advancement-gain: ergolift-rt runs with the scenario's gain; "
                                  "change it in the scenario for --drives udp");
      const platform::DrivesConfigResult drives = platform::load_drives_config(opt.scenario);
      if (!drives.ok) throw ergolift::InputError(drives.error);
      RobotComputerLinkOptions lo;
      lo.drives = opt.drives;
      lo.sensors = opt.sensors;
      lo.trace_dir = opt.trace_dir;
      lo.references_joints.assign(Robot::joint_names.begin(), Robot::joint_names.end());
      lo.references = postures;
      lo.timeout_ms = opt.robot_computer_timeout_ms;
      lo.startup_timeout_ms = opt.robot_computer_startup_ms;
      link = std::make_unique<RobotComputerLink<S>>(lo, drives.config, params);
    } else if (!opt.trace_dir.empty()) {
      throw ergolift::InputError("--record-trace: a trace records the robot computer's CAN traffic: use --drives memory");
    }

    auto in = std::make_unique<control::ControllerInputs<S>>();
    auto out = std::make_unique<control::ControllerOutputs<S>>();
    std::mt19937 rng(opt.seed);
    std::normal_distribution<double> gauss(0.0, 1.0);
    const Eigen::Vector3d g_I(0.0, 0.0, -9.81);
    std::vector<Vector6d> w_hands(hd.hands.size(), Vector6d::Zero());
    std::vector<Vector6d> w_alone(hd.hands.size(), Vector6d::Zero());
    for (auto& w : w_alone) w.head<3>() = Object::total_mass * g_I / static_cast<double>(hd.hands.size());

    auto fill_inputs = [&](double t) {
      in->time = t;
      Eigen::Vector3d p;
      Eigen::Matrix3d R;
      Eigen::VectorXd s, nu;
      world.robot_state(p, R, s, nu);
      in->q_robot.p_IB = p;
      in->q_robot.R_IB = R;
      in->q_robot.s = s;
      in->nu_robot = nu;
      world.object_state(p, R, nu);
      in->q_object.p_IB = p;
      in->q_object.R_IB = R;
      in->nu_object = nu;
      in->q_human = hs.q;
      in->nu_human = hs.nu;
      in->human_timestamp = t;
    };

    SimReport rep;
    rep.motion = opt.motion;
    rep.drives = opt.drives;
    rep.advancement_gain = params.advancement_gain;
    {
      auto hands_z = [](const auto& q, auto agent, auto model_tag) {
        using M = decltype(model_tag);
        rbd::Workspace<M> ws;
        rbd::forward_kinematics<M>(q, ws);
        double z = 0.0;
        int n = 0;
        for (const auto& c : S::contacts)
          if (c.agent == agent && c.kind == control::ContactKind::grasp) {
            z += rbd::frame_pose<M>(ws, c.frame).translation().z();
            ++n;
          }
        return z / n;
      };
      rep.robot_hand_height[0] = hands_z(q_robot_start, control::Agent::robot, Robot{});
      rep.robot_hand_height[1] =
          hands_z(on_the_start_feet(q_robot_start, postures.back()), control::Agent::robot, Robot{});
      rep.human_hand_height[0] = hands_z(to_configuration(pose_low), control::Agent::human, Human{});
      rep.human_hand_height[1] = hands_z(to_configuration(pose_high), control::Agent::human, Human{});
    }
    for (const auto n : S::contact_names) rep.contact_names.emplace_back(n);
    const int n_ticks = static_cast<int>(std::lround(duration / dt));
    std::vector<double> tick_ms;
    tick_ms.reserve(n_ticks);
    double sum_e2[3]{}, sum_o2 = 0.0, sum_tau2 = 0.0, sum_tau2_alone = 0.0;
    rep.compression_min = rep.compression_min_robot = rep.planned_compression_min =
        rep.cop_margin_min = std::numeric_limits<double>::infinity();
    rep.psi_min = std::numeric_limits<double>::infinity();
    rep.box_height[0] = std::numeric_limits<double>::infinity();
    rep.box_height[1] = -rep.box_height[0];
    rep.psi_max = -rep.psi_min;
    int failed_run = 0;
    Eigen::VectorXd w_feet;
    double sum_axis2[3]{};
    // Following: reference hand heights of the robot at ψ, and the person's hand heights.
    std::vector<double> z_reference, z_person;
    z_reference.reserve(n_ticks);
    z_person.reserve(n_ticks);
    rbd::Workspace<Robot> ws_reference;
    auto mean_height = [](const auto& positions) {
      double z = 0.0;
      for (const auto& p : positions) z += p.z();
      return z / static_cast<double>(positions.size());
    };
    for (int k = 0; k < n_ticks; ++k) {
      const double t = k * dt;
      // The person at t, and what the box did to their hands in the last step.
      hs = human_state(*motion, t, h_fd);
      const HumanState hs_prev = human_state(*motion, t - h_fd, h_fd);
      const HumanState hs_next = human_state(*motion, t + h_fd, h_fd);
      const rbd::Velocity<Human> nu_dot = (hs_next.nu - hs_prev.nu) / (2 * h_fd);
      hd.update(hs_next);
      const Vector6d L_next = rbd::centroidal_momentum<Human>(hd.ws, hs_next.nu);
      hd.update(hs_prev);
      const Vector6d L_prev = rbd::centroidal_momentum<Human>(hd.ws, hs_prev.nu);
      hd.update(hs);
      const auto X_hands = hand_poses();
      {
        int kh = 0;
        for (int g = 0; g < static_cast<int>(world.grasps().size()); ++g) {
          if (world.grasps()[g].robot) continue;
          const Vector6d w = world.grasp_wrench_on_object(g);
          const Eigen::Vector3d p_hand = X_hands[kh].translation();
          Vector6d on_hand;
          on_hand.head<3>() = -w.head<3>();
          on_hand.tail<3>() = -(w.tail<3>() + (world.handle_position(g) - p_hand).cross(w.head<3>()));
          w_hands[kh++] = on_hand;
        }
      }
      const auto tau_h = hd.solve(nu_dot, w_hands, w_feet);
      Eigen::VectorXd w_feet_alone;
      const auto tau_h_alone = hd.solve(nu_dot, w_alone, w_feet_alone);
      if (opt.keep_hand_orientation) {
        // The person's wrists keep the box's orientation: the grips move with the hand frames'
        // positions and keep their initial orientations.
        std::vector<Eigen::Isometry3d> X_grips = X_hands;
        for (std::size_t i = 0; i < X_grips.size(); ++i) X_grips[i].linear() = init.X_I_human_hand[i].linear();
        world.set_human_hands(X_grips);
      } else {
        world.set_human_hands(X_hands);
      }

      fill_inputs(t);
      for (int i = 0; i < w_feet.size(); ++i)
        in->shoe_wrenches(i) =
            w_feet(i) + gauss(rng) * ((i % 6) < 3 ? opt.shoe_force_noise : opt.shoe_moment_noise);
      in->human_momentum_rate = (L_next - L_prev) / (2 * h_fd);

      // The robot computer's drives are enabled with the world held at its start.
      if (k == 0 && link) link->enable(*in, can_time0_ns, period_ns);
      const std::int64_t now_ns = can_time0_ns + k * period_ns;
      if (k == 0 && !link && controller->activate(*in, 0.0) != control::ControllerStatus::ok)
        throw std::runtime_error("the controller refused to activate on the initial scene");
      const auto c0 = std::chrono::steady_clock::now();
      for (int j = 0; j < Robot::n_joints; ++j) {
        const auto& limit = Robot::joint_limits[j];
        const double excess = std::max({0.0, limit.lower - in->q_robot.s(j), in->q_robot.s(j) - limit.upper});
        if (excess > rep.joint_limit_excess_max) {
          rep.joint_limit_excess_max = excess;
          rep.joint_limit_excess_joint = std::string(Robot::joint_names[j]);
          rep.joint_limit_excess_time = t;
        }
      }
      const control::TickStatus status =
          link ? link->cycle(now_ns, period_ns, *in, *out) : controller->tick(*in, *out);
      tick_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - c0).count());
      if (status == control::TickStatus::invalid_input || status == control::TickStatus::not_active) {
        rep.failed = true;
        rep.failure = "controller tick status " + std::to_string(static_cast<int>(status)) + " at t = " +
                      std::to_string(t) + " s";
        break;
      }
      if (status != control::TickStatus::ok) ++rep.qp_failed_ticks;
      failed_run = status == control::TickStatus::ok ? 0 : failed_run + 1;
      const Eigen::VectorXd tau = out->tau_robot;
      for (int j = 0; j < tau.size(); ++j) {
        const double ratio = std::abs(tau(j)) / world.effort_limits()(j);
        rep.torque_ratio_max = std::max(rep.torque_ratio_max, ratio);
      }
      if (link) {
        Eigen::VectorXd applied(tau.size());
        for (int j = 0; j < tau.size(); ++j) applied(j) = link->applied_torque(static_cast<std::size_t>(j));
        world.set_robot_torques(applied);
      } else {
        world.set_robot_torques(tau);
      }
      world.step();

      // Measures of the state the step started from.
      SimSample smp;
      smp.time = t;
      for (int a = 0; a < 3; ++a) {
        smp.p_object[a] = in->q_object.p_IB(a);
        smp.p_object_des[a] = out->p_object_des(a);
        smp.error[a] = out->object_position_error(a);
        rep.position_error[a].max = std::max(rep.position_error[a].max, std::abs(smp.error[a]));
        sum_e2[a] += smp.error[a] * smp.error[a];
      }
      rep.box_height[0] = std::min(rep.box_height[0], smp.p_object[2]);
      rep.box_height[1] = std::max(rep.box_height[1], smp.p_object[2]);
      smp.orientation_error = std::asin(std::min(1.0, out->object_orientation_error.norm()));
      rep.orientation_error.max = std::max(rep.orientation_error.max, smp.orientation_error);
      sum_o2 += smp.orientation_error * smp.orientation_error;
      for (int a = 0; a < 3; ++a) {
        const double e = out->object_orientation_error(a);
        rep.orientation_axis[a].max = std::max(rep.orientation_axis[a].max, std::abs(e));
        sum_axis2[a] += e * e;
      }
      {
        rbd::forward_kinematics<Robot>(on_the_start_feet(q_robot_start, out->s_des), ws_reference);
        std::vector<Eigen::Vector3d> p_hands;
        for (const auto& c : S::contacts)
          if (c.agent == control::Agent::robot && c.kind == control::ContactKind::grasp)
            p_hands.push_back(rbd::frame_position<Robot>(ws_reference, c.frame));
        z_reference.push_back(mean_height(p_hands));
        std::vector<Eigen::Vector3d> p_person;
        for (const auto& X : X_hands) p_person.push_back(X.translation());
        z_person.push_back(mean_height(p_person));
      }
      smp.psi = out->psi;
      rep.psi_min = std::min(rep.psi_min, smp.psi);
      rep.psi_max = std::max(rep.psi_max, smp.psi);
      smp.compression_min = std::numeric_limits<double>::infinity();
      for (int g = 0; g < static_cast<int>(world.grasps().size()); ++g) {
        const GraspWeld& gw = world.grasps()[g];
        const Eigen::Vector3d n_I = world.handle_rotation(g) * gw.normal_O;
        const double c = world.grasp_wrench_on_object(g).head<3>().dot(n_I);
        // Only the robot squeezes in simulation (the person's welds are kinematic).
        if (gw.robot) smp.compression_min = std::min(smp.compression_min, c);
        // f* is what the box applies to the hand: compression along −n.
        const double planned = -out->wrenches.template segment<3>(6 * gw.contact_index).dot(n_I);
        rep.planned_compression_min = std::min(rep.planned_compression_min, planned);
      }
      // The simulated forces count once the welds have settled (SimOptions::force_settle_time).
      const bool settled = t >= opt.force_settle_time;
      if (settled) rep.compression_min = std::min(rep.compression_min, smp.compression_min);
      rep.compression_min_robot = rep.compression_min;
      const Eigen::Vector3d com = world.robot_com();
      for (int a = 0; a < 3; ++a) {
        smp.robot_com[a] = com(a);
        smp.robot_com_des[a] = out->p_com_des(a);
      }
      smp.human_torque_norm = tau_h.norm();
      smp.human_torque_norm_alone = tau_h_alone.norm();
      sum_tau2 += tau_h.squaredNorm();
      sum_tau2_alone += tau_h_alone.squaredNorm();
      {
        double n_total = 0.0;
        Eigen::Vector2d cop = Eigen::Vector2d::Zero();
        std::vector<Eigen::Vector2d> corners;
        for (const auto& f : world.robot_feet())
          if (f.normal_force > 1.0) {
            n_total += f.normal_force;
            cop += f.normal_force * f.cop.head<2>();
            corners.insert(corners.end(), f.corners.begin(), f.corners.end());
          }
        if (n_total > 0.0) {
          smp.robot_cop[0] = cop.x() / n_total;
          smp.robot_cop[1] = cop.y() / n_total;
        }
        smp.cop_margin = n_total > 0.0 ? measures::hull_margin(corners, cop / n_total)
                                       : -std::numeric_limits<double>::infinity();
        if (settled) rep.cop_margin_min = std::min(rep.cop_margin_min, smp.cop_margin);
      }
      smp.tick_status = static_cast<int>(status);
      smp.tick_ms = tick_ms.back();
      smp.wrenches.assign(out->wrenches.data(), out->wrenches.data() + out->wrenches.size());
      if (log && k % std::max(1, opt.log_every) == 0) log->push_back(smp);
      if (progress && k % 100 == 0) progress(t, duration, smp);
      rep.ticks = k + 1;

      // Failure.
      const double root = world.robot_root_height();
      const Eigen::Vector3d p_obj(smp.p_object[0], smp.p_object[1], smp.p_object[2]);
      if (root < opt.fall_height_ratio * root0) {
        rep.failed = true;
        rep.failure = "the robot fell: root height " + std::to_string(root) + " m at t = " + std::to_string(t) + " s";
      } else if (p_obj.z() < out->p_object_des.z() - opt.box_drop) {
        rep.failed = true;
        rep.failure = "the box dropped: " + std::to_string(out->p_object_des.z() - p_obj.z()) +
                      " m below its desired height at t = " + std::to_string(t) + " s";
      } else if (failed_run > opt.qp_failure_ticks) {
        rep.failed = true;
        rep.failure = "the QP failed for " + std::to_string(failed_run) + " consecutive ticks at t = " +
                      std::to_string(t) + " s";
      }
      if (rep.failed) break;
    }
    if (link) link->finish(can_time0_ns + rep.ticks * period_ns);
    const double n = std::max(1, rep.ticks);
    for (int a = 0; a < 3; ++a) rep.position_error[a].rms = std::sqrt(sum_e2[a] / n);
    rep.orientation_error.rms = std::sqrt(sum_o2 / n);
    for (int a = 0; a < 3; ++a) rep.orientation_axis[a].rms = std::sqrt(sum_axis2[a] / n);
    measure_following(z_reference, z_person, dt, rep);
    rep.human_torque_rms = std::sqrt(sum_tau2 / n);
    rep.human_torque_rms_alone = std::sqrt(sum_tau2_alone / n);
    rep.human_torque_reduction =
        rep.human_torque_rms_alone > 0.0 ? 100.0 * (1.0 - rep.human_torque_rms / rep.human_torque_rms_alone) : 0.0;
    rep.torque_limit_exceeded = rep.torque_ratio_max > 1.0;
    rep.duration = rep.ticks * dt;
    rep.tick_ms_p50 = measures::percentile(tick_ms, 0.5);
    rep.tick_ms_p99 = measures::percentile(tick_ms, 0.99);
    rep.tick_ms_max = tick_ms.empty() ? 0.0 : *std::max_element(tick_ms.begin(), tick_ms.end());
    rep.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return rep;
  }

};

}  // namespace ergolift::sim
