#include "ergolift/sim/simulation.hpp"

int main(int argc, char** argv) { return ergolift::sim::run_sim(argc, argv); }
