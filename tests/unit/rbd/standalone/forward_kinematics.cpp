// rbd/forward_kinematics.hpp with nothing else but the generated models and rbd/types.hpp: it must
// compile and link alone.
#include "primed_workspace.hpp"
#include "ergolift/rbd/forward_kinematics.hpp"

namespace ergolift::test {
namespace {

template <class M>
struct Use {
  static double run() {
    rbd::Workspace<M> ws = primed_workspace<M>();
    rbd::Configuration<M> q;
    rbd::Velocity<M> nu = rbd::Velocity<M>::Constant(0.1);
    (void)q;
    (void)nu;
    rbd::forward_kinematics<M>(q, ws);
    return rbd::frame_pose<M>(ws, 0).matrix().sum() + rbd::frame_position<M>(ws, 0).sum();
  }
};

}  // namespace

double use_forward_kinematics() { return on_every_kind_of_model<Use>(); }

}  // namespace ergolift::test
