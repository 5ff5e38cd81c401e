// One update of the dynamical inverse kinematics (orientation and angular-velocity tasks of
// every sensor, one foot in contact, bounded damped least squares, integration), on a
// synthetic recording at 100 Hz.
//   bench_ik [--json] [Google Benchmark options]
// Goal: <= 100 us for the 29-DoF human with its 16 sensors.
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "ergolift/gen/paper/human/model.hpp"
#include "ergolift/gen/perception_reference/human/model.hpp"
#include "ergolift/perception/dynamical_ik.hpp"
#include "ergolift/perception/synthetic.hpp"

namespace {

using namespace ergolift::perception;

template <class Model>
void BM_IkUpdate(benchmark::State& state) {
  std::vector<std::string> sensors;
  for (const auto& name : Model::frame_names)
    if (name.size() > 4 && name.substr(name.size() - 4) == "_imu") sensors.emplace_back(name);
  ergolift::rbd::Configuration<Model> q0;
  q0.p_IB = {0.0, 0.0, 1.0};
  SyntheticHuman<Model> human(SyntheticHuman<Model>::default_motion(1), q0, ergolift::rbd::frame_index<Model>("l_sole"));
  SyntheticSettings s;
  s.duration = 2.0;
  const Recording rec = human.record(sensors, {}, s);
  auto ik = std::make_unique<DynamicalIk<Model>>();
  for (const auto& name : sensors) ik->add_sensor(ergolift::rbd::frame_index<Model>(name));
  ik->add_contact(ergolift::rbd::frame_index<Model>("l_sole"));
  ik->reset(human.configuration(0.0));
  std::size_t i = 0;
  double residual = 0.0;
  for (auto _ : state) {
    const IkResult r = ik->update(0.01, rec.frames[i].imus, 1u);
    residual = r.residual;
    benchmark::DoNotOptimize(residual);
    if (++i == rec.frames.size()) {
      i = 0;
      ik->reset(human.configuration(0.0));
    }
  }
  state.counters["sensors"] = static_cast<double>(sensors.size());
  state.counters["nv"] = Model::nv;
}

BENCHMARK_TEMPLATE(BM_IkUpdate, ergolift::gen::paper::human::Model)
    ->Name("ik_update/human29_16imu")->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_IkUpdate, ergolift::gen::perception_reference::human::Model)
    ->Name("ik_update/humanSubject03_31dof_18imu")->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv, argv + argc);
  for (auto& a : args)
    if (a == "--json") a = "--benchmark_format=json";
  std::vector<char*> ptrs;
  for (auto& a : args) ptrs.push_back(a.data());
  int n = static_cast<int>(ptrs.size());
  benchmark::Initialize(&n, ptrs.data());
  if (benchmark::ReportUnrecognizedArguments(n, ptrs.data())) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
