// rbd/forward_kinematics.hpp with nothing else but the generated models and rbd/types.hpp: it must
// compile and link alone.
#include "primed_workspace.hpp"
#include "ergolift/rbd/forward_kinematics.hpp"

namespace ergolift::test {

template <class M>
struct UseForwardKinematics {
  static double run() {
    Scene<M> s;
    rbd::forward_kinematics<M>(s.q, s.ws);
    return rbd::frame_pose<M>(s.ws, 0).matrix().sum() + rbd::frame_position<M>(s.ws, 0).sum();
  }
};

double use_forward_kinematics() { return on_every_kind_of_model<UseForwardKinematics>(); }

}  // namespace ergolift::test
