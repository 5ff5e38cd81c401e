// The heap counter sees every way a program reaches the heap, and nothing else.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "ergolift/heap_counter.hpp"

namespace {

using ergolift::HeapCounter;

// Keeps the optimiser from eliding an allocation together with its release.
void* volatile g_sink = nullptr;

TEST(HeapCounter, CountsOperatorNewMallocAndEigen) {
  {
    HeapCounter c;
    auto p = std::make_unique<int>(3);
    g_sink = p.get();
    const auto n = c.allocations();
    EXPECT_EQ(n, 1u);
  }
  {
    HeapCounter c;
    g_sink = std::malloc(100);
    std::free(g_sink);
    const auto n = c.allocations(), freed = c.deallocations(), bytes = c.allocated_bytes();
    EXPECT_EQ(n, 1u);
    EXPECT_EQ(freed, 1u);
    EXPECT_EQ(bytes, 100u);
  }
  {
    HeapCounter c;
    Eigen::MatrixXd m = Eigen::MatrixXd::Random(20, 20);  // Eigen's aligned malloc
    g_sink = m.data();
    EXPECT_GE(c.allocations(), 1u);
  }
  {
    HeapCounter c;
    void* p = nullptr;
    ASSERT_EQ(posix_memalign(&p, 64, 256), 0);
    std::free(p);
    std::vector<double> v(1000);
    std::string s(100, 'x');
    g_sink = v.data();
    g_sink = s.data();
    const auto n = c.allocations();
    EXPECT_EQ(n, 3u);
  }
}

TEST(HeapCounter, FixedSizeEigenDoesNotAllocate) {
  HeapCounter c;
  Eigen::Matrix<double, 48, 48> A = Eigen::Matrix<double, 48, 48>::Identity();
  Eigen::Matrix<double, 48, 48> B = A * A + A.transpose();
  EXPECT_EQ(c.allocations(), 0u);
  EXPECT_EQ(B(0, 0), 2.0);
}

}  // namespace
