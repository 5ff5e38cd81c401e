#pragma once
// The collaborative controller's tests, instantiated for the paper's models and for the
// reference models (one translation unit each, so that they compile in parallel): the
// wrenches it commands balance every agent (coupled Newton–Euler), lie in their cones,
// squeeze the box by at least the grasp compression, share its weight, minimise the
// torque cost over feasible alternatives, and give the box the commanded acceleration.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <random>
#include <string>

#include "ergolift/config/standing_scene.hpp"

namespace ergolift::test {

template <class Setup>
class ControllerTest : public ::testing::Test {
 protected:
  using S = typename Setup::S;
  using Sizes = control::CoupledSizes<S>;
  using Controller = control::CollaborativeController<S>;
  static constexpr int nf = Sizes::n_wrench;

  void SetUp() override {
    scenario_ = scenario::load_scenario(Setup::scenario());
    scene_ = config::StandingScene<S>::make(scenario_, Setup::robot_arms(), Setup::human_arms(), 0.55);
    controller_ = std::make_unique<Controller>();
    ASSERT_EQ(controller_->configure(scene_.parameters), control::ControllerStatus::ok);
    ASSERT_EQ(controller_->activate(scene_.inputs), control::ControllerStatus::ok);
  }

  // The scenario with parameters.<key> set to `value` is refused by the parameter reader with
  // one line naming the file, the key and `message`.
  void expect_parameter_refused(const std::string& key, double value, const std::string& message) {
    scenario::Scenario s = scenario_;
    s.parameters[key] = {value};
    try {
      (void)config::controller_parameters<S>(s, {scene_.inputs.q_robot.s});
      ADD_FAILURE() << key << ": accepted " << value;
    } catch (const ergolift::InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(s.path + ": parameters." + key + ": " + message + " ("), std::string::npos)
          << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }

  // Σ over an agent's contacts of cX^p f_i, plus m g, about the point c.
  Eigen::Matrix<double, 6, 1> net_wrench(const Eigen::Matrix<double, nf, 1>& f, control::Agent a,
                                         const Eigen::Vector3d& c, double mass) const {
    Eigen::Matrix<double, 6, 1> w = Eigen::Matrix<double, 6, 1>::Zero();
    for (int i = 0; i < Sizes::n_contacts; ++i) {
      const auto& ct = S::contacts[i];
      const Eigen::Vector3d f_i = f.template segment<3>(6 * i);
      const Eigen::Vector3d t_i = f.template segment<3>(6 * i + 3);
      if (a == control::Agent::object) {
        if (ct.kind != control::ContactKind::grasp) continue;
        const Eigen::Vector3d p = controller_->object_dynamics().X_IH[i].translation();
        w.template head<3>() -= f_i;
        w.template tail<3>() -= t_i + (p - c).cross(f_i);
      } else if (ct.agent == a) {
        const Eigen::Vector3d p = position(i);
        w.template head<3>() += f_i;
        w.template tail<3>() += t_i + (p - c).cross(f_i);
      }
    }
    w.template head<3>() += mass * Eigen::Vector3d(0, 0, -9.81);
    return w;
  }

  Eigen::Vector3d position(int i) const {
    int k = 0;
    for (int j = 0; j < i; ++j) k += S::contacts[j].agent == S::contacts[i].agent;
    return S::contacts[i].agent == control::Agent::robot
               ? controller_->robot_dynamics().X_IC[k].translation()
               : controller_->human_dynamics().X_IC[k].translation();
  }

  double cost(const Eigen::Matrix<double, nf, 1>& f) const {
    return controller_->problem().objective(f);
  }

