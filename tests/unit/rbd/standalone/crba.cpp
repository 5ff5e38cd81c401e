// rbd/crba.hpp with nothing else but the generated models and rbd/types.hpp: it must
// compile and link alone.
#include "primed_workspace.hpp"
#include "ergolift/rbd/crba.hpp"

namespace ergolift::test {

template <class M>
struct UseCrba {
  static double run() {
    Scene<M> s;
    rbd::MassMatrix<M> Mq;
    rbd::mass_matrix<M>(s.ws, Mq);
    return Mq.sum();
  }
};

double use_crba() { return on_every_kind_of_model<UseCrba>(); }

}  // namespace ergolift::test
