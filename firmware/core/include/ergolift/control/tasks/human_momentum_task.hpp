#pragma once
// The person's centroidal momentum model (paper, Section IV): six rows of A f = b,
//   Σ_k G_X^{C_k} f_k = L̇_meas − [m g; 0].
// The person is not controlled: the estimated momentum rate (ControllerInputs) takes the
// place of a desired one, with no feedback, so that the wrenches the QP finds are those
// that move the person as the person is moving.
#include <array>
#include <cstddef>

#include <Eigen/Core>

#include "ergolift/control/agent_dynamics.hpp"
#include "ergolift/control/coupled_sizes.hpp"
#include "ergolift/control/tasks/wrench_transport.hpp"
#include "ergolift/rbd/algorithms.hpp"

namespace ergolift::control::tasks {

// Writes the six rows (A_rows: 6 × n_wrench, b_rows: 6) of the person's contacts `contacts`
// (their global indices, in the order of human.X_IC). g_I is the gravity acceleration.
// Always inlined into CollaborativeController::assemble_tasks: the arithmetic, including
// which products and sums are contracted into FMAs under -march=native, is then that of
// the same expressions written there (a solve's results do not depend on the split).
template <class Human, int NC, std::size_t NH, class RowsA, class RowsB>
[[gnu::always_inline]] inline void human_momentum(const AgentDynamics<Human, NC>& human, const Vector6d& Ldot_G_measured,
                    const std::array<int, NH>& contacts, const Eigen::Vector3d& g_I,
                    RowsA&& A_rows, RowsB&& b_rows) noexcept {
  const Eigen::Vector3d p_IG = rbd::center_of_mass<Human>(human.ws);
  for (std::size_t k = 0; k < NH; ++k)
    A_rows.template block<6, 6>(0, 6 * contacts[k]) =
        wrench_transport(human.X_IC[k].translation(), p_IG);
  b_rows = Ldot_G_measured;
  b_rows.template head<3>() -= Human::total_mass * g_I;
}

}  // namespace ergolift::control::tasks
