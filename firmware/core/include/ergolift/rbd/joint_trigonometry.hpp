#pragma once
// Cosine and sine of every joint position at once, for forward kinematics.
//
// One at a time, libm's sincos is a third of the forward kinematics of a human-sized tree
// (about 9 ns a joint). On x86-64 with AVX2, glibc's vector math library (libmvec) computes
// four angles per call with the same accuracy class (at most 4 ulp), through its documented
// vector function ABI (_ZGVdN4v_<name>: AVX2, 4 lanes, one vector argument). Elsewhere the
// scalar functions are used.
#include <array>
#include <cmath>

#include <Eigen/Core>

#if defined(__x86_64__) && defined(__AVX2__) && defined(__GLIBC__)
#define ERGOLIFT_HAS_LIBMVEC 1
#include <immintrin.h>
extern "C" __m256d _ZGVdN4v_cos(__m256d) noexcept;
extern "C" __m256d _ZGVdN4v_sin(__m256d) noexcept;
#endif

namespace ergolift::rbd::detail {

template <int N>
struct JointTrigonometry {
  static constexpr int padded = (N + 3) / 4 * 4;
  alignas(32) std::array<double, padded> cos;
  alignas(32) std::array<double, padded> sin;
};

template <int N>
inline void joint_trigonometry(const Eigen::Matrix<double, N, 1>& s, JointTrigonometry<N>& out) noexcept {
#ifdef ERGOLIFT_HAS_LIBMVEC
  alignas(32) std::array<double, JointTrigonometry<N>::padded> angle{};
  for (int i = 0; i < N; ++i) angle[i] = s[i];
  for (int i = 0; i < JointTrigonometry<N>::padded; i += 4) {
    const __m256d x = _mm256_load_pd(angle.data() + i);
    _mm256_store_pd(out.cos.data() + i, _ZGVdN4v_cos(x));
    _mm256_store_pd(out.sin.data() + i, _ZGVdN4v_sin(x));
  }
#else
  for (int i = 0; i < N; ++i) {
    out.cos[i] = std::cos(s[i]);
    out.sin[i] = std::sin(s[i]);
  }
#endif
}

}  // namespace ergolift::rbd::detail
