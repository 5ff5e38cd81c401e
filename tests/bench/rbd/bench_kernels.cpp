// Generated kernels against MuJoCo 2.2.2 computing the same quantities on the same model
// (built from the same IR by host/sim/mjcf), in the same run.
//
// Benchmarks are named <model>/<quantity>/<side>. Every quantity starts from a
// configuration (and velocity) and includes the kinematics it needs, on both sides:
//   M           generated: forward_kinematics + mass_matrix (dense, symmetric)
//               MuJoCo:    mj_kinematics + mj_comPos + mj_crb (MuJoCo's sparse qM, not
//                          expanded to a dense matrix)
//   h           generated: forward_kinematics + bias_forces
//               MuJoCo:    mj_kinematics + mj_comPos + mj_comVel + mj_rne(flg_acc = 0)
//   J           generated: forward_kinematics + frame_jacobian for every contact frame
//               MuJoCo:    mj_kinematics + mj_comPos + mj_jacSite for every contact site
//   Jdot_nu     generated: forward_kinematics + frame_jdot_nu for every contact frame
//               MuJoCo:    mj_kinematics + mj_comPos + mj_comVel + mj_rnePostConstraint
//                          at qacc = 0 + mj_objectAcceleration for every contact site
//                          (MuJoCo 2.2.2 has no J̇ function; this is its way to J̇ν)
//   centroidal  generated: forward_kinematics + centroidal_momentum (6-vector)
//               MuJoCo:    mj_kinematics + mj_comPos + mj_comVel + mj_subtreeVel
//   all         M, h, J and J̇ν of the contact frames together, kinematics once
// The contact frames are the scenario's: feet and hands of robot and human, the handles
// of the box. <model>_coupled/all is the whole coupled system (robot + human + box): on
// the generated side the three agents' kernels, on MuJoCo's side one model of the three.
//
// Each generated run carries the counter speedup = MuJoCo time / generated time (CPU time
// of the same quantity, same aggregate); a summary table follows the results.
// --json gives Google Benchmark's JSON (it is --benchmark_format=json); the summary then
// goes to standard error.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

#include "ergolift/codegen/ir_builder.hpp"
#include "ergolift/scenario/scenario.hpp"
#include "ergolift/sim/mjcf_builder.hpp"
#include "ergolift/sim/mujoco_model.hpp"
#include "bench_scenarios.hpp"

namespace {

using ergolift::codegen::ModelIR;
using ergolift::scenario::Scenario;
namespace sim = ergolift::sim;

// One scenario: its IRs, and the frames each agent's contacts use (handles for the box).
struct ScenarioData {
  Scenario scenario;
  std::vector<ModelIR> irs;
  std::map<std::string, std::vector<std::string>> contact_frames;  // agent -> frames

  explicit ScenarioData(const std::string& path)
      : scenario(ergolift::scenario::load_scenario(path)),
        irs(ergolift::codegen::build_scenario_ir(scenario)) {
    for (const auto& c : scenario.contacts) {
      contact_frames[c.agent].push_back(c.frame);
      if (!c.other_agent.empty()) contact_frames[c.other_agent].push_back(c.other_frame);
    }
  }
  const ModelIR& ir(const std::string& agent) const {
    for (const auto& ir : irs)
      if (ir.name == agent) return ir;
    throw std::runtime_error("no agent " + agent);
  }
};

// A MuJoCo model of some agents, at a fixed random state, with the contact sites.
struct MujocoSide {
  sim::MjcfDocument doc;
  sim::MjModelPtr m;
  sim::MjDataPtr d;
  std::vector<int> sites;
  std::vector<double> jacp, jacr, h;

