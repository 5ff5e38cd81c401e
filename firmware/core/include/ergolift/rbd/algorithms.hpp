#pragma once
// All rigid-body algorithms; include the single ones to keep compile times down.
#include "ergolift/rbd/center_of_mass.hpp"
#include "ergolift/rbd/centroidal.hpp"
#include "ergolift/rbd/crba.hpp"
#include "ergolift/rbd/forward_kinematics.hpp"
#include "ergolift/rbd/jacobian.hpp"
#include "ergolift/rbd/jdot_nu.hpp"
#include "ergolift/rbd/rnea.hpp"
#include "ergolift/rbd/types.hpp"
