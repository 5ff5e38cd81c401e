// Random feasible problems of several sizes, each certified by its KKT residuals.
#include "qp_test_support.hpp"

#include "ergolift/test/heap_counter.hpp"

namespace {

using namespace ergolift::qp;
using namespace ergolift::qp::test_support;

TEST(QpRandom, Small) { check_random_problems<5, 2, 8>(2000, 2000); }
TEST(QpRandom, Medium) { check_random_problems<10, 3, 20>(2000, 3000); }
TEST(QpRandom, NoEqualities) { check_random_problems<8, 0, 30>(1000, 4000); }
TEST(QpRandom, ManyEqualities) { check_random_problems<10, 5, 20>(1000, 5000); }
TEST(QpRandom, PaperSize) { check_random_problems<kN, kNEq, kNIneq>(2000, 6000); }
TEST(QpRandom, PaperSizeManyWeaklyActive) {
  RandomQpOptions options;
  options.tight_fraction = 0.6;
  check_random_problems<kN, kNEq, kNIneq>(500, 7000, options);
}
TEST(QpRandom, PaperSizeFewActive) {
  RandomQpOptions options;
  options.gradient_scale = 0.5;
  check_random_problems<kN, kNEq, kNIneq>(500, 8000, options);
}
TEST(QpRandom, PaperSizeIllConditionedHessian) {
  RandomQpOptions options;
  options.hessian_regularisation = 1e-6;
  check_random_problems<kN, kNEq, kNIneq>(300, 9000, options);
}

}  // namespace
