#pragma once
// Compile-time helpers over a generated model (see model.hpp): loops over bodies unrolled at
// compile time, so that joint types, axes and constant transforms are known to the compiler
// in every step, and conversions from the model's plain arrays to Eigen.
#include <type_traits>
#include <utility>

#include <Eigen/Core>

#include "ergolift/contract/model.hpp"

namespace ergolift::rbd::detail {

template <int I>
using Index = std::integral_constant<int, I>;

// f(Index<Begin>{}), f(Index<Begin + 1>{}), ..., f(Index<End - 1>{}).
template <int Begin, int End, class F>
inline void static_for(F&& f) noexcept {
  if constexpr (Begin < End) {
    [&]<int... i>(std::integer_sequence<int, i...>) {
      (f(Index<Begin + i>{}), ...);
    }(std::make_integer_sequence<int, End - Begin>{});
  }
}

// f(Index<End - 1>{}), ..., f(Index<Begin>{}).
template <int Begin, int End, class F>
inline void static_for_reverse(F&& f) noexcept {
  if constexpr (Begin < End) {
    [&]<int... i>(std::integer_sequence<int, i...>) {
      (f(Index<End - 1 - i>{}), ...);
    }(std::make_integer_sequence<int, End - Begin>{});
  }
}

template <class Model>
inline constexpr int base_dofs = Model::floating_base ? 6 : 0;

// Velocity index of the joint that moves body b (b >= 1).
template <class Model>
constexpr int joint_velocity_index(int b) noexcept {
  return base_dofs<Model> + b - 1;
}

constexpr bool is_identity(const Mat3& R) noexcept {
  return R == Mat3{1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
}

constexpr bool is_zero(const Vec3& v) noexcept { return v[0] == 0.0 && v[1] == 0.0 && v[2] == 0.0; }

constexpr bool is_diagonal(const Sym3& I) noexcept { return I[3] == 0.0 && I[4] == 0.0 && I[5] == 0.0; }

// For an axis equal to +e_k or -e_k: k; otherwise -1.
constexpr int aligned_axis(const Vec3& a) noexcept {
  for (int k = 0; k < 3; ++k) {
    const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
    if ((a[k] == 1.0 || a[k] == -1.0) && a[k1] == 0.0 && a[k2] == 0.0) return k;
  }
  return -1;
}

inline Eigen::Vector3d to_eigen(const Vec3& v) noexcept { return {v[0], v[1], v[2]}; }

inline Eigen::Matrix3d to_eigen(const Mat3& m) noexcept {
  Eigen::Matrix3d R;
  R << m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8];
  return R;
}

inline Eigen::Matrix3d to_eigen(const Sym3& I) noexcept {
  Eigen::Matrix3d M;
  M << I[0], I[3], I[4], I[3], I[1], I[5], I[4], I[5], I[2];
  return M;
}

// R * v for a vector v known at compile time: zero entries are skipped and entries of +-1
// cost no multiplication (offsets and axes from URDFs are often like that).
template <Vec3 v>
inline Eigen::Vector3d times_constant(const Eigen::Matrix3d& R) noexcept {
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  static_for<0, 3>([&](auto index) {
    constexpr int k = decltype(index)::value;
    if constexpr (v[k] == 1.0) out += R.col(k);
    else if constexpr (v[k] == -1.0) out -= R.col(k);
    else if constexpr (v[k] != 0.0) out += v[k] * R.col(k);
  });
  return out;
}

// R * C for a row-major matrix C known at compile time, column by column as above.
template <Mat3 C>
inline Eigen::Matrix3d times_constant(const Eigen::Matrix3d& R) noexcept {
  Eigen::Matrix3d out;
  static_for<0, 3>([&](auto index) {
    constexpr int j = decltype(index)::value;
    out.col(j) = times_constant<Vec3{C[j], C[3 + j], C[6 + j]}>(R);
  });
  return out;
}

}  // namespace ergolift::rbd::detail
