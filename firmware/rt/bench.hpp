#pragma once
// `ergolift-rt bench`: the tick's compute-time distribution on this computer.
namespace ergolift::rt {

int run_bench(int argc, char** argv);

// The tick's wall time over `ticks` ticks of the standing scene with the compiled-in
// parameters (what `ergolift-rt check` compares with the period). False after one line on
// stderr.
struct TickTiming {
  long ticks = 0;
  long failed = 0;
  double p50_us = 0.0, p99_us = 0.0, max_us = 0.0;
  double allocations_per_tick = 0.0;
};
bool time_ticks(long ticks, TickTiming& timing);

}  // namespace ergolift::rt
