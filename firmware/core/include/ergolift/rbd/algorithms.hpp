#pragma once
// The rigid-body algorithms on a generated model (model.hpp), mixed representation.
//
//   forward_kinematics(q, ws)                 call first for every new configuration
//   frame_pose(ws, f), frame_position(ws, f)  X_IF, p_IF
//   frame_jacobian(ws, f, J_IF)               J_IF nu = [v of the frame origin; omega]
//   point_jacobian(ws, body, p_IP, J)         same for any point fixed in a body
//   frame_jdot_nu(ws, nu, f)                  J_dot nu = [classical acceleration; omega_dot]
//   mass_matrix(ws, M)                        full symmetric M
//   bias_forces(ws, nu, h), gravity_torques(ws, g)   M nu_dot + h = B tau + J^T f
//   center_of_mass(ws)                        p_IG
//   centroidal_momentum_matrix(ws, A_G), centroidal_momentum(ws, nu)
//                                             [m v_G; angular momentum about G]
//   TreeCholesky<Model> (tree_cholesky.hpp)   M = LᵀL on the tree's pattern, M⁻¹X by
//                                             sparse row solves
//
// Everything is noexcept, sized at compile time and allocation-free. The workspace caches
// body and subtree inertias between calls for one configuration (mass_matrix and
// bias_forces share them); forward_kinematics() invalidates the cache, so do not change the
// poses in a workspace by hand. A workspace is used by one thread at a time.
// Include the single headers instead of this one to keep compile times down.
#include "ergolift/rbd/center_of_mass.hpp"
#include "ergolift/rbd/centroidal.hpp"
#include "ergolift/rbd/crba.hpp"
#include "ergolift/rbd/forward_kinematics.hpp"
#include "ergolift/rbd/jacobian.hpp"
#include "ergolift/rbd/jdot_nu.hpp"
#include "ergolift/rbd/rnea.hpp"
#include "ergolift/rbd/tree_cholesky.hpp"
#include "ergolift/rbd/types.hpp"