  MujocoSide(const ScenarioData& sd, const std::vector<std::string>& agents, std::mt19937& rng) {
    std::vector<const ModelIR*> irs;
    for (const auto& a : agents) irs.push_back(&sd.ir(a));
    doc = sim::build_mjcf(irs);
    m = sim::load_mjcf(doc.xml);
    d = sim::MjDataPtr(mj_makeData(m.get()));
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (std::size_t i = 0; i < agents.size(); ++i) {
      const auto idx = sim::index_agent(m.get(), doc.agents[i]);
      const ModelIR& ir = *irs[i];
      Eigen::VectorXd s(ir.n_joints()), nu(ir.nv());
      for (auto& x : s) x = u(rng);
      for (auto& x : nu) x = u(rng);
      const Eigen::Matrix3d R =
          Eigen::AngleAxisd(u(rng), Eigen::Vector3d(u(rng), u(rng), 1.0).normalized())
              .toRotationMatrix();
      sim::write_qpos(idx, Eigen::Vector3d(u(rng), u(rng), 1.0), R, s, d->qpos);
      sim::write_qvel(idx, R, nu, d->qvel);
      auto it = sd.contact_frames.find(ir.name);
      if (it == sd.contact_frames.end()) continue;
      for (const auto& f : it->second) sites.push_back(idx.site[ir.find_frame(f)]);
    }
    jacp.resize(3 * m->nv);
    jacr.resize(3 * m->nv);
    h.resize(m->nv);
    mj_forward(m.get(), d.get());
  }

  void kinematics() { mj_kinematics(m.get(), d.get()); mj_comPos(m.get(), d.get()); }
  void mass_matrix() { mj_crb(m.get(), d.get()); }
  void bias() { mj_comVel(m.get(), d.get()); mj_rne(m.get(), d.get(), 0, h.data()); }
  void jacobians() {
    for (int s : sites) {
      mj_jacSite(m.get(), d.get(), jacp.data(), jacr.data(), s);
      benchmark::DoNotOptimize(jacp.data());
      benchmark::DoNotOptimize(jacr.data());
    }
  }
  // Needs cvel (mj_comVel) first.
  void jdot_nu() {
    mju_zero(d->qacc, m->nv);
    mj_rnePostConstraint(m.get(), d.get());
    for (int s : sites) {
      mjtNum acc[6];
      mj_objectAcceleration(m.get(), d.get(), mjOBJ_SITE, s, acc, 0);
      benchmark::DoNotOptimize(acc);
    }
  }
};

// One generated agent at a fixed random state.
template <class K>
struct GeneratedSide {
  using Model = typename K::Model;
  typename K::Configuration q;
  typename K::Velocity nu, h;
  typename K::Workspace ws;
  typename K::MassMatrix M;
  std::vector<int> frames;
  std::vector<typename K::FrameJacobian, Eigen::aligned_allocator<typename K::FrameJacobian>> J;
  std::vector<typename K::Vector6, Eigen::aligned_allocator<typename K::Vector6>> a;

