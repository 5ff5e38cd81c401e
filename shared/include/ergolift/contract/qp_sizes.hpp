#pragma once
// The size of the controller's QP for a scenario, in one place: the generator emits it into
// scenario.hpp, the controller's CoupledSizes takes it from there, and the generated
// controller.cpp checks that the two agree.
#include "ergolift/contract/contacts.hpp"

namespace ergolift::control {

// Each force task (robot momentum, human momentum, object pose) is one 6-row equality.
inline constexpr int kForceTasks = 3;
inline constexpr int kForceTaskRows = 6;

struct QpSizes {
  int variables = 0;     // one wrench (6) per contact
  int equalities = 0;    // the force tasks
  int inequalities = 0;  // one contact wrench cone per contact
};

constexpr QpSizes qp_sizes(int n_contacts) noexcept {
  return {6 * n_contacts, kForceTasks * kForceTaskRows, kConeRows * n_contacts};
}

}  // namespace ergolift::control