  scenario::Scenario scenario_;
  config::StandingScene<S> scene_;
  std::unique_ptr<Controller> controller_;
  typename Controller::Outputs out_;
};

TYPED_TEST_SUITE_P(ControllerTest);

TYPED_TEST_P(ControllerTest, HoldingStillBalancesEveryAgentInsideTheCones) {
  using S = typename TypeParam::S;
  using Sizes = control::CoupledSizes<S>;
  ASSERT_EQ(this->controller_->tick(this->scene_.inputs, this->out_), control::TickStatus::ok)
      << "QP status " << static_cast<int>(this->out_.qp_status);
  const auto& f = this->out_.wrenches;
  const auto& kkt = this->controller_->result().kkt;
  EXPECT_LE(kkt.primal_feasibility, 1e-7);

  // Coupled Newton–Euler: at rest each agent's contact wrenches cancel its weight.
  const auto& robot = this->controller_->robot_dynamics();
  const auto& human = this->controller_->human_dynamics();
  const Eigen::Vector3d p_GR = rbd::center_of_mass<typename S::Robot>(robot.ws);
  const Eigen::Vector3d p_GH = rbd::center_of_mass<typename S::Human>(human.ws);
  const Eigen::Vector3d p_GO = this->controller_->object_dynamics().p_IG;
  const double mR = S::Robot::total_mass, mH = S::Human::total_mass, mO = S::Object::total_mass;
  EXPECT_LT(this->net_wrench(f, control::Agent::robot, p_GR, mR).norm(), 1e-6);
  EXPECT_LT(this->net_wrench(f, control::Agent::human, p_GH, mH).norm(), 1e-6);
  EXPECT_LT(this->net_wrench(f, control::Agent::object, p_GO, mO).norm(), 1e-6);

  // Every contact wrench inside its cone; the grasps squeeze the box.
  const auto& P = this->controller_->problem();
  const Eigen::VectorXd slack = P.u - P.A * f;
  EXPECT_GE(slack.minCoeff(), -1e-6);
  double robot_lift = 0.0, human_lift = 0.0;
  for (int i = 0; i < Sizes::n_contacts; ++i) {
    const auto& c = S::contacts[i];
    if (c.kind != control::ContactKind::grasp) continue;
    const Eigen::Vector3d n = this->controller_->object_dynamics().X_IH[i].linear() *
                              -(this->scene_.parameters.R_handle_cone[i].col(2));
    const Eigen::Vector3d on_object = -f.template segment<3>(6 * i);
    EXPECT_GE(on_object.dot(n), this->scene_.parameters.cones[i].min_normal_force - 1e-6)
        << S::contact_names[i];
    (c.agent == control::Agent::robot ? robot_lift : human_lift) += on_object.z();
  }
  // The weight is shared, and the shares add up to it.
  EXPECT_GT(robot_lift, 0.05 * mO * 9.81);
  EXPECT_GT(human_lift, 0.05 * mO * 9.81);
  EXPECT_NEAR(robot_lift + human_lift, mO * 9.81, 1e-6);
}

// The torques realise the wrenches: with τ* and f* every contact gets the acceleration its
// constraint demands, J ν̇ + J̇ν = 0 at the feet and the handle's acceleration at the grasps
// (only its translation for a point hold, whose moment is zero). An agent with more
// constraint rows than joints (the robot with rigid grasps) could not meet this.
TYPED_TEST_P(ControllerTest, TheTorquesGiveEveryContactItsConstrainedAcceleration) {
  using S = typename TypeParam::S;
  using Sizes = control::CoupledSizes<S>;
  ASSERT_EQ(this->controller_->tick(this->scene_.inputs, this->out_), control::TickStatus::ok);
  const auto& f = this->out_.wrenches;
  const auto& P = this->scene_.parameters;
  const auto& obj = this->controller_->object_dynamics();
  Eigen::Matrix<double, 6, 1> gen_o = -obj.h;
  for (int i = 0; i < Sizes::n_contacts; ++i)
    if (S::contacts[i].kind == control::ContactKind::grasp)
      gen_o -= obj.J_handle[i].transpose() * f.template segment<6>(6 * i);
  const Eigen::Matrix<double, 6, 1> nu_dot_o = obj.M.ldlt().solve(gen_o);
  auto check = [&](const auto& dyn, const auto& contacts, const auto& tau) {
    using Dyn = std::decay_t<decltype(dyn)>;
    Eigen::Matrix<double, Dyn::nv, 1> gen = -dyn.h;
    gen.template tail<Dyn::nj>() += tau;
    for (std::size_t k = 0; k < contacts.size(); ++k)
      gen += dyn.J.template middleRows<6>(6 * k).transpose() * f.template segment<6>(6 * contacts[k]);
    const Eigen::Matrix<double, Dyn::nv, 1> nu_dot = dyn.M.ldlt().solve(gen);
    for (std::size_t k = 0; k < contacts.size(); ++k) {
      const int i = contacts[k];
      Eigen::Matrix<double, 6, 1> a = dyn.J.template middleRows<6>(6 * k) * nu_dot +
                                      dyn.Jdot_nu.template segment<6>(6 * k);
      if (S::contacts[i].kind == control::ContactKind::grasp)
        a -= obj.J_handle[i] * nu_dot_o + obj.Jdot_nu_handle[i];
      if (P.point_grasp[i]) {
        EXPECT_LT(f.template segment<3>(6 * i + 3).norm(), 1e-9) << S::contact_names[i];
        a.template tail<3>().setZero();
      }
      EXPECT_LT(a.norm(), 1e-6) << S::contact_names[i] << ": " << a.transpose();
    }
  };
  check(this->controller_->robot_dynamics(), Sizes::robot_contacts, this->out_.tau_robot);
  check(this->controller_->human_dynamics(), Sizes::human_contacts, this->out_.tau_human);
}

// The robot's postural task is dynamically consistent: with a posture off its reference,
// the joint accelerations that the torque map τ(f) = T f + t gives, projected M̄-orthogonally
// onto the accelerations that null-space torques make (M̄⁻¹ ker Λ), are the projection of
// the task's s̈_0 = −K_p (s − s_des) − K_d (ṡ − ṡ_des), whatever the wrenches f. Every
// quantity is recomputed here with dense decompositions of the controller's M, J, h.
TYPED_TEST_P(ControllerTest, TheRobotsNullSpaceRealisesThePosturalTaskWhateverTheWrenches) {
  using S = typename TypeParam::S;
  using Sizes = control::CoupledSizes<S>;
  using Robot = typename S::Robot;
  constexpr int nj = Robot::n_joints, nf = Sizes::n_wrench;
  auto in = this->scene_.inputs;
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  for (int j = 0; j < nj; ++j) in.q_robot.s(j) += 0.02 * normal(rng);
  ASSERT_EQ(this->controller_->tick(in, this->out_), control::TickStatus::ok);
  ASSERT_LT(std::abs(this->out_.psi_dot), 1e-9);  // so ṡ_des = 0
  const auto& dyn = this->controller_->robot_dynamics();
  const auto& map = this->controller_->robot_torque_map();
  const auto& P = this->scene_.parameters;
  const Eigen::MatrixXd M = dyn.M, Minv = M.inverse();
  const Eigen::MatrixXd M_bar_inv = Minv.bottomRightCorner(nj, nj);
  const Eigen::MatrixXd M_bar = M_bar_inv.inverse();
  // Λ = J M⁻¹ B without the rotational rows of point holds, and its null space.
  Eigen::MatrixXd J = dyn.J;
  for (std::size_t k = 0; k < Sizes::robot_contacts.size(); ++k)
    if (P.point_grasp[Sizes::robot_contacts[k]]) J.middleRows(6 * k + 3, 3).setZero();
  const Eigen::MatrixXd Lambda = J * Minv.rightCols(nj);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(Lambda, Eigen::ComputeFullV);
  int rank = 0;
  for (int i = 0; i < svd.singularValues().size(); ++i)
    rank += svd.singularValues()(i) > 1e-8 * svd.singularValues()(0);
  ASSERT_LT(rank, nj);
  const Eigen::MatrixXd A = M_bar_inv * svd.matrixV().rightCols(nj - rank);
  const Eigen::MatrixXd project = (A.transpose() * M_bar * A).ldlt().solve(A.transpose() * M_bar);
  auto null_space_part = [&](const Eigen::Matrix<double, nf, 1>& f) {
    Eigen::VectorXd gen = -dyn.h;
    gen.tail(nj) += map.T * f + map.t;
    for (std::size_t k = 0; k < Sizes::robot_contacts.size(); ++k)
      gen += dyn.J.middleRows(6 * k, 6).transpose() * f.template segment<6>(6 * Sizes::robot_contacts[k]);
    const Eigen::VectorXd s_ddot = (Minv * gen).tail(nj);
    return Eigen::VectorXd(project * s_ddot);
  };
  const Eigen::VectorXd s_ddot_0 = -P.postural_kp * (in.q_robot.s - this->out_.s_des) -
                                   P.postural_kd * in.nu_robot.tail(nj);
  const Eigen::VectorXd expected = project * s_ddot_0;
  ASSERT_GT(expected.norm(), 1e-3);
  const double scale = expected.norm();
  EXPECT_LT((null_space_part(this->out_.wrenches) - expected).norm(), 1e-6 * scale);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::Matrix<double, nf, 1> f;
    for (int i = 0; i < nf; ++i) f(i) = 50.0 * normal(rng);
    EXPECT_LT((null_space_part(f) - expected).norm(), 1e-6 * scale) << "trial " << trial;
  }
}