  GeneratedSide(const ScenarioData& sd, std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    q.p_IB = Eigen::Vector3d(u(rng), u(rng), 1.0);
    q.R_IB = Eigen::AngleAxisd(u(rng), Eigen::Vector3d(u(rng), u(rng), 1.0).normalized())
                 .toRotationMatrix();
    for (int i = 0; i < Model::n_joints; ++i) q.s[i] = u(rng);
    for (int i = 0; i < Model::nv; ++i) nu[i] = u(rng);
    auto it = sd.contact_frames.find(K::agent);
    if (it != sd.contact_frames.end()) {
      for (const auto& f : it->second) frames.push_back(sd.ir(K::agent).find_frame(f));
    }
    J.resize(frames.size());
    a.resize(frames.size());
  }
  void kinematics() { K::forward_kinematics(q, ws); }
  void mass_matrix() {
    K::mass_matrix(ws, M);
    benchmark::DoNotOptimize(M.data());
  }
  void bias() {
    K::bias_forces(ws, nu, h);
    benchmark::DoNotOptimize(h.data());
  }
  void jacobians() {
    for (std::size_t i = 0; i < frames.size(); ++i) {
      K::frame_jacobian(ws, frames[i], J[i]);
      benchmark::DoNotOptimize(J[i].data());
    }
  }
  void jdot_nu() {
    for (std::size_t i = 0; i < frames.size(); ++i) {
      a[i] = K::frame_jdot_nu(ws, nu, frames[i]);
      benchmark::DoNotOptimize(a[i].data());
    }
  }
  void centroidal() {
    auto hG = K::centroidal_momentum(ws, nu);
    benchmark::DoNotOptimize(hG.data());
  }
};

void add(const std::string& name, std::function<void()> body) {
  benchmark::RegisterBenchmark(name.c_str(), [body](benchmark::State& state) {
    for (auto _ : state) {
      body();
      benchmark::ClobberMemory();
    }
  })->Unit(benchmark::kNanosecond);
}

// Keeps every side alive for the whole run.
std::vector<std::shared_ptr<void>> g_keep;

template <class K>
void register_agent(const std::string& model, const ScenarioData& sd) {
  std::mt19937 rng(1234);
  auto mj = std::make_shared<MujocoSide>(sd, std::vector<std::string>{K::agent}, rng);
  auto gen = std::make_shared<GeneratedSide<K>>(sd, rng);
  g_keep.push_back(mj);
  g_keep.push_back(gen);
  MujocoSide* m = mj.get();
  GeneratedSide<K>* g = gen.get();
  const std::string p = model + "/";
  add(p + "M/mujoco", [m] { m->kinematics(); m->mass_matrix(); });
  add(p + "M/generated", [g] { g->kinematics(); g->mass_matrix(); });
  add(p + "h/mujoco", [m] { m->kinematics(); m->bias(); });
  add(p + "h/generated", [g] { g->kinematics(); g->bias(); });
  add(p + "J/mujoco", [m] { m->kinematics(); m->jacobians(); });
  add(p + "J/generated", [g] { g->kinematics(); g->jacobians(); });
  add(p + "Jdot_nu/mujoco", [m] {
    m->kinematics();
    mj_comVel(m->m.get(), m->d.get());
    m->jdot_nu();
  });
  add(p + "Jdot_nu/generated", [g] { g->kinematics(); g->jdot_nu(); });
  add(p + "centroidal/mujoco", [m] {
    m->kinematics();
    mj_comVel(m->m.get(), m->d.get());
    mj_subtreeVel(m->m.get(), m->d.get());
  });
  add(p + "centroidal/generated", [g] { g->kinematics(); g->centroidal(); });
  add(p + "all/mujoco", [m] {
    m->kinematics();
    m->mass_matrix();
    m->bias();
    m->jacobians();
    m->jdot_nu();
  });
  add(p + "all/generated", [g] {
    g->kinematics();
    g->mass_matrix();
    g->bias();
    g->jacobians();
    g->jdot_nu();
  });
}

template <class R, class H, class O>
void register_coupled(const std::string& model, const ScenarioData& sd) {
  std::mt19937 rng(99);
  auto mj = std::make_shared<MujocoSide>(sd, std::vector<std::string>{"robot", "human", "object"}, rng);
  auto r = std::make_shared<GeneratedSide<R>>(sd, rng);
  auto h = std::make_shared<GeneratedSide<H>>(sd, rng);
  auto o = std::make_shared<GeneratedSide<O>>(sd, rng);
  g_keep.insert(g_keep.end(), {mj, r, h, o});
  MujocoSide* m = mj.get();
  add(model + "/all/mujoco", [m] {
    m->kinematics();
    m->mass_matrix();
    m->bias();
    m->jacobians();
    m->jdot_nu();
  });
  auto step = [](auto* g) {
    g->kinematics();
    g->mass_matrix();
    g->bias();
    g->jacobians();
    g->jdot_nu();
  };
  add(model + "/all/generated", [step, r = r.get(), h = h.get(), o = o.get()] {
    step(r);
    step(h);
    step(o);
  });
}

// Passes runs on to the chosen reporter, adding the speedup counter to generated runs,
// and prints the summary at the end.
class SpeedupReporter : public benchmark::BenchmarkReporter {
 public:
  SpeedupReporter(std::unique_ptr<benchmark::BenchmarkReporter> inner, std::ostream& summary)
      : inner_(std::move(inner)), summary_(summary) {}
  bool ReportContext(const Context& context) override { return inner_->ReportContext(context); }
  void ReportRuns(const std::vector<Run>& runs) override {
    std::vector<Run> out = runs;
    for (Run& run : out) {
      const std::string name = run.run_name.function_name;
      const auto slash = name.rfind('/');
      if (slash == std::string::npos || run.error_occurred) continue;
      const std::string key = name.substr(0, slash), side = name.substr(slash + 1);
      const std::string agg = run.aggregate_name;
      if (!agg.empty() && agg != "mean" && agg != "median") continue;
      auto& entry = table_[key][agg];
      (side == "mujoco" ? entry.mujoco : entry.generated) = run.GetAdjustedCPUTime();
      if (side == "generated" && entry.mujoco > 0) {
        run.counters["speedup"] = benchmark::Counter(entry.mujoco / entry.generated);
      }
    }
    inner_->ReportRuns(out);
  }
  void Finalize() override {
    inner_->Finalize();
    summary_ << "\nSummary (CPU time per call, ns; speedup = MuJoCo / generated):\n";
    char line[200];
    std::snprintf(line, sizeof line, "%-36s %12s %12s %9s\n", "model/quantity", "generated",
                  "MuJoCo", "speedup");
    summary_ << line;
    for (const auto& [key, by_agg] : table_) {
      // Prefer the median when repetitions were asked for.
      const auto it = by_agg.count("median") ? by_agg.find("median") : by_agg.find("");
      if (it == by_agg.end()) continue;
      const auto& e = it->second;
      std::snprintf(line, sizeof line, "%-36s %12.1f %12.1f %8.2fx\n", key.c_str(), e.generated,
                    e.mujoco, e.generated > 0 ? e.mujoco / e.generated : 0.0);
      summary_ << line;
    }
  }

