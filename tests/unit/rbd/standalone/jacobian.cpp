// rbd/jacobian.hpp with nothing else but the generated models and rbd/types.hpp: it must
// compile and link alone.
#include "primed_workspace.hpp"
#include "ergolift/rbd/jacobian.hpp"

namespace ergolift::test {

template <class M>
struct UseJacobian {
  static double run() {
    Scene<M> s;
    rbd::FrameJacobian<M> J;
    rbd::frame_jacobian<M>(s.ws, 0, J);
    return J.sum();
  }
};

double use_jacobian() { return on_every_kind_of_model<UseJacobian>(); }

}  // namespace ergolift::test
