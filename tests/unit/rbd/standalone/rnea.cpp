// rbd/rnea.hpp with nothing else but the generated models and rbd/types.hpp: it must
// compile and link alone.
#include "primed_workspace.hpp"
#include "ergolift/rbd/rnea.hpp"

namespace ergolift::test {

template <class M>
struct UseRnea {
  static double run() {
    Scene<M> s;
    rbd::Velocity<M> h, g;
    rbd::bias_forces<M>(s.ws, s.nu, h);
    rbd::gravity_torques<M>(s.ws, g);
    return h.sum() + g.sum();
  }
};

double use_rnea() { return on_every_kind_of_model<UseRnea>(); }

}  // namespace ergolift::test
