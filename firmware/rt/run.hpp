#pragma once
// ergolift-rt run: the real-time loop on a CAN transport (run.cpp).
namespace ergolift::rt {
int run_loop(int argc, char** argv);
}
