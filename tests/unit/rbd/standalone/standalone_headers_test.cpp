// Each rbd header, included alone beside the generated models (the other files of this
// folder), compiles and links: a program that needs only the bias forces includes only
// rnea.hpp. The calls run on a zero configuration.
#include <gtest/gtest.h>

#include <cmath>

namespace ergolift::test {
double use_forward_kinematics();
double use_crba();
double use_rnea();
double use_jacobian();
double use_jdot_nu();
double use_centroidal();
double use_center_of_mass();
double use_tree_cholesky();
}  // namespace ergolift::test

namespace {

using namespace ergolift::test;

TEST(StandaloneHeaders, EveryRbdHeaderCompilesAndLinksOnItsOwn) {
  EXPECT_TRUE(std::isfinite(use_forward_kinematics())) << "forward_kinematics";
  EXPECT_TRUE(std::isfinite(use_crba())) << "crba";
  EXPECT_TRUE(std::isfinite(use_rnea())) << "rnea";
  EXPECT_TRUE(std::isfinite(use_jacobian())) << "jacobian";
  EXPECT_TRUE(std::isfinite(use_jdot_nu())) << "jdot_nu";
  EXPECT_TRUE(std::isfinite(use_centroidal())) << "centroidal";
  EXPECT_TRUE(std::isfinite(use_center_of_mass())) << "center_of_mass";
  EXPECT_TRUE(std::isfinite(use_tree_cholesky())) << "tree_cholesky";
}

}  // namespace
