// rbd/center_of_mass.hpp with nothing else but the generated models and rbd/types.hpp: it must
// compile and link alone.
#include "primed_workspace.hpp"
#include "ergolift/rbd/center_of_mass.hpp"

namespace ergolift::test {

template <class M>
struct UseCenterOfMass {
  static double run() {
    Scene<M> s;
    const auto c = rbd::center_of_mass<M>(s.ws);
    return c.sum();
  }
};

double use_center_of_mass() { return on_every_kind_of_model<UseCenterOfMass>(); }

}  // namespace ergolift::test
