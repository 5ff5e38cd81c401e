#pragma once
// `ergolift-rt bench`: the tick's compute-time distribution on this computer.
namespace ergolift::rt {

int run_bench(int argc, char** argv);

}  // namespace ergolift::rt
