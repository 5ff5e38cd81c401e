#pragma once
// `ergolift-rt check`: the preflight on the robot computer (check.cpp).
namespace ergolift::rt {

int run_check(int argc, char** argv);

}  // namespace ergolift::rt
