// rbd/jdot_nu.hpp with nothing else but the generated models and rbd/types.hpp: it must
// compile and link alone.
#include "primed_workspace.hpp"
#include "ergolift/rbd/jdot_nu.hpp"

namespace ergolift::test {

template <class M>
struct UseJdotNu {
  static double run() {
    Scene<M> s;
    const auto a = rbd::frame_jdot_nu<M>(s.ws, s.nu, 0);
    return a.sum();
  }
};

double use_jdot_nu() { return on_every_kind_of_model<UseJdotNu>(); }

}  // namespace ergolift::test
