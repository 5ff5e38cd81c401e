#pragma once
// Centre of mass of the whole model in the inertial frame.
#include <Eigen/Core>

#include "ergolift/contract/model.hpp"
#include "ergolift/rbd/model_traits.hpp"
#include "ergolift/rbd/types.hpp"

namespace ergolift::rbd {
namespace detail {

template <class Model>
constexpr double model_mass() noexcept {
  double m = 0.0;
  for (int b = 0; b < Model::n_bodies; ++b) m += Model::mass[b];
  return m;
}

}  // namespace detail

template <class Model>
[[gnu::flatten]] inline Eigen::Vector3d center_of_mass(const Workspace<Model>& ws) noexcept {
  constexpr double total_mass = detail::model_mass<Model>();
  static_assert(total_mass > 0.0, "the centre of mass needs a positive total mass");
  Eigen::Vector3d h = Eigen::Vector3d::Zero();  // first moment about the base origin
  detail::static_for<0, Model::n_bodies>([&](auto body) {
    constexpr int b = decltype(body)::value;
    constexpr double m = Model::mass[b];
    if constexpr (m != 0.0) {
      Eigen::Vector3d c = ws.p_BBb[b];
      if constexpr (!detail::is_zero(Model::p_BC[b])) c += detail::times_constant<Model::p_BC[b]>(ws.R_IB[b]);
      h += m * c;
    }
  });
  return ws.p_IB[0] + h / total_mass;
}

}  // namespace ergolift::rbd