 private:
  struct Entry {
    double generated = 0, mujoco = 0;
  };
  std::unique_ptr<benchmark::BenchmarkReporter> inner_;
  std::ostream& summary_;
  std::map<std::string, std::map<std::string, Entry>> table_;
};

// Every model of the scenarios bench_scenarios.hpp names (configured by CMakeLists.txt).
void register_all_scenarios() {
  static const ScenarioData reference(ERGOLIFT_BENCH_REFERENCE_SCENARIO);
#ifdef ERGOLIFT_BENCH_PAPER_SCENARIO
  static const ScenarioData paper(ERGOLIFT_BENCH_PAPER_SCENARIO);
  register_agent<paper_robot>("paper_robot", paper);
  register_agent<paper_human>("paper_human", paper);
#endif
  register_agent<reference_robot>("reference_robot", reference);
  register_agent<reference_human>("reference_human", reference);
#ifdef ERGOLIFT_BENCH_PAPER_SCENARIO
  register_coupled<paper_robot, paper_human, paper_object>("paper_coupled", paper);
#endif
  register_coupled<reference_robot, reference_human, reference_object>("reference_coupled",
                                                                        reference);
}

}  // namespace

int main(int argc, char** argv) {
  // --json is Google Benchmark's JSON format.
  std::vector<std::string> args(argv, argv + argc);
  bool json = false;
  for (auto& a : args) {
    if (a == "--json") a = "--benchmark_format=json";
    if (a == "--benchmark_format=json") json = true;
  }
  std::vector<char*> cargs;
  for (auto& a : args) cargs.push_back(a.data());
  int cargc = static_cast<int>(cargs.size());
  benchmark::Initialize(&cargc, cargs.data());
  if (benchmark::ReportUnrecognizedArguments(cargc, cargs.data())) return 1;

  try {
    register_all_scenarios();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_kernels: %s\n", e.what());
    return 1;
  }
  std::unique_ptr<benchmark::BenchmarkReporter> inner;
  if (json) {
    inner = std::make_unique<benchmark::JSONReporter>();
  } else {
    // Not tabular: the speedup counter on every other run would repeat the table header.
    inner = std::make_unique<benchmark::ConsoleReporter>(
        isatty(STDOUT_FILENO) ? benchmark::ConsoleReporter::OO_Color
                              : benchmark::ConsoleReporter::OO_None);
  }
  SpeedupReporter reporter(std::move(inner), json ? std::cerr : std::cout);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
