// Timings of the rigid-body algorithms on a 32-joint humanoid (with a free box), and of the
// tick's whole-system set: forward kinematics, M, h, four contact Jacobians and J̇ν for the
// robot, a second humanoid standing in for the person, and the box.
#include <random>

#include <benchmark/benchmark.h>

#include "ergolift/rbd/algorithms.hpp"
#include "ergolift/testing/rbd_checks.hpp"
#include "humanoid_model.hpp"
#include "test_models.hpp"

namespace rbd = ergolift::rbd;
using H = rbd::test_models::Humanoid32;
using Box = rbd::test_models::FreeBox;

namespace {

template <class Model>
struct State {
  rbd::Configuration<Model> q;
  rbd::Velocity<Model> nu;
  rbd::Workspace<Model> ws;
  rbd::MassMatrix<Model> M;
  rbd::Velocity<Model> h;
  rbd::FrameJacobian<Model> J;
  explicit State(unsigned seed) {
    std::mt19937 rng(seed);
    q = ergolift::testing::random_configuration<Model>(rng);
    nu = ergolift::testing::random_velocity<Model>(rng);
    rbd::forward_kinematics(q, ws);
  }
};

void BM_ForwardKinematics(benchmark::State& st) {
  State<H> s(1);
  for (auto _ : st) {
    rbd::forward_kinematics(s.q, s.ws);
    benchmark::DoNotOptimize(s.ws.p_IB.back());
  }
}
BENCHMARK(BM_ForwardKinematics);

void BM_MassMatrix(benchmark::State& st) {
  State<H> s(2);
  for (auto _ : st) {
    s.ws.inertias_valid = s.ws.subtree_inertias_valid = s.ws.subtree_mass_valid = false;
    rbd::mass_matrix(s.ws, s.M);
    benchmark::DoNotOptimize(s.M.data());
  }
}
BENCHMARK(BM_MassMatrix);

void BM_BiasForces(benchmark::State& st) {
  State<H> s(3);
  for (auto _ : st) {
    s.ws.inertias_valid = s.ws.subtree_inertias_valid = s.ws.subtree_mass_valid = false;
    rbd::bias_forces(s.ws, s.nu, s.h);
    benchmark::DoNotOptimize(s.h.data());
  }
}
BENCHMARK(BM_BiasForces);

void BM_FrameJacobian(benchmark::State& st) {
  State<H> s(4);
  for (auto _ : st) {
    rbd::frame_jacobian(s.ws, 2, s.J);
    benchmark::DoNotOptimize(s.J.data());
  }
}
BENCHMARK(BM_FrameJacobian);

void BM_FrameJdotNu(benchmark::State& st) {
  State<H> s(5);
  for (auto _ : st) benchmark::DoNotOptimize(rbd::frame_jdot_nu(s.ws, s.nu, 2));
}
BENCHMARK(BM_FrameJdotNu);

void BM_CentroidalMomentumMatrix(benchmark::State& st) {
  State<H> s(6);
  rbd::CentroidalMatrix<H> A;
  for (auto _ : st) {
    s.ws.inertias_valid = s.ws.subtree_inertias_valid = s.ws.subtree_mass_valid = false;
    rbd::centroidal_momentum_matrix(s.ws, A);
    benchmark::DoNotOptimize(A.data());
  }
}
BENCHMARK(BM_CentroidalMomentumMatrix);

template <class Model>
void agent_tick(State<Model>& s, int n_contacts) {
  rbd::forward_kinematics(s.q, s.ws);
  rbd::mass_matrix(s.ws, s.M);
  rbd::bias_forces(s.ws, s.nu, s.h);
  for (int f = 0; f < n_contacts; ++f) {
    rbd::frame_jacobian(s.ws, f, s.J);
    benchmark::DoNotOptimize(s.J.data());
    benchmark::DoNotOptimize(rbd::frame_jdot_nu(s.ws, s.nu, f));
  }
  benchmark::DoNotOptimize(s.M.data());
  benchmark::DoNotOptimize(s.h.data());
}

void BM_HumanoidTick(benchmark::State& st) {
  State<H> s(7);
  for (auto _ : st) agent_tick(s, 4);
}
BENCHMARK(BM_HumanoidTick);

void BM_CoupledSystemTick(benchmark::State& st) {
  State<H> robot(8), human(9);
  State<Box> box(10);
  for (auto _ : st) {
    agent_tick(robot, 4);
    agent_tick(human, 4);
    agent_tick(box, 2);
  }
}
BENCHMARK(BM_CoupledSystemTick);

}  // namespace

BENCHMARK_MAIN();
