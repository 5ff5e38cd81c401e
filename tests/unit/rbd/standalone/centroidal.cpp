// rbd/centroidal.hpp with nothing else but the generated models and rbd/types.hpp: it must
// compile and link alone.
#include "primed_workspace.hpp"
#include "ergolift/rbd/centroidal.hpp"

namespace ergolift::test {

template <class M>
struct UseCentroidal {
  static double run() {
    Scene<M> s;
    rbd::CentroidalMatrix<M> A;
    rbd::centroidal_momentum_matrix<M>(s.ws, A);
    const auto hG = rbd::centroidal_momentum<M>(s.ws, s.nu);
    return A.sum() + hG.sum();
  }
};

double use_centroidal() { return on_every_kind_of_model<UseCentroidal>(); }

}  // namespace ergolift::test
