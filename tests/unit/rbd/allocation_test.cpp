// The algorithms never touch the heap (counting replacement of operator new).
#include <cmath>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "ergolift/rbd/algorithms.hpp"
#include "ergolift/test/heap_counter.hpp"
#include "ergolift/testing/rbd_checks.hpp"
#include "humanoid_model.hpp"
#include "test_models.hpp"

namespace rbd = ergolift::rbd;

namespace {

template <class Model>
struct Buffers {
  rbd::Workspace<Model> ws;
  rbd::MassMatrix<Model> M;
  rbd::Velocity<Model> h, g;
  rbd::FrameJacobian<Model> J;
  rbd::CentroidalMatrix<Model> A_G;
};

template <class Model>
std::uint64_t allocations_of_all_algorithms(const rbd::Configuration<Model>& q, const rbd::Velocity<Model>& nu,
                                            Buffers<Model>& b) {
  double sink = 0.0;
  ergolift::test::HeapCounter counter;
  for (int rep = 0; rep < 100; ++rep) {
    rbd::forward_kinematics(q, b.ws);
    rbd::mass_matrix(b.ws, b.M);
    rbd::bias_forces(b.ws, nu, b.h);
    rbd::gravity_torques(b.ws, b.g);
    for (int f = 0; f < Model::n_frames; ++f) {
      rbd::frame_jacobian(b.ws, f, b.J);
      sink += rbd::frame_jdot_nu(b.ws, nu, f)[0] + rbd::frame_pose(b.ws, f).translation()[0];
    }
    rbd::centroidal_momentum_matrix(b.ws, b.A_G);
    sink += rbd::centroidal_momentum(b.ws, nu)[0] + rbd::center_of_mass(b.ws)[0];
  }
  const std::uint64_t n = counter.allocations();
  EXPECT_TRUE(std::isfinite(sink));
  return n;
}

template <class Model>
void expect_no_allocation() {
  std::mt19937 rng(11);
  const auto q = ergolift::testing::random_configuration<Model>(rng);
  const auto nu = ergolift::testing::random_velocity<Model>(rng);
  auto buffers = std::make_unique<Buffers<Model>>();  // setup may allocate
  EXPECT_EQ(allocations_of_all_algorithms(q, nu, *buffers), 0u);
}

}  // namespace

TEST(RbdAllocation, HumanoidNeverAllocates) { expect_no_allocation<rbd::test_models::Humanoid32>(); }
TEST(RbdAllocation, BranchedTreeNeverAllocates) { expect_no_allocation<rbd::test_models::BranchedTree>(); }
TEST(RbdAllocation, FreeBodyNeverAllocates) { expect_no_allocation<rbd::test_models::FreeBox>(); }
TEST(RbdAllocation, FixedBaseNeverAllocates) { expect_no_allocation<rbd::test_models::DoublePendulum>(); }