TYPED_TEST_P(ControllerTest, TorqueMinimisationBeatsFeasibleAlternatives) {
  using Sizes = control::CoupledSizes<typename TypeParam::S>;
  constexpr int nf = Sizes::n_wrench;
  ASSERT_EQ(this->controller_->tick(this->scene_.inputs, this->out_), control::TickStatus::ok);
  const Eigen::Matrix<double, nf, 1> f_star = this->out_.wrenches;
  // Other points of the feasible set: the same constraints, random costs. Every such point
  // and every point between it and f* (the set is convex) satisfies the force tasks and the
  // cones, and none may cost less than f*.
  using Solver = typename TestFixture::Controller::Solver;
  auto other = this->controller_->problem();
  auto solver = std::make_unique<Solver>();
  auto result = std::make_unique<typename Solver::ResultType>();
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  const double c_star = this->cost(f_star);
  int tried = 0;
  for (int trial = 0; trial < 40; ++trial) {
    other.H.setIdentity();
    for (int j = 0; j < nf; ++j) other.g(j) = 100.0 * normal(rng);
    if (solver->solve(other, *result) != ergolift::qp::QpStatus::optimal) continue;
    const Eigen::Matrix<double, nf, 1> f_alt = result->x;
    for (double alpha : {0.01, 0.1, 0.5, 1.0}) {
      const Eigen::Matrix<double, nf, 1> f = f_star + alpha * (f_alt - f_star);
      EXPECT_GE(this->cost(f), c_star - 1e-9 * std::abs(c_star)) << "alpha " << alpha;
    }
    ++tried;
  }
  EXPECT_GE(tried, 30);
  // And the torques it reports are the ones of the wrenches: τ = T f + t.
  const auto& T = this->controller_->robot_torque_map();
  EXPECT_LT((T.T * f_star + T.t - this->out_.tau_robot).norm(), 1e-9);
}

