// rbd/tree_cholesky.hpp with nothing else but the generated models and rbd/types.hpp: it must
// compile and link alone.
#include "primed_workspace.hpp"
#include "ergolift/rbd/tree_cholesky.hpp"

namespace ergolift::test {

template <class M>
struct UseTreeCholesky {
  static double run() {
    Scene<M> s;
    rbd::MassMatrix<M> Mq = rbd::MassMatrix<M>::Identity();
    rbd::TreeCholesky<M> L;
    const bool ok = L.compute(Mq);
    rbd::Velocity<M> x = s.nu;
    L.solve_in_place(x);
    return (ok ? 1.0 : 0.0) + x.sum();
  }
};

double use_tree_cholesky() { return on_every_kind_of_model<UseTreeCholesky>(); }

}  // namespace ergolift::test
