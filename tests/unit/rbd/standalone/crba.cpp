// rbd/crba.hpp with nothing else but the generated models and rbd/types.hpp: it must
// compile and link alone.
#include "primed_workspace.hpp"
#include "ergolift/rbd/crba.hpp"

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
    rbd::MassMatrix<M> Mq; rbd::mass_matrix<M>(ws, Mq);
    return Mq.sum();
  }
};

}  // namespace

double use_crba() { return on_every_kind_of_model<Use>(); }

}  // namespace ergolift::test
