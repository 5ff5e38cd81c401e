// The closed loop of `ergolift sim` for the generated paper scenario (simulation.hpp).
#include "ergolift/gen/paper/controller.hpp"  // first: the controller is compiled once elsewhere

#include "ergolift/sim/closed_loop.hpp"

namespace ergolift::sim {

SimReport run_paper_simulation(const SimOptions& opt, std::vector<SimSample>* log,
                               const std::function<void(double, double, const SimSample&)>& progress) {
  return ClosedLoop<gen::paper::Scenario>::run(opt, log, progress);
}

}  // namespace ergolift::sim
