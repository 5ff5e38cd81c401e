// rbd/tree_cholesky.hpp with nothing else but the generated models and rbd/types.hpp: it must
// compile and link alone.
#include "primed_workspace.hpp"
#include "ergolift/rbd/tree_cholesky.hpp"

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
    rbd::MassMatrix<M> Mq = rbd::MassMatrix<M>::Identity(); rbd::TreeCholesky<M> L; const bool ok = L.compute(Mq); rbd::Velocity<M> x = nu; L.solve_in_place(x);
    return (ok ? 1.0 : 0.0) + x.sum();
  }
};

}  // namespace

double use_tree_cholesky() { return on_every_kind_of_model<Use>(); }

}  // namespace ergolift::test
