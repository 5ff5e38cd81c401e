// The model-generic finite-difference checks (ergolift/testing/rbd_checks.hpp) on the
// hand-written models.
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "ergolift/rbd/algorithms.hpp"
#include "ergolift/rbd/tree_cholesky.hpp"
#include "ergolift/testing/rbd_checks.hpp"
#include "humanoid_model.hpp"
#include "test_models.hpp"

namespace rbd = ergolift::rbd;
namespace check = ergolift::testing;
namespace models = rbd::test_models;

namespace {

template <class Model>
class GenericChecks : public ::testing::Test {};

using Models = ::testing::Types<models::FreeBox, models::DoublePendulum, models::BranchedTree,
                                models::FixedBranchedTree, models::Humanoid32>;
TYPED_TEST_SUITE(GenericChecks, Models);

constexpr int n_samples = 12;

}  // namespace

TYPED_TEST(GenericChecks, ForwardKinematicsMatchesComposedTransforms) {
  std::mt19937 rng(1);
  for (int i = 0; i < n_samples; ++i) {
    EXPECT_LT(check::forward_kinematics_error(check::random_configuration<TypeParam>(rng, 3.0)), 1e-14);
  }
}

TYPED_TEST(GenericChecks, FrameJacobianMatchesFiniteDifferences) {
  std::mt19937 rng(2);
  for (int i = 0; i < n_samples; ++i) {
    const auto q = check::random_configuration<TypeParam>(rng, 3.0);
    for (int f = 0; f < TypeParam::n_frames; ++f) EXPECT_LT(check::frame_jacobian_error(q, f), 1e-8) << "frame " << f;
  }
}

TYPED_TEST(GenericChecks, JdotNuMatchesFiniteDifferences) {
  std::mt19937 rng(3);
  for (int i = 0; i < n_samples; ++i) {
    const auto q = check::random_configuration<TypeParam>(rng, 3.0);
    const auto nu = check::random_velocity<TypeParam>(rng, 2.0);
    for (int f = 0; f < TypeParam::n_frames; ++f) EXPECT_LT(check::frame_jdot_nu_error(q, nu, f), 1e-6) << "frame " << f;
  }
}

TYPED_TEST(GenericChecks, TreeCholeskyFactorsTheMassMatrixWithoutFillIn) {
  std::mt19937 rng(14);
  for (int i = 0; i < n_samples; ++i) {
    bool factored = false;
    EXPECT_LT(check::tree_cholesky_error(check::random_configuration<TypeParam>(rng, 3.0), factored), 1e-9);
    EXPECT_TRUE(factored);
  }
}

TYPED_TEST(GenericChecks, MassMatrixMatchesBodySumAndIsPositiveDefinite) {
  std::mt19937 rng(4);
  for (int i = 0; i < n_samples; ++i) {
    const auto q = check::random_configuration<TypeParam>(rng, 3.0);
    EXPECT_LT(check::mass_matrix_error(q), 1e-7);
    EXPECT_GT(check::mass_matrix_min_eigenvalue(q), 1e-6);
  }
}

TYPED_TEST(GenericChecks, BiasForcesMatchNewtonEulerByVirtualPower) {
  std::mt19937 rng(5);
  for (int i = 0; i < n_samples; ++i) {
    const auto q = check::random_configuration<TypeParam>(rng, 3.0);
    const auto nu = check::random_velocity<TypeParam>(rng, 2.0);
    EXPECT_LT(check::bias_forces_error(q, nu), 1e-5);
    EXPECT_LT(check::bias_forces_quadratic_error(q, nu), 1e-10);
    EXPECT_LT(check::energy_balance_error(q, nu), 1e-7);
  }
}

TYPED_TEST(GenericChecks, GravityTorquesAreGradientOfPotential) {
  std::mt19937 rng(6);
  for (int i = 0; i < n_samples; ++i) {
    EXPECT_LT(check::gravity_torques_error(check::random_configuration<TypeParam>(rng, 3.0)), 1e-7);
  }
}

TYPED_TEST(GenericChecks, CenterOfMassAndCentroidalMomentum) {
  std::mt19937 rng(7);
  for (int i = 0; i < n_samples; ++i) {
    const auto q = check::random_configuration<TypeParam>(rng, 3.0);
    const auto nu = check::random_velocity<TypeParam>(rng, 2.0);
    EXPECT_LT(check::center_of_mass_error(q), 1e-14);
    EXPECT_LT(check::centroidal_momentum_error(q, nu), 1e-7);
  }
}

TEST(BranchedTree, JacobianHasOnlyAncestorColumns) {
  using T = models::BranchedTree;
  std::mt19937 rng(8);
  const auto q = check::random_configuration<T>(rng, 3.0);
  rbd::Workspace<T> ws;
  rbd::forward_kinematics(q, ws);
  rbd::FrameJacobian<T> J;
  rbd::frame_jacobian(ws, 2, J);  // on body 4: ancestors 3, 0
  for (int b : {1, 2, 5, 6, 7}) EXPECT_EQ(J.col(6 + b - 1).norm(), 0.0) << "joint of body " << b;
  for (int b : {3, 4}) EXPECT_GT(J.col(6 + b - 1).norm(), 0.0) << "joint of body " << b;
}

TEST(BranchedTree, JdotNuVanishesAtRest) {
  using T = models::BranchedTree;
  std::mt19937 rng(9);
  const auto q = check::random_configuration<T>(rng, 3.0);
  rbd::Workspace<T> ws;
  rbd::forward_kinematics(q, ws);
  for (int f = 0; f < T::n_frames; ++f) EXPECT_EQ(rbd::frame_jdot_nu(ws, rbd::Velocity<T>::Zero().eval(), f).norm(), 0.0);
}

TYPED_TEST(GenericChecks, FreeMotionConservesEnergy) {
  std::mt19937 rng(10);
  const auto q = check::random_configuration<TypeParam>(rng, 2.0);
  const auto nu = check::random_velocity<TypeParam>(rng, 1.0);
  // Halving the step divides the drift by about four (second-order integrator).
  const double coarse = check::free_motion_energy_drift(q, nu, 0.2, 2e-3);
  const double fine = check::free_motion_energy_drift(q, nu, 0.2, 1e-3);
  EXPECT_LT(fine, 1e-4);
  EXPECT_LT(fine, 0.4 * coarse + 1e-12);
}

TEST(TreeCholesky, RefusesAMatrixThatIsNotPositiveDefinite) {
  using Model = models::Humanoid32;
  std::mt19937 rng(15);
  rbd::Workspace<Model> ws;
  rbd::forward_kinematics(check::random_configuration<Model>(rng, 3.0), ws);
  rbd::MassMatrix<Model> M;
  rbd::mass_matrix(ws, M);
  rbd::TreeCholesky<Model> factor;
  ASSERT_TRUE(factor.compute(M));
  rbd::MassMatrix<Model> bad = M;
  bad(Model::nv - 1, Model::nv - 1) = -1.0;
  EXPECT_FALSE(factor.compute(bad));
  bad = M;
  bad(3, 3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(factor.compute(bad));
  bad = M;
  bad(2, 2) = 0.0;  // a base velocity with no inertia
  EXPECT_FALSE(factor.compute(bad));
}