TYPED_TEST_P(ControllerTest, DisplacedBoxGetsTheCommandedAcceleration) {
  using S = typename TypeParam::S;
  auto in = this->scene_.inputs;
  in.q_object.p_IB.z() -= 0.02;   // 2 cm below where the person's hands carry it
  in.nu_object(0) = 0.05;          // and drifting along x
  ASSERT_EQ(this->controller_->tick(in, this->out_), control::TickStatus::ok);
  const auto& obj = this->controller_->object_dynamics();
  // The box's acceleration under the commanded grasp wrenches.
  Eigen::Matrix<double, 6, 1> generalized = -obj.h;
  for (int i = 0; i < S::n_contacts; ++i)
    if (S::contacts[i].kind == control::ContactKind::grasp)
      generalized -= obj.J_handle[i].transpose() * this->out_.wrenches.template segment<6>(6 * i);
  const Eigen::Matrix<double, 6, 1> nu_dot = obj.M_llt.solve(generalized);
  const auto& p = this->scene_.parameters;
  const Eigen::Vector3d e = this->out_.object_position_error;
  EXPECT_NEAR(e.z(), -0.02, 1e-9);
  const Eigen::Vector3d expected = -p.object_kp.template head<3>().cwiseProduct(e) -
                                   p.object_kd.template head<3>().cwiseProduct(in.nu_object.template head<3>());
  EXPECT_LT((nu_dot.template head<3>() - expected).norm(), 1e-6) << nu_dot.transpose();
  EXPECT_LT(nu_dot.template tail<3>().norm(), 1e-6);
}

