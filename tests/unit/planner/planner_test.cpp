// Tests of the posture planner: exact gradients, constraints of every posture checked here
// with the kernels (independently of the planner's and NLopt's verdicts), that the result
// really lowers the person's torques, infeasible heights, and the `plan` command.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "ergolift/control/contact_cone.hpp"
#include "ergolift/gen/paper/scenario.hpp"
#include "ergolift/gen/plan_reference/scenario.hpp"
#include "ergolift/planner/run_plan.hpp"
#include "ergolift/planner/sweep.hpp"

namespace {

using namespace ergolift;
using planner::PlannerSettings;
using planner::Posture;
using planner::PosturePlanner;
using Paper = gen::paper::Scenario;
using Reference = gen::plan_reference::Scenario;

const std::string kPaper = std::string(ERGOLIFT_SOURCE_DIR) + "/models/scenarios/paper.yaml";

scenario::Scenario paper_scenario() { return scenario::load_scenario(kPaper); }

// Worst violation of a posture's constraints, recomputed from the posture alone with the
// kernels: feet flat at the layout's floor poses, hands at the handles, joint limits, static
// equilibrium of both agents and the box, every wrench inside its cone, efforts.
template <class S>
double independent_residual(PosturePlanner<S>& planner, const scenario::Scenario& sc,
                            const Posture& p, std::string* what = nullptr) {
  double worst = 0.0;
  auto consider = [&](double v, const std::string& name) {
    if (v > worst) {
      worst = v;
      if (what) *what = name;
    }
  };
  const Eigen::Vector3d g = sc.gravity;
  rbd::Configuration<typename S::Object> qo;
  qo.p_IB = p.X_box.translation();
  qo.R_IB = p.X_box.linear();
  rbd::Workspace<typename S::Object> wso;
  rbd::forward_kinematics<typename S::Object>(qo, wso);
  consider(std::abs(p.X_box.translation().z() - p.result.height), "box height");
  consider((p.X_box.linear() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), "box orientation");

  auto agent = [&]<class M>(M*, control::Agent who, const Eigen::Isometry3d& X_IB,
                            const std::vector<double>& s, const std::vector<double>& tau) {
    rbd::Configuration<M> q;
    q.p_IB = X_IB.translation();
    q.R_IB = X_IB.linear();
    for (int j = 0; j < M::n_joints; ++j) {
      q.s(j) = s[j];
      consider(std::max({0.0, M::joint_limits[j].lower - s[j], s[j] - M::joint_limits[j].upper}),
               "joint limit");
      consider(std::abs(tau[j]) - M::joint_limits[j].effort, "effort");
    }
    consider((q.R_IB.transpose() * q.R_IB - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(),
             "base orientation not a rotation");
    rbd::Workspace<M> ws;
    rbd::forward_kinematics<M>(q, ws);
    rbd::Velocity<M> Q;
    rbd::gravity_torques<M>(ws, Q);
    for (int i = 0; i < S::n_contacts; ++i) {
      const auto& t = S::contacts[i];
      if (t.agent != who) continue;
      const Eigen::Isometry3d X = rbd::frame_pose<M>(ws, t.frame);
      rbd::FrameJacobian<M> J;
      rbd::frame_jacobian<M>(ws, t.frame, J);
      const Eigen::Matrix<double, 6, 1> w = p.wrench[i];
      Q -= J.transpose() * w;
      Eigen::Matrix3d R_IC;
      if (t.kind == control::ContactKind::foot) {
        const Eigen::Isometry3d target = planner.foot_target(i);
        consider((X.translation() - target.translation()).cwiseAbs().maxCoeff(), "foot position");
        consider(std::abs(X.translation().z()), "foot on the floor");
        const Eigen::AngleAxisd err(X.linear() * target.linear().transpose());
        consider(std::abs(err.angle()), "foot orientation");
        consider(std::abs(X.linear().col(2).dot(Eigen::Vector3d::UnitZ()) - 1.0), "foot flat");
        R_IC = X.linear();
      } else {
        const Eigen::Isometry3d H = rbd::frame_pose<typename S::Object>(wso, t.object_frame);
        consider((X.translation() - H.translation()).cwiseAbs().maxCoeff(), "hand at the handle");
        R_IC = H.linear() * control::R_handle_cone(sc.contacts[i]);
      }
      const auto& c = sc.contacts[i];
      control::ConeMatrix C;
      control::ConeVector d;
      control::contact_cone(control::cone_parameters(c), C, d);
      Eigen::Matrix<double, 6, 1> w_C;
      w_C << R_IC.transpose() * w.head<3>(), R_IC.transpose() * w.tail<3>();
      consider((C * w_C - d).maxCoeff(), "contact wrench cone");
    }
    consider(Q.template head<6>().cwiseAbs().maxCoeff(), "agent equilibrium");
    for (int j = 0; j < M::n_joints; ++j) consider(std::abs(Q(6 + j) - tau[j]), "torque");
  };
  agent(static_cast<typename S::Robot*>(nullptr), control::Agent::robot, p.X_IB_robot, p.s_robot,
        p.tau_robot);
  agent(static_cast<typename S::Human*>(nullptr), control::Agent::human, p.X_IB_human, p.s_human,
        p.tau_human);
  // The box: gravity and the hands' reactions balance.
  const Eigen::Vector3d c_box = rbd::center_of_mass<typename S::Object>(wso);
  Eigen::Vector3d F = S::Object::total_mass * g, M = Eigen::Vector3d::Zero();
  for (int i = 0; i < S::n_contacts; ++i) {
    if (S::contacts[i].kind != control::ContactKind::grasp) continue;
    const Eigen::Vector3d r =
        rbd::frame_pose<typename S::Object>(wso, S::contacts[i].object_frame).translation() - c_box;
    F -= p.wrench[i].head<3>();
    M -= r.cross(p.wrench[i].head<3>()) + p.wrench[i].tail<3>();
  }
  consider(F.cwiseAbs().maxCoeff(), "box force balance");
  consider(M.cwiseAbs().maxCoeff(), "box moment balance");
  return worst;
}

// The analytic gradients against central differences at a random point.
template <class S>
void expect_exact_gradients(PosturePlanner<S>& planner, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  planner.set_height(0.5);
  Eigen::VectorXd x = planner.nominal_start();
  for (int k = 0; k < x.size(); ++k) x(k) += u(rng);
  planner.evaluate_at(x);
  const Eigen::VectorXd grad = planner.cost_gradient();
  const Eigen::MatrixXd Jeq = planner.equality_jacobian();
  const double h = 1e-6;
  double worst_cost = 0.0, worst_eq = 0.0;
  for (int k = 0; k < x.size(); ++k) {
    Eigen::VectorXd xp = x, xm = x;
    xp(k) += h;
    xm(k) -= h;
    const double fp = planner.cost(xp);
    const Eigen::VectorXd cp = planner.equality_values();
    const double fm = planner.cost(xm);
    const Eigen::VectorXd cm = planner.equality_values();
    worst_cost = std::max(worst_cost, std::abs((fp - fm) / (2 * h) - grad(k)) / (1.0 + std::abs(grad(k))));
    worst_eq = std::max(worst_eq, ((cp - cm) / (2 * h) - Jeq.col(k)).cwiseAbs().maxCoeff() /
                                      (1.0 + Jeq.col(k).cwiseAbs().maxCoeff()));
  }
  EXPECT_LT(worst_cost, 1e-6);
  EXPECT_LT(worst_eq, 1e-6);
}

TEST(PlannerGradients, PaperCostAndEqualitiesMatchCentralDifferences) {
  PosturePlanner<Paper> planner(paper_scenario(), PlannerSettings{});
  expect_exact_gradients(planner, 1);
}

// The reduced problem's cost is the optimal value of the static wrench QP at each posture;
// its gradient comes from the QP's multipliers (envelope theorem). Checked against central
// differences of that optimal value at a planned posture, where the agents are in equilibrium
// and the QP's active cone and effort rows do not change within the difference step.
template <class S>
void expect_exact_reduced_gradient(PosturePlanner<S>& planner, const Posture& p) {
  planner.set_height(p.result.height);
  const Eigen::VectorXd& x = p.result.x;
  const double f = planner.reduced_cost(x);
  ASSERT_TRUE(std::isfinite(f));
  // The planner's cost at its own wrenches, up to the QP's Tikhonov term (1e-6 here).
  EXPECT_NEAR(f, planner.cost(x), 1e-5 * f);
  const Eigen::VectorXd grad = planner.reduced_gradient();
  const double h = 1e-6;
  double worst = 0.0;
  for (int k = 0; k < grad.size(); ++k) {
    Eigen::VectorXd xp = x, xm = x;
    xp(k) += h;
    xm(k) -= h;
    const double fd = (planner.reduced_cost(xp) - planner.reduced_cost(xm)) / (2 * h);
    worst = std::max(worst, std::abs(fd - grad(k)) / (1.0 + std::abs(grad(k))));
  }
  std::printf("height %.2f m: reduced gradient |%.3g| against central differences: %.2g\n",
              p.result.height, grad.cwiseAbs().maxCoeff(), worst);
  EXPECT_LT(worst, 1e-5);

  // The anchored problem SLSQP runs on: the joints alone, each agent's first foot kept on the
  // floor by its base. At the planned posture the anchors are in place, so z gives back the
  // posture and the same cost; its gradient (the implicit function theorem through the bases)
  // against central differences of the cost in z.
  const Eigen::VectorXd w = x.tail(x.size() - PosturePlanner<S>::ny);
  const Eigen::VectorXd z = planner.anchored_variables(x);
  ASSERT_LT(z.size(), PosturePlanner<S>::ny);
  const double f_z = planner.anchored_cost(z, w);
  EXPECT_NEAR(f_z, f, 1e-6 * f);
  EXPECT_LT((planner.anchored_posture() - x.head(PosturePlanner<S>::ny)).cwiseAbs().maxCoeff(), 1e-8);
  const Eigen::VectorXd grad_z = planner.anchored_gradient();
  double worst_z = 0.0;
  for (int k = 0; k < z.size(); ++k) {
    Eigen::VectorXd zp = z, zm = z;
    zp(k) += h;
    zm(k) -= h;
    const double fd = (planner.anchored_cost(zp, w) - planner.anchored_cost(zm, w)) / (2 * h);
    worst_z = std::max(worst_z, std::abs(fd - grad_z(k)) / (1.0 + std::abs(grad_z(k))));
  }
  std::printf("height %.2f m: anchored gradient (%d joints) against central differences: %.2g\n",
              p.result.height, static_cast<int>(z.size()), worst_z);
  EXPECT_LT(worst_z, 1e-5);
}

// A short sweep on the paper scenario, shared by the tests below (solved once).
struct PaperSweep {
  scenario::Scenario scenario = paper_scenario();
  PosturePlanner<Paper> planner{scenario, PlannerSettings{}};
  std::vector<Posture> postures = planner::sweep(planner, {0.35, 0.55, 0.75});
};
PaperSweep& paper_sweep() {
  static PaperSweep s;
  return s;
}

TEST(PlannerPaper, EveryPostureSatisfiesItsConstraints) {
  auto& s = paper_sweep();
  ASSERT_EQ(s.postures.size(), 3u);
  for (const Posture& p : s.postures) {
    EXPECT_TRUE(p.result.feasible) << p.result.message;
    EXPECT_EQ(p.result.stage, "reduced");  // not a fallback to the full problem
    s.planner.set_height(p.result.height);
    std::string what;
    EXPECT_LE(independent_residual(s.planner, s.scenario, p, &what), 1e-6)
        << "height " << p.result.height << ": " << what;
  }
}

// The person's static torque norm in posture p when the robot lets go: each hand carries half
// of the box's weight plus the minimum compression, the feet take what is left (minimum-norm
// wrenches that balance the base).
double holding_alone_torque_norm(const scenario::Scenario& sc, const Posture& p) {
  using M = Paper::Human;
  rbd::Configuration<M> q;
  q.p_IB = p.X_IB_human.translation();
  q.R_IB = p.X_IB_human.linear();
  for (int j = 0; j < M::n_joints; ++j) q.s(j) = p.s_human[j];
  rbd::Workspace<M> ws;
  rbd::forward_kinematics<M>(q, ws);
  rbd::Velocity<M> Q;
  rbd::gravity_torques<M>(ws, Q);
  std::vector<rbd::FrameJacobian<M>> feet;
  for (int i = 0; i < Paper::n_contacts; ++i) {
    const auto& t = Paper::contacts[i];
    if (t.agent != control::Agent::human) continue;
    rbd::FrameJacobian<M> J;
    rbd::frame_jacobian<M>(ws, t.frame, J);
    if (t.kind == control::ContactKind::foot) {
      feet.push_back(J);
      continue;
    }
    // Compression along the hand's contact normal (out of the box, into the hand).
    const Eigen::Vector3d towards_hand =
        (p.X_contact[i].translation() - p.X_box.translation()).cwiseProduct(Eigen::Vector3d(0, 1, 0)).normalized();
    Eigen::Matrix<double, 6, 1> w = Eigen::Matrix<double, 6, 1>::Zero();
    w.head<3>() = 0.5 * Paper::Object::total_mass * sc.gravity + sc.contacts[i].min_normal_force * towards_hand;
    Q -= J.transpose() * w;
  }
  Eigen::Matrix<double, 6, 12> A;
  A << feet[0].leftCols<6>().transpose(), feet[1].leftCols<6>().transpose();
  const Eigen::Matrix<double, 12, 1> w_feet =
      A.transpose() * (A * A.transpose()).ldlt().solve(Q.head<6>());
  Q -= feet[0].transpose() * w_feet.head<6>() + feet[1].transpose() * w_feet.tail<6>();
  EXPECT_LT(Q.head<6>().norm(), 1e-6);
  return Q.tail<M::n_joints>().norm();
}

TEST(PlannerPaper, ReducedGradientMatchesCentralDifferences) {
  auto& s = paper_sweep();
  for (const Posture& p : s.postures) expect_exact_reduced_gradient(s.planner, p);
}

TEST(PlannerPaper, OptimisesThePersonsTorques) {
  auto& s = paper_sweep();
  for (const Posture& p : s.postures) {
    const double h = p.result.height;
    // 1. A stoop built by hand: legs straight, hips and back bent, arms forward; made
    //    feasible (feasibility stage only, no cost), it holds the same box.
    Eigen::VectorXd x = p.result.x;
    constexpr int ixH = PosturePlanner<Paper>::ixH;
    using J = Paper::Human::Joint;
    auto human = [&](J j) -> double& { return x(ixH + 6 + static_cast<int>(j)); };
    x.segment<Paper::Human::n_joints>(ixH + 6).setZero();
    for (J j : {J::l_hip_pitch, J::r_hip_pitch}) human(j) = 0.9;
    human(J::lumbar_pitch) = 0.5;
    human(J::thorax_pitch) = 0.3;
    for (J j : {J::l_shoulder_pitch, J::r_shoulder_pitch}) human(j) = 0.6;
    const planner::PostureResult stoop = s.planner.feasible_point(h, x);
    ASSERT_TRUE(stoop.feasible) << stoop.message;
    EXPECT_LT(p.result.torque_norm_human, stoop.torque_norm_human) << "height " << h;
    // 2. The person holding the box alone in the optimal posture: both hands carry half the
    //    box each (with the minimum grasp compression), the feet share the rest (least squares).
    EXPECT_LT(p.result.torque_norm_human, holding_alone_torque_norm(s.scenario, p)) << "height " << h;
    // 3. The optimum costs less than the unoptimised feasible point near its start.
    const std::size_t k = static_cast<std::size_t>(&p - s.postures.data());
    const planner::PostureResult start =
        s.planner.feasible_point(h, k ? s.postures[k - 1].result.x : s.planner.nominal_start());
    if (start.feasible) {
      EXPECT_LT(p.result.cost, start.cost) << "height " << h;
    }
    std::printf("height %.3f m: |tau_human| optimum %.2f, stoop %.2f, alone %.2f N m; cost optimum "
                "%.1f, feasible start %.1f\n",
                h, p.result.torque_norm_human, stoop.torque_norm_human,
                holding_alone_torque_norm(s.scenario, p), p.result.cost, start.cost);
  }
}

// From the nominal start the feasibility stage lands far from the optimum; SLSQP must carry
// the posture from there, not hand back its feasible start. (NLopt returns the best point
// within its constraint tolerance; with one tighter than SLSQP's iterates reach, that was the
// start, and the cold posture at 0.35 m cost 368 075 against 16 969 once optimised.)
// Largest change of any joint (both agents) between neighbouring postures of a sweep.
double largest_joint_step(const std::vector<Posture>& postures) {
  double step = 0.0;
  for (std::size_t k = 1; k < postures.size(); ++k)
    for (auto s : {&Posture::s_robot, &Posture::s_human})
      for (std::size_t j = 0; j < (postures[k].*s).size(); ++j)
        step = std::max(step, std::abs((postures[k].*s)[j] - (postures[k - 1].*s)[j]));
  return step;
}

// The continuation sweep follows one branch of optima: every posture meets its constraints,
// and neighbouring postures differ less than in the default sweep (both ends), which changes
// branch near the top (the paper scenario: 0.84 against 2.79 rad; the arms still wander along
// flat directions of the cost), at a higher cost where the default found a cheaper branch.
TEST(PlannerPaper, ContinuationSweepStaysOnOneBranch) {
  const scenario::Scenario sc = paper_scenario();
  PosturePlanner<Paper> planner(sc, PlannerSettings{});
  std::vector<double> heights;
  for (int k = 0; k < 10; ++k) heights.push_back(0.35 + 0.4 * k / 9.0);
  const std::vector<Posture> chain =
      planner::sweep(planner, heights, {}, planner::SweepStart::continuation);
  ASSERT_EQ(chain.size(), heights.size());
  for (const Posture& p : chain) {
    ASSERT_TRUE(p.result.feasible) << p.result.message;
    planner.set_height(p.result.height);
    std::string what;
    EXPECT_LE(independent_residual(planner, sc, p, &what), 1e-6)
        << "height " << p.result.height << ": " << what;
  }
  const std::vector<Posture> best = planner::sweep(planner, heights);
  std::printf("largest joint step between neighbours: continuation %.3f rad, both ends %.3f rad; "
              "cost at the top %.0f and %.0f\n",
              largest_joint_step(chain), largest_joint_step(best), chain.back().result.cost,
              best.back().result.cost);
  EXPECT_LT(largest_joint_step(chain), largest_joint_step(best));
  for (std::size_t k = 0; k < best.size(); ++k)
    EXPECT_LE(best[k].result.cost, chain[k].result.cost * (1 + 1e-6));  // the cheaper one per height
}

TEST(PlannerPaper, ColdSolveOptimisesFromItsFeasibleStart) {
  const scenario::Scenario sc = paper_scenario();
  PosturePlanner<Paper> planner(sc, PlannerSettings{});
  for (double h : {0.35, 0.55}) {
    const planner::PostureResult r = planner.solve(h);
    ASSERT_TRUE(r.feasible) << r.message;
    planner.set_height(h);
    const planner::PostureResult start = planner.feasible_point(h, planner.nominal_start());
    ASSERT_TRUE(start.feasible) << start.message;
    EXPECT_LT(r.cost, 0.5 * start.cost) << "height " << h;
    std::printf("height %.2f m: cold optimum %.1f, its feasible start %.1f\n", h, r.cost, start.cost);
  }
}

TEST(PlannerPaper, InfeasibleHeightFailsClearly) {
  auto& s = paper_sweep();
  const planner::PostureResult r = s.planner.solve(2.0, &s.postures.back().result.x);
  EXPECT_FALSE(r.feasible);
  EXPECT_GT(r.residual.value, 1e-3);
  EXPECT_NE(r.message.find("infeasible"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find(r.residual.constraint), std::string::npos) << r.message;
}

TEST(PlanCommand, WritesReferencesTheControllerReads) {
  const auto dir = std::filesystem::temp_directory_path() / "ergolift_plan_test";
  std::filesystem::create_directories(dir);
  const std::string out = (dir / "references.yaml").string();
  std::filesystem::remove(out);
  std::vector<std::string> args = {"plan", "--scenario", kPaper, "--heights", "0.45:0.65:2",
                                   "--out", out};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  ASSERT_EQ(planner::run_plan(static_cast<int>(argv.size()), argv.data()), 0);
  const YAML::Node root = YAML::LoadFile(out);
  ASSERT_EQ(root["postures"].size(), 2u);
  for (const auto& p : root["postures"]) {
    EXPECT_TRUE(p["height"].IsScalar());
    EXPECT_EQ(p["robot"]["base"]["position"].size(), 3u);
    EXPECT_EQ(p["robot"]["base"]["orientation"].size(), 4u);
    for (auto name : Paper::Robot::joint_names)
      EXPECT_TRUE(p["robot"]["joints"][std::string(name)].IsScalar()) << name;
    for (auto name : Paper::Human::joint_names)
      EXPECT_TRUE(p["human"]["joints"][std::string(name)].IsScalar()) << name;
    for (auto name : Paper::contact_names) EXPECT_EQ(p["contacts"][std::string(name)]["force"].size(), 3u);
  }
  EXPECT_DOUBLE_EQ(root["postures"][0]["height"].as<double>(), 0.45);
  EXPECT_FALSE(std::filesystem::exists(out + ".tmp"));
}

TEST(PlanCommand, InfeasibleHeightLeavesNoFile) {
  const auto dir = std::filesystem::temp_directory_path() / "ergolift_plan_test";
  std::filesystem::create_directories(dir);
  const std::string out = (dir / "infeasible.yaml").string();
  std::filesystem::remove(out);
  std::vector<std::string> args = {"plan", "--scenario", kPaper, "--heights", "2.0", "--out", out};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  testing::internal::CaptureStderr();
  EXPECT_EQ(planner::run_plan(static_cast<int>(argv.size()), argv.data()), 1);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("infeasible"), std::string::npos) << err;
  EXPECT_NE(err.find("violated by"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_FALSE(std::filesystem::exists(out + ".tmp"));
}

// A scenario file that is not the one the kernels were made from is refused by name.
TEST(PlanCommand, AScenarioOtherThanTheKernelsIsRefused) {
  const auto dir = std::filesystem::temp_directory_path() / "ergolift_plan_other_scenario";
  std::filesystem::create_directories(dir);
  std::ifstream in(kPaper);
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  for (std::size_t at; (at = yaml.find("urdf: ../")) != std::string::npos;)
    yaml.replace(at, 9, "urdf: " + std::string(ERGOLIFT_SOURCE_DIR) + "/models/");
  const std::string other = (dir / "paper.yaml").string(), out = (dir / "refs.yaml").string();
  for (const auto& [from, to, mention] :
       {std::tuple<std::string, std::string, std::string>{"[torso_roll,", "[torso_rol,",
                                                          "agents.robot.driven_joints[0]: 'torso_rol'"},
        std::tuple<std::string, std::string, std::string>{"torso_roll, torso_yaw,", "torso_yaw,",
                                                          "agents.robot.driven_joints: 21 joints"}}) {
    std::string changed = yaml;
    changed.replace(changed.find(from), from.size(), to);
    std::ofstream(other) << changed;
    std::vector<std::string> args = {"plan", "--scenario", other, "--heights", "0.5", "--out", out};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    testing::internal::CaptureStderr();
    EXPECT_EQ(planner::run_plan(static_cast<int>(argv.size()), argv.data()), 2);
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_NE(err.find(mention), std::string::npos) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
  std::filesystem::remove_all(dir);
}

TEST(PlanCommand, BadArgumentsNameTheOption) {
  for (std::vector<std::string> args :
       {std::vector<std::string>{"plan", "--heights", "0.3:x:3", "--out", "/tmp/never.yaml"},
        std::vector<std::string>{"plan", "--heights", "0.3:0.5:0", "--out", "/tmp/never.yaml"},
        std::vector<std::string>{"plan", "--heights", "0.3:0.5:3"},
        // Files the simulator would refuse: falling or equal heights, a box below the ground.
        std::vector<std::string>{"plan", "--heights", "0.75:0.35:10", "--out", "/tmp/never.yaml"},
        std::vector<std::string>{"plan", "--heights", "0.35:0.35:5", "--out", "/tmp/never.yaml"},
        std::vector<std::string>{"plan", "--heights", "-0.1", "--out", "/tmp/never.yaml"},
        std::vector<std::string>{"plan", "--heights", "0:0.5:3", "--out", "/tmp/never.yaml"},
        std::vector<std::string>{"plan", "--bogus"}}) {
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    testing::internal::CaptureStderr();
    EXPECT_EQ(planner::run_plan(static_cast<int>(argv.size()), argv.data()), 2);
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_NE(err.find("--"), std::string::npos) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  }
  EXPECT_FALSE(std::filesystem::exists("/tmp/never.yaml"));
}

// The reference models: iCub 3 and the 48-DoF human with the authors' box.
TEST(PlannerReference, GradientsAndPosturesSatisfyTheirConstraints) {
  const scenario::Scenario sc = scenario::load_scenario(ERGOLIFT_PLAN_REFERENCE_SCENARIO);
  PosturePlanner<Reference> planner(sc, PlannerSettings{});
  expect_exact_gradients(planner, 2);
  const std::vector<Posture> postures = planner::sweep(planner, {0.45, 0.65});
  ASSERT_EQ(postures.size(), 2u);
  for (const Posture& p : postures) {
    ASSERT_TRUE(p.result.feasible) << p.result.message;
    std::printf("height %.2f m: %s, cost %.1f\n", p.result.height, p.result.stage.c_str(), p.result.cost);
    expect_exact_reduced_gradient(planner, p);
    planner.set_height(p.result.height);
    std::string what;
    EXPECT_LE(independent_residual(planner, sc, p, &what), 1e-6)
        << "height " << p.result.height << ": " << what;
  }
}

}  // namespace
