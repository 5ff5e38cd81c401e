#pragma once
// What the robot's foot force sensors measure in the world: each robot foot's normal force,
// in the order of the robot's foot contacts in S::contacts (the order the base estimator and
// the robot computer's sensor message use). For a generated scenario S.
#include <array>

#include "ergolift/sim/world.hpp"

namespace ergolift::sim {

template <class S>
std::array<double, 2> robot_foot_normal_forces(const World& world) {
  std::array<double, 2> fz{0.0, 0.0};
  for (const auto& f : world.robot_feet()) {
    int rank = 0;
    for (int i = 0; i < f.contact_index; ++i)
      rank += S::contacts[i].agent == control::Agent::robot && S::contacts[i].kind == control::ContactKind::foot;
    if (rank < 2) fz[static_cast<std::size_t>(rank)] = f.normal_force;
  }
  return fz;
}

}  // namespace ergolift::sim