TYPED_TEST_P(ControllerTest, RejectsNonFiniteInputAndBadParameters) {
  auto in = this->scene_.inputs;
  in.q_robot.s(0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(this->controller_->tick(in, this->out_), control::TickStatus::invalid_input);
  EXPECT_EQ(this->controller_->tick(this->scene_.inputs, this->out_), control::TickStatus::ok);
  auto bad = this->scene_.parameters;
  bad.cones[0].friction = -1.0;
  typename TestFixture::Controller other;
  EXPECT_EQ(other.configure(bad), control::ControllerStatus::bad_parameters);
  typename TestFixture::Controller::Outputs out;
  EXPECT_EQ(other.tick(in, out), control::TickStatus::not_active);
}

// A regularisation that would leave the QP's Hessian singular is refused with one line.
TYPED_TEST_P(ControllerTest, RefusesANonPositiveWrenchRegularization) {
  for (const double v : {0.0, -1e-6})
    this->expect_parameter_refused("wrench_regularization", v, "must be positive");
}

// A negative or non-finite posture gain in the angular momentum reference is refused with one
// line, by the reader and by the controller.
TYPED_TEST_P(ControllerTest, RefusesABadPostureMomentumGain) {
  for (const double v : {-1.0, std::numeric_limits<double>::quiet_NaN()}) {
    this->expect_parameter_refused("robot_posture_momentum_gain", v, "must be non-negative");
    auto bad = this->scene_.parameters;
    bad.robot_posture_momentum_gain = v;
    typename TestFixture::Controller other;
    EXPECT_EQ(other.configure(bad), control::ControllerStatus::bad_parameters);
  }
}

TYPED_TEST_P(ControllerTest, PsiFollowsThePersonsHandsUpAndDown) {
  using S = typename TypeParam::S;
  // Two postures: the current one and one with the hands 25 cm higher.
  auto params = this->scene_.parameters;
  const auto raised = config::StandingScene<S>::template reach<typename S::Robot>(
      TypeParam::robot_arms(), control::Agent::robot, 0.25, 0.80);
  params.n_postures = 2;
  params.postures[1] = raised.s;
  typename TestFixture::Controller controller;
  ASSERT_EQ(controller.configure(params), control::ControllerStatus::ok);
  ASSERT_EQ(controller.activate(this->scene_.inputs, 0.5), control::ControllerStatus::ok);
  auto in = this->scene_.inputs;
  typename TestFixture::Controller::Outputs out;
  double psi = 0.5;
  // The person rises by 5 cm (hands up), then sinks 10 cm (hands down).
  for (int k = 0; k < 300; ++k) {
    const double dz = k < 100 ? 5e-4 * k : 0.05 - 1e-3 * (k - 100);
    in.q_human.p_IB.z() = this->scene_.inputs.q_human.p_IB.z() + dz;
    controller.tick(in, out);
    EXPECT_GE(out.psi, 0.0);
    EXPECT_LE(out.psi, 1.0);
    if (k == 99) {
      EXPECT_GT(out.psi, psi);  // went up with the hands
      psi = out.psi;
    }
  }
  EXPECT_LT(out.psi, psi);  // and down with them
  EXPECT_LT(out.psi, 0.5);
  // The joint reference is on the segment between the postures.
  const auto expected = params.postures[0] + out.psi * (params.postures[1] - params.postures[0]);
  EXPECT_LT((out.s_des - expected).norm(), 1e-12);
}

// An infeasible QP is reported: without the simpler problem, the previous torques are held
// for the configured number of ticks, then the torques are zero. Here the robot's base is
// said to slide sideways at 100 m/s: stopping it needs more friction than the feet can give.
TYPED_TEST_P(ControllerTest, FailedQpHoldsTheLastTorquesForBoundedTicks) {
  auto params = this->scene_.parameters;
  params.qp_failure_hold_ticks = 3;
  params.relaxed_task_weight = 0.0;
  typename TestFixture::Controller controller;
  ASSERT_EQ(controller.configure(params), control::ControllerStatus::ok);
  ASSERT_EQ(controller.activate(this->scene_.inputs), control::ControllerStatus::ok);
  typename TestFixture::Controller::Outputs out;
  ASSERT_EQ(controller.tick(this->scene_.inputs, out), control::TickStatus::ok);
  const auto tau_ok = out.tau_robot;
  ASSERT_GT(tau_ok.norm(), 0.0);
  auto in = this->scene_.inputs;
  in.nu_robot(1) = 100.0;
  for (int k = 1; k <= 5; ++k) {
    const auto status = controller.tick(in, out);
    EXPECT_NE(out.qp_status, qp::QpStatus::optimal);
    EXPECT_EQ(out.failed_ticks, k);
    if (k <= 3) {
      EXPECT_EQ(status, control::TickStatus::qp_failed_holding);
      EXPECT_EQ(out.tau_robot, tau_ok);
    } else {
      EXPECT_EQ(status, control::TickStatus::qp_failed);
      EXPECT_EQ(out.tau_robot.norm(), 0.0);
    }
  }
  // And it recovers as soon as the QP is solvable again.
  EXPECT_EQ(controller.tick(this->scene_.inputs, out), control::TickStatus::ok);
  EXPECT_EQ(out.failed_ticks, 0);
}

// With the simpler problem (the default), the same infeasible tick still has torques: the
// wrenches inside every cone, and the best of the relaxed objective (the cost plus the
// weighted task residual) among the wrenches the cones allow: no worse than the last
// feasible tick's wrenches, which are inside the same cones (they depend on the poses only).
TYPED_TEST_P(ControllerTest, FailedQpFallsBackToTheTasksAsCostsInsideTheCones) {
  const auto& params = this->scene_.parameters;
  ASSERT_GT(params.relaxed_task_weight, 0.0);
  typename TestFixture::Controller controller;
  ASSERT_EQ(controller.configure(params), control::ControllerStatus::ok);
  ASSERT_EQ(controller.activate(this->scene_.inputs), control::ControllerStatus::ok);
  typename TestFixture::Controller::Outputs out;
  ASSERT_EQ(controller.tick(this->scene_.inputs, out), control::TickStatus::ok);
  const auto f_ok = out.wrenches;
  auto in = this->scene_.inputs;
  in.nu_robot(1) = 100.0;
  ASSERT_EQ(controller.tick(in, out), control::TickStatus::qp_relaxed);
  EXPECT_NE(out.qp_status, qp::QpStatus::optimal);
  EXPECT_EQ(out.failed_ticks, 0);
  EXPECT_TRUE(out.tau_robot.allFinite());
  const auto& p = controller.problem();
  const auto f = out.wrenches;
  const Eigen::VectorXd Af = p.A * f;
  for (int r = 0; r < Af.size(); ++r) {
    EXPECT_LE(Af(r), p.u(r) + 1e-6) << "cone row " << r;
    EXPECT_GE(Af(r), p.l(r) - 1e-6) << "cone row " << r;
  }
  for (int j = 0; j < f.size(); ++j) {
    EXPECT_LE(f(j), p.ux(j) + 1e-6);
    EXPECT_GE(f(j), p.lx(j) - 1e-6);
  }
  auto relaxed_objective = [&](const Eigen::VectorXd& x) {
    return p.objective(x) + 0.5 * params.relaxed_task_weight * (p.A_eq * x - p.b_eq).squaredNorm();
  };
  EXPECT_LE(relaxed_objective(f), relaxed_objective(f_ok) * (1.0 + 1e-9));
  // The robot's torques realise the relaxed wrenches: τ = T f + t.
  const auto& T = controller.robot_torque_map();
  EXPECT_LT((out.tau_robot - (T.T * f + T.t)).norm(), 1e-9 * (1.0 + out.tau_robot.norm()));
  EXPECT_EQ(controller.tick(this->scene_.inputs, out), control::TickStatus::ok);
}

// The bench's scene finds the arm joints on the kinematic tree; they are the ones the tests name.
TYPED_TEST_P(ControllerTest, FindsTheArmJointsOnTheTree) {
  using S = typename TypeParam::S;
  const auto robot = config::find_arm_joints<S, typename S::Robot>(control::Agent::robot);
  const auto human = config::find_arm_joints<S, typename S::Human>(control::Agent::human);
  for (int side = 0; side < 2; ++side) {
    EXPECT_EQ(robot.shoulder[side], TypeParam::robot_arms().shoulder[side]);
    EXPECT_EQ(robot.elbow[side], TypeParam::robot_arms().elbow[side]);
    EXPECT_EQ(human.shoulder[side], TypeParam::human_arms().shoulder[side]);
    EXPECT_EQ(human.elbow[side], TypeParam::human_arms().elbow[side]);
  }
}

REGISTER_TYPED_TEST_SUITE_P(ControllerTest, FindsTheArmJointsOnTheTree,
                            FailedQpHoldsTheLastTorquesForBoundedTicks,
                            FailedQpFallsBackToTheTasksAsCostsInsideTheCones,
                            HoldingStillBalancesEveryAgentInsideTheCones,
                            TorqueMinimisationBeatsFeasibleAlternatives,
                            TheTorquesGiveEveryContactItsConstrainedAcceleration,
                            TheRobotsNullSpaceRealisesThePosturalTaskWhateverTheWrenches,
                            RefusesABadPostureMomentumGain,
                            DisplacedBoxGetsTheCommandedAcceleration,
                            RejectsNonFiniteInputAndBadParameters,
                            RefusesANonPositiveWrenchRegularization,
                            PsiFollowsThePersonsHandsUpAndDown);

}  // namespace ergolift::test
